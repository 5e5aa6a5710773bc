// particles.csv (SPEC sections 3 and 6): header `id,x,y,r` (discs) or
// `id,x,y,z,r` (spheres), then one row per particle in placement order,
// i = 1..n, numbers as printf("%.17g"). The reader
// also takes CRLF line ends and a UTF-8 byte order mark (a spreadsheet's).

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/packing_rows.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {

using detail::bad_line;

namespace {

constexpr std::string_view kHeader2 = "id,x,y,r";
constexpr std::string_view kHeader3 = "id,x,y,z,r";

}  // namespace

std::string detail::particles_csv_header(int dimension) {
    return std::string(dimension == 3 ? kHeader3 : kHeader2) + '\n';
}

void detail::put_particle_rows_csv(AtomicFile& file, std::size_t first, std::size_t count, const double* x,
                                   const double* y, const double* z, const double* r) {
    for (std::size_t k = 0; k < count; ++k) {
        file.put_uint(first + k + 1);
        file.put(',');
        file.put_double(x[k]);
        file.put(',');
        file.put_double(y[k]);
        file.put(',');
        if (z != nullptr) {
            file.put_double(z[k]);
            file.put(',');
        }
        file.put_double(r[k]);
        file.put('\n');
    }
}

void write_particles_csv(const std::string& path, const Packing& packing) {
    const std::size_t n = packing.size();
    const bool spheres = packing.dimension() == 3;
    if (packing.x.size() != n || packing.y.size() != n || (spheres && packing.z.size() != n))
        throw std::invalid_argument("write_particles_csv: the coordinates and r differ in size");
    detail::AtomicFile file(path);
    file.append(detail::particles_csv_header(packing.dimension()));
    detail::put_particle_rows_csv(file, 0, n, packing.x.data(), packing.y.data(), spheres ? packing.z.data() : nullptr,
                                  packing.r.data());
    file.commit();
}

// The header says the dimension: id,x,y,r (discs) or id,x,y,z,r (spheres).
void read_particles_csv(const std::string& path, Packing& packing) {
    detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) bad_line(path, 1, "empty file, expected the header 'id,x,y,r' or 'id,x,y,z,r'");
    if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a UTF-8 byte order mark
    if (line != kHeader2 && line != kHeader3)
        bad_line(path, 1, "expected the header 'id,x,y,r' or 'id,x,y,z,r', found " + detail::quote(line));
    const bool spheres = line == kHeader3;
    const std::size_t cols = spheres ? 5 : 4;
    const std::string header(spheres ? kHeader3 : kHeader2);

    std::vector<double> x, y, z, r;
    // About 60 bytes a row at full precision: a hint, not a limit.
    const std::size_t guess = reader.file_size() / (spheres ? 64 : 48);
    x.reserve(guess);
    y.reserve(guess);
    if (spheres) z.reserve(guess);
    r.reserve(guess);

    static constexpr const char* names2[4] = {"id", "x", "y", "r"};
    static constexpr const char* names3[5] = {"id", "x", "y", "z", "r"};
    const char* const* names = spheres ? names3 : names2;
    std::string_view fields[5];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if (line.empty()) bad_line(path, k, "empty line");
        const std::size_t count = detail::split_fields(line, fields, cols);
        if (count > cols) bad_line(path, k, "more than " + std::to_string(cols) + " columns (expected " + header + ")");
        if (count < cols)
            bad_line(path, k, "expected " + std::to_string(cols) + " columns (" + header + "), found " + std::to_string(count));

        const std::uint64_t expected_id = x.size() + 1;
        std::uint64_t id = 0;
        if (!detail::parse_uint(fields[0], id))
            bad_line(path, k, "id " + detail::quote(fields[0]) + " is not a positive integer");
        if (id != expected_id)
            bad_line(path, k, "id " + std::to_string(id) + " out of order, expected " +
                                  std::to_string(expected_id));
        double v[4];
        for (std::size_t c = 0; c + 1 < cols; ++c) {
            const std::string_view f = fields[c + 1];
            if (!detail::parse_double(f, v[c]))
                bad_line(path, k, std::string(names[c + 1]) + " " + detail::quote(f) + " is not a valid number");
            if (!std::isfinite(v[c]))
                bad_line(path, k, std::string(names[c + 1]) + " " + detail::quote(f) + " is not finite");
        }
        const double radius = v[cols - 2];
        if (!(radius > 0.0)) bad_line(path, k, "radius " + detail::quote(fields[cols - 1]) + " is not positive");
        x.push_back(v[0]);
        y.push_back(v[1]);
        if (spheres) z.push_back(v[2]);
        r.push_back(radius);
    }
    packing.box.dimension = spheres ? 3 : 2;
    packing.x = std::move(x);
    packing.y = std::move(y);
    packing.z = std::move(z);
    packing.r = std::move(r);
}

}  // namespace pourpack::io
