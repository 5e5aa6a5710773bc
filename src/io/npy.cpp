// NumPy .npy writer and strict reader (format version 1.0; see
// https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html).

#include "pourpack/npy.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/npy_parsing.hpp"
#include "io/packing_rows.hpp"
#include "io/number_text.hpp"
#include "pourpack/error.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::io {

namespace {

using detail::check_header;
using detail::Header;
using detail::InputFile;
using detail::kChunkBytes;
using detail::kMagic;
using detail::load_double;
using detail::malformed;
using detail::read_header;

constexpr std::size_t kAlign = 64;
// numpy >= 1.23 leaves room in the header for the first axis to grow to this
// many digits, so that a file can be appended to in place.
constexpr std::size_t kGrowthDigits = 21;

// ---------------------------------------------------------------- bytes

// Little-endian stores (the loads are npy_parsing.hpp's). On a little-endian
// host these are plain memcpy (one move each); elsewhere the bytes are swapped.
inline void store_u64(char* out, std::uint64_t v) noexcept {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(out, &v, 8);
    } else {
        for (int k = 0; k < 8; ++k) out[k] = static_cast<char>(v >> (8 * k));
    }
}
inline void store_u32(char* out, std::uint32_t v) noexcept {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(out, &v, 4);
    } else {
        for (int k = 0; k < 4; ++k) out[k] = static_cast<char>(v >> (8 * k));
    }
}
inline void store_double(char* out, double v) noexcept { store_u64(out, std::bit_cast<std::uint64_t>(v)); }

using pourpack::detail::shortest_text;

// ---------------------------------------------------------------- reading

/// Reads the data, `rows` rows of `row_bytes`, in chunks, handing each chunk
/// of whole rows to decode(first_row, bytes, count). Rejects a truncated file
/// and trailing bytes.
template <class Decode>
void read_rows(InputFile& in, const Header& h, std::uint64_t rows, std::size_t row_bytes, Decode decode) {
    const std::string& path = in.path();
    if (rows > std::numeric_limits<std::uint64_t>::max() / row_bytes)
        malformed(path, "shape (" + std::to_string(rows) + ", ...) is too large");
    const std::uint64_t data_bytes = rows * row_bytes;
    if (in.regular()) {
        const std::uint64_t have = in.size() - h.data_offset;  // >= 0: the header was read
        if (have < data_bytes)
            malformed(path, "truncated: the shape needs " + std::to_string(data_bytes) + " bytes of data, the file has " +
                                std::to_string(have));
        if (have > data_bytes)
            malformed(path, std::to_string(have - data_bytes) + " trailing bytes after the data");
    }
    const std::size_t chunk_rows = std::max<std::size_t>(1, kChunkBytes / row_bytes);
    // Sized by the rows there are (checked against the file above), at most a chunk.
    std::vector<unsigned char> buffer(static_cast<std::size_t>(std::min<std::uint64_t>(rows, chunk_rows)) * row_bytes);
    for (std::uint64_t done = 0; done < rows;) {
        const std::size_t count = static_cast<std::size_t>(std::min<std::uint64_t>(chunk_rows, rows - done));
        if (in.read(buffer.data(), count * row_bytes) != count * row_bytes)
            malformed(path, "truncated: the data ends before row " + std::to_string(done + 1) + " of " +
                                std::to_string(rows) + " is complete");
        decode(done, buffer.data(), count);
        done += count;
    }
    if (!in.at_end()) malformed(path, "trailing bytes after the data");
}

}  // namespace

// ---------------------------------------------------------------- header

std::string npy_header(const std::string& descr, std::uint64_t rows, std::uint64_t cols) {
    for (const char c : descr)
        if (c == '\'' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x80)
            throw std::invalid_argument("npy_header: bad dtype descr");
    const std::string rows_text = std::to_string(rows);
    // Exactly what numpy's _write_array_header builds (keys sorted, repr of
    // the values, a trailing ", " before '}'), then the growth room.
    std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + rows_text + ", " +
                       std::to_string(cols) + "), }";
    if (rows_text.size() < kGrowthDigits) dict.append(kGrowthDigits - rows_text.size(), ' ');
    // numpy's _wrap_header: spaces, then '\n', so that magic (6) + version (2)
    // + length (2) + header is a multiple of 64; when the text alone already
    // is, numpy still adds a full 64 spaces, and so do we.
    const std::size_t text = dict.size() + 1;
    const std::size_t pad = kAlign - (kMagic.size() + 4 + text) % kAlign;
    const std::size_t header_len = text + pad;
    if (header_len > 0xFFFF) throw std::invalid_argument("npy_header: header too long for format 1.0");
    std::string out;
    out.reserve(kMagic.size() + 4 + header_len);
    out.append(kMagic);
    out.push_back('\x01');
    out.push_back('\x00');
    out.push_back(static_cast<char>(header_len & 0xFF));
    out.push_back(static_cast<char>(header_len >> 8));
    out += dict;
    out.append(pad, ' ');
    out.push_back('\n');
    return out;
}

// ---------------------------------------------------------------- particles

// Rows (id, x, y, r) in 2D, (id, x, y, z, r) in 3D: whole rows straight into
// the writer's buffer, a buffer-full at a time.
void detail::put_particle_rows_npy(AtomicFile& file, std::size_t first, std::size_t count, const double* x,
                                   const double* y, const double* z, const double* r) {
    const std::size_t cols = z != nullptr ? 5 : 4;
    const std::size_t row_bytes = cols * sizeof(double);
    const std::size_t chunk_rows = file.buffer_size() / row_bytes;
    for (std::size_t k = 0; k < count;) {
        const std::size_t m = std::min(chunk_rows, count - k);
        char* out = file.reserve(m * row_bytes);
        for (std::size_t e = k + m; k < e; ++k, out += row_bytes) {
            store_double(out, static_cast<double>(first + k + 1));  // exact below 2^53
            store_double(out + 8, x[k]);
            store_double(out + 16, y[k]);
            if (z != nullptr) store_double(out + 24, z[k]);
            store_double(out + row_bytes - 8, r[k]);
        }
        file.advance(m * row_bytes);
    }
}

void write_particles_npy(const std::string& path, const Packing& packing) {
    const std::size_t n = packing.size();
    const bool spheres = packing.dimension() == 3;
    if (packing.x.size() != n || packing.y.size() != n || (spheres && packing.z.size() != n))
        throw std::invalid_argument("write_particles_npy: the coordinates and r differ in size");
    detail::AtomicFile file(path);
    file.append(npy_header("<f8", n, spheres ? 5 : 4));
    detail::put_particle_rows_npy(file, 0, n, packing.x.data(), packing.y.data(), spheres ? packing.z.data() : nullptr,
                                  packing.r.data());
    file.commit();
}

void read_particles_npy(const std::string& path, Packing& packing) {
    InputFile in(path);
    const Header h = read_header(in);
    // (n, 4): discs; (n, 5): spheres.
    const std::uint64_t cols = h.shape.size() == 2 && h.shape[1] == 5 ? 5 : 4;
    const std::uint64_t rows = check_header(path, h, {"<f8"}, "'<f8' (little-endian float64)", cols);
    const bool spheres = cols == 5;
    const std::size_t row_bytes = static_cast<std::size_t>(cols) * 8;
    std::vector<double> x, y, z, r;
    // Reserve only what the file can hold (a lying header must not allocate).
    const std::uint64_t fits = in.regular() ? (in.size() - h.data_offset) / row_bytes : 0;
    const auto hint = static_cast<std::size_t>(std::min(rows, fits));
    x.reserve(hint);
    y.reserve(hint);
    if (spheres) z.reserve(hint);
    r.reserve(hint);
    static constexpr const char* names2[4] = {"id", "x", "y", "r"};
    static constexpr const char* names3[5] = {"id", "x", "y", "z", "r"};
    const char* const* names = spheres ? names3 : names2;
    const int c_r = static_cast<int>(cols) - 1;
    read_rows(in, h, rows, row_bytes, [&](std::uint64_t first, const unsigned char* data, std::size_t count) {
        for (std::size_t k = 0; k < count; ++k, data += row_bytes) {
            const std::uint64_t row = first + k + 1;
            double v[5] = {};
            for (int c = 0; c <= c_r; ++c) v[c] = load_double(data + 8 * c);
            const auto where = [&] { return path + " row " + std::to_string(row) + ": "; };
            if (v[0] != static_cast<double>(row))
                throw InputError(where() + "id " + shortest_text(v[0]) + " out of order, expected " + std::to_string(row));
            for (int c = 1; c <= c_r; ++c)
                if (!std::isfinite(v[c])) throw InputError(where() + names[c] + " " + shortest_text(v[c]) + " is not finite");
            if (!(v[c_r] > 0.0)) throw InputError(where() + "radius " + shortest_text(v[c_r]) + " is not positive");
            x.push_back(v[1]);
            y.push_back(v[2]);
            if (spheres) z.push_back(v[3]);
            r.push_back(v[c_r]);
        }
    });
    packing.box.dimension = spheres ? 3 : 2;
    packing.x = std::move(x);
    packing.y = std::move(y);
    packing.z = std::move(z);
    packing.r = std::move(r);
}

// ---------------------------------------------------------------- contacts

const char* detail::contacts_npy_descr(std::uint64_t nodes) {
    // int32 is what numpy and scipy index with; past 2^31 - 1 nodes (never
    // reached in memory) the same bytes are declared unsigned.
    return nodes <= std::uint64_t{std::numeric_limits<std::int32_t>::max()} ? "<i4" : "<u4";
}

void detail::put_edge_rows_npy(AtomicFile& file, const Edge* edges, std::size_t count) {
    constexpr std::size_t row_bytes = 8;
    const std::size_t chunk_rows = file.buffer_size() / row_bytes;
    for (std::size_t i = 0; i < count;) {
        const std::size_t m = std::min(chunk_rows, count - i);
        char* out = file.reserve(m * row_bytes);
        for (std::size_t e = i + m; i < e; ++i, out += row_bytes) {
            store_u32(out, edges[i].row + 1);
            store_u32(out + 4, edges[i].col + 1);
        }
        file.advance(m * row_bytes);
    }
}

void write_contacts_npy(const std::string& path, const ContactGraph& graph) {
    const auto& edges = graph.edges();
    detail::AtomicFile file(path);
    file.append(npy_header(detail::contacts_npy_descr(graph.nodes()), edges.size(), 2));
    detail::put_edge_rows_npy(file, edges.data(), edges.size());
    file.commit();
}

ContactGraph read_contacts_npy(const std::string& path, std::size_t discs, int dimension) {
    if (dimension != 2 && dimension != 3) throw std::invalid_argument("read_contacts_npy: dimension must be 2 or 3");
    const auto walls = static_cast<std::uint64_t>(wall_count(dimension));
    if (discs > std::uint64_t{std::numeric_limits<std::uint32_t>::max()} + 1 - walls)
        throw std::invalid_argument("read_contacts_npy: too many discs");
    InputFile in(path);
    const Header h = read_header(in);
    const std::uint64_t rows = check_header(path, h, {"<i4", "<u4"}, "'<i4' or '<u4' (little-endian 32-bit integers)", 2);
    const bool is_signed = h.descr == "<i4";
    const std::uint64_t n = discs, nodes = n + walls;
    std::vector<Edge> edges;
    const std::uint64_t fits = in.regular() ? (in.size() - h.data_offset) / 8 : 0;
    edges.reserve(static_cast<std::size_t>(std::min(rows, fits)));
    read_rows(in, h, rows, 8, [&](std::uint64_t first, const unsigned char* data, std::size_t count) {
        for (std::size_t k = 0; k < count; ++k, data += 8)
            edges.push_back(detail::contact_row(path, first + k + 1, data, is_signed, n, nodes));
    });
    const auto less = [](const Edge& a, const Edge& b) noexcept {
        return a.row != b.row ? a.row < b.row : a.col < b.col;
    };
    if (!std::is_sorted(edges.begin(), edges.end(), less)) std::sort(edges.begin(), edges.end(), less);
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    try {
        return ContactGraph(discs, std::move(edges), dimension);
    } catch (const InputError& e) {  // every pair was checked above: not expected
        throw InputError(path + ": " + e.what());
    }
}

}  // namespace pourpack::io
