// particles.csv (SPEC section 3): header `id,x,y,r`, then `i,x,y,r` for the
// discs in placement order, i = 1..n, numbers as printf("%.17g"). The reader
// also takes CRLF line ends and a UTF-8 byte order mark (a spreadsheet's).

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {

using detail::bad_line;

namespace {

constexpr std::string_view kHeader = "id,x,y,r";

}  // namespace

void write_particles_csv(const std::string& path, const Packing& packing) {
    const std::size_t n = packing.size();
    if (packing.x.size() != n || packing.y.size() != n)
        throw std::invalid_argument("write_particles_csv: x, y and r differ in size");
    detail::AtomicFile file(path);
    file.append(kHeader);
    file.put('\n');
    for (std::size_t i = 0; i < n; ++i) {
        file.put_uint(i + 1);
        file.put(',');
        file.put_double(packing.x[i]);
        file.put(',');
        file.put_double(packing.y[i]);
        file.put(',');
        file.put_double(packing.r[i]);
        file.put('\n');
    }
    file.commit();
}

void read_particles_csv(const std::string& path, Packing& packing) {
    detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) bad_line(path, 1, "empty file, expected the header 'id,x,y,r'");
    if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a UTF-8 byte order mark
    if (line != kHeader)
        bad_line(path, 1, "expected the header 'id,x,y,r', found " + detail::quote(line));

    std::vector<double> x, y, r;
    // About 60 bytes a row at full precision: a hint, not a limit.
    const std::size_t guess = reader.file_size() / 48;
    x.reserve(guess);
    y.reserve(guess);
    r.reserve(guess);

    static constexpr const char* names[4] = {"id", "x", "y", "r"};
    std::string_view fields[4];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if (line.empty()) bad_line(path, k, "empty line");
        const std::size_t count = detail::split_fields(line, fields, 4);
        if (count > 4) bad_line(path, k, "more than 4 columns (expected id,x,y,r)");
        if (count < 4)
            bad_line(path, k, "expected 4 columns (id,x,y,r), found " + std::to_string(count));

        const std::uint64_t expected_id = x.size() + 1;
        std::uint64_t id = 0;
        if (!detail::parse_uint(fields[0], id))
            bad_line(path, k, "id " + detail::quote(fields[0]) + " is not a positive integer");
        if (id != expected_id)
            bad_line(path, k, "id " + std::to_string(id) + " out of order, expected " +
                                  std::to_string(expected_id));
        double v[3];
        for (int c = 0; c < 3; ++c) {
            const std::string_view f = fields[c + 1];
            if (!detail::parse_double(f, v[c]))
                bad_line(path, k, std::string(names[c + 1]) + " " + detail::quote(f) + " is not a valid number");
            if (!std::isfinite(v[c]))
                bad_line(path, k, std::string(names[c + 1]) + " " + detail::quote(f) + " is not finite");
        }
        if (!(v[2] > 0.0)) bad_line(path, k, "radius " + detail::quote(fields[3]) + " is not positive");
        x.push_back(v[0]);
        y.push_back(v[1]);
        r.push_back(v[2]);
    }
    packing.x = std::move(x);
    packing.y = std::move(y);
    packing.r = std::move(r);
}

}  // namespace pourpack::io
