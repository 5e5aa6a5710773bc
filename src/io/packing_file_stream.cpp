// Streamed readers of a packing's own files (packing_file_stream.hpp).

#include "io/packing_file_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/mtx_parsing.hpp"
#include "io/npy_parsing.hpp"
#include "io/number_text.hpp"
#include "pourpack/error.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::io::detail {

namespace stream_files {

using pourpack::detail::shortest_text;

bool ends_with(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

constexpr const char* kNames2[4] = {"id", "x", "y", "r"};
constexpr const char* kNames3[5] = {"id", "x", "y", "z", "r"};

/// The data of an .npy file, rows of `row_bytes`, a buffer at a time; the
/// checks of npy.cpp's read_rows.
class NpyRows {
public:
    NpyRows(InputFile& in, const Header& h, std::uint64_t rows, std::size_t row_bytes)
        : in_(in), rows_(rows), row_bytes_(row_bytes) {
        const std::string& path = in.path();
        if (rows > std::numeric_limits<std::uint64_t>::max() / row_bytes)
            malformed(path, "shape (" + std::to_string(rows) + ", ...) is too large");
        const std::uint64_t data_bytes = rows * row_bytes;
        if (in.regular()) {
            const std::uint64_t have = in.size() - h.data_offset;
            if (have < data_bytes)
                malformed(path, "truncated: the shape needs " + std::to_string(data_bytes) +
                                    " bytes of data, the file has " + std::to_string(have));
            if (have > data_bytes) malformed(path, std::to_string(have - data_bytes) + " trailing bytes after the data");
        }
        chunk_rows_ = std::max<std::size_t>(1, kChunkBytes / row_bytes);
        buffer_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(rows, chunk_rows_)) * row_bytes);
    }
    /// The next row's bytes, or null at the end; `row` its 1-based number.
    const unsigned char* next(std::uint64_t& row) {
        if (at_ == filled_) {
            if (done_ == rows_) {
                if (!checked_end_ && !in_.at_end()) malformed(in_.path(), "trailing bytes after the data");
                checked_end_ = true;
                return nullptr;
            }
            const std::size_t count = static_cast<std::size_t>(std::min<std::uint64_t>(chunk_rows_, rows_ - done_));
            if (in_.read(buffer_.data(), count * row_bytes_) != count * row_bytes_)
                malformed(in_.path(), "truncated: the data ends before row " + std::to_string(done_ + 1) + " of " +
                                          std::to_string(rows_) + " is complete");
            first_ = done_;
            done_ += count;
            at_ = 0;
            filled_ = count;
        }
        row = first_ + at_ + 1;
        return buffer_.data() + (at_++) * row_bytes_;
    }

private:
    InputFile& in_;
    std::uint64_t rows_;
    std::size_t row_bytes_, chunk_rows_ = 1;
    std::vector<unsigned char> buffer_;
    std::uint64_t done_ = 0, first_ = 0;
    std::size_t at_ = 0, filled_ = 0;
    bool checked_end_ = false;
};

}  // namespace stream_files

using namespace stream_files;

// ---------------------------------------------------------------- particles

struct ParticleFileReader::Impl {
    std::string path;
    bool npy = false;
    bool spheres = false;
    std::size_t cols = 4;
    std::int64_t declared = -1;
    // csv
    std::unique_ptr<LineReader> lines;
    std::string header;
    std::uint64_t count = 0;
    // npy
    std::unique_ptr<InputFile> file;
    std::unique_ptr<NpyRows> rows;
};

ParticleFileReader::ParticleFileReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.path = path;
    m.npy = ends_with(path, ".npy");
    if (m.npy) {
        m.file = std::make_unique<InputFile>(path);
        const Header h = read_header(*m.file);
        const std::uint64_t cols = h.shape.size() == 2 && h.shape[1] == 5 ? 5 : 4;
        const std::uint64_t rows = check_header(path, h, {"<f8"}, "'<f8' (little-endian float64)", cols);
        m.cols = static_cast<std::size_t>(cols);
        m.rows = std::make_unique<NpyRows>(*m.file, h, rows, m.cols * 8);
        m.declared = rows <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
                         ? static_cast<std::int64_t>(rows)
                         : -1;
    } else {
        m.lines = std::make_unique<LineReader>(path);
        std::string_view line;
        if (!m.lines->next(line)) bad_line(path, 1, "empty file, expected the header 'id,x,y,r' or 'id,x,y,z,r'");
        if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        if (line != "id,x,y,r" && line != "id,x,y,z,r")
            bad_line(path, 1, "expected the header 'id,x,y,r' or 'id,x,y,z,r', found " + quote(line));
        m.cols = line == "id,x,y,z,r" ? 5 : 4;
        m.header = std::string(line);
    }
    m.spheres = m.cols == 5;
}

ParticleFileReader::~ParticleFileReader() = default;
int ParticleFileReader::dimension() const noexcept { return impl_->spheres ? 3 : 2; }
std::int64_t ParticleFileReader::declared_count() const noexcept { return impl_->declared; }

bool ParticleFileReader::next(double* c, double& r) {
    Impl& m = *impl_;
    const char* const* names = m.spheres ? kNames3 : kNames2;
    const std::size_t cols = m.cols;
    double v[5] = {};
    if (m.npy) {
        std::uint64_t row = 0;
        const unsigned char* data = m.rows->next(row);
        if (data == nullptr) return false;
        const int c_r = static_cast<int>(cols) - 1;
        for (int k = 0; k <= c_r; ++k) v[k] = load_double(data + 8 * k);
        const auto where = [&] { return m.path + " row " + std::to_string(row) + ": "; };
        if (v[0] != static_cast<double>(row))
            throw InputError(where() + "id " + shortest_text(v[0]) + " out of order, expected " + std::to_string(row));
        for (int k = 1; k <= c_r; ++k)
            if (!std::isfinite(v[k])) throw InputError(where() + names[k] + " " + shortest_text(v[k]) + " is not finite");
        if (!(v[c_r] > 0.0)) throw InputError(where() + "radius " + shortest_text(v[c_r]) + " is not positive");
        for (std::size_t k = 0; k + 2 < cols; ++k) c[k] = v[k + 1];
        r = v[c_r];
        return true;
    }
    std::string_view line;
    if (!m.lines->next(line)) return false;
    const std::string& path = m.path;
    const std::size_t k = m.lines->line_number();
    std::string_view fields[5];
    if (line.empty()) bad_line(path, k, "empty line");
    const std::size_t count = split_fields(line, fields, cols);
    if (count > cols) bad_line(path, k, "more than " + std::to_string(cols) + " columns (expected " + m.header + ")");
    if (count < cols)
        bad_line(path, k, "expected " + std::to_string(cols) + " columns (" + m.header + "), found " + std::to_string(count));
    const std::uint64_t expected_id = m.count + 1;
    std::uint64_t id = 0;
    if (!parse_uint(fields[0], id)) bad_line(path, k, "id " + quote(fields[0]) + " is not a positive integer");
    if (id != expected_id)
        bad_line(path, k, "id " + std::to_string(id) + " out of order, expected " + std::to_string(expected_id));
    for (std::size_t f = 0; f + 1 < cols; ++f) {
        if (!parse_double(fields[f + 1], v[f]))
            bad_line(path, k, std::string(names[f + 1]) + " " + quote(fields[f + 1]) + " is not a valid number");
        if (!std::isfinite(v[f])) bad_line(path, k, std::string(names[f + 1]) + " " + quote(fields[f + 1]) + " is not finite");
    }
    r = v[cols - 2];
    if (!(r > 0.0)) bad_line(path, k, "radius " + quote(fields[cols - 1]) + " is not positive");
    for (std::size_t f = 0; f + 2 < cols; ++f) c[f] = v[f];
    ++m.count;
    return true;
}

// ---------------------------------------------------------------- contacts

struct ContactFileReader::Impl {
    std::string path;
    bool npy = false;
    int dimension = 2;
    std::uint64_t nodes = 0, discs = 0;
    // mtx
    std::unique_ptr<LineReader> lines;
    Field field = Field::Pattern;
    std::uint64_t nnz = 0, seen = 0;
    // npy
    std::unique_ptr<InputFile> file;
    std::unique_ptr<NpyRows> rows;
    bool is_signed = true;
    std::uint64_t row = 0;
};

ContactFileReader::ContactFileReader(const std::string& path, std::uint64_t discs, int dimension)
    : impl_(std::make_unique<Impl>()) {
    if (dimension != 2 && dimension != 3) throw std::invalid_argument("ContactFileReader: dimension must be 2 or 3");
    Impl& m = *impl_;
    m.path = path;
    m.npy = ends_with(path, ".npy");
    if (m.npy) {
        const auto walls = static_cast<std::uint64_t>(wall_count(dimension));
        if (discs > std::uint64_t{std::numeric_limits<std::uint32_t>::max()} + 1 - walls)
            throw InputError(path + ": " + std::to_string(discs) + " particles are too many for 32-bit node numbers");
        m.file = std::make_unique<InputFile>(path);
        const Header h = read_header(*m.file);
        const std::uint64_t rows =
            check_header(path, h, {"<i4", "<u4"}, "'<i4' or '<u4' (little-endian 32-bit integers)", 2);
        m.is_signed = h.descr == "<i4";
        m.rows = std::make_unique<NpyRows>(*m.file, h, rows, 8);
        m.dimension = dimension;
        m.discs = discs;
        m.nodes = discs + walls;
        return;
    }
    m.lines = std::make_unique<LineReader>(path);
    const MtxHeader header = read_mtx_header(*m.lines, path, dimension);
    m.field = header.field;
    m.nnz = header.nnz;
    m.dimension = header.dimension;
    m.nodes = header.nodes;
    m.discs = header.nodes - static_cast<std::uint64_t>(wall_count(header.dimension));
}

ContactFileReader::~ContactFileReader() = default;
std::uint64_t ContactFileReader::nodes() const noexcept { return impl_->nodes; }
std::uint64_t ContactFileReader::discs() const noexcept { return impl_->discs; }
int ContactFileReader::dimension() const noexcept { return impl_->dimension; }
std::string ContactFileReader::where() const {
    return impl_->npy ? "row " + std::to_string(impl_->row) : "line " + std::to_string(impl_->lines->line_number());
}

bool ContactFileReader::next(Edge& e) {
    Impl& m = *impl_;
    const std::string& path = m.path;
    const std::uint64_t n = m.discs, nodes = m.nodes;
    if (m.npy) {
        const unsigned char* data = m.rows->next(m.row);
        if (data == nullptr) return false;
        e = contact_row(path, m.row, data, m.is_signed, n, nodes);
        return true;
    }
    LineReader& reader = *m.lines;
    std::string_view line;
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if ((!line.empty() && line[0] == '%') || blank_line(line)) continue;
        if (m.seen == m.nnz) bad_line(path, k, "more entries than the " + std::to_string(m.nnz) + " declared");
        ++m.seen;
        if (parse_mtx_entry(path, k, line, m.field, n, nodes, e)) return true;
    }
    if (m.seen != m.nnz)
        bad_line(path, reader.line_number() + 1,
                 "end of file after " + std::to_string(m.seen) + " of " + std::to_string(m.nnz) + " entries");
    return false;
}

}  // namespace pourpack::io::detail
