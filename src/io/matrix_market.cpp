// contacts.mtx (SPEC section 3): a symmetric pattern Matrix Market file of
// size (n+4) x (n+4), 1-based, each contact once with row > column.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {

using detail::bad_line;

namespace {

bool is_blank(char c) noexcept { return c == ' ' || c == '\t'; }

/// Splits `line` at runs of blanks into at most `max` tokens; returns the
/// number of tokens found, or max + 1 if there are more.
std::size_t split(std::string_view line, std::string_view* tokens, std::size_t max) {
    std::size_t count = 0;
    std::size_t i = 0;
    const std::size_t n = line.size();
    for (;;) {
        while (i < n && is_blank(line[i])) ++i;
        if (i == n) return count;
        const std::size_t start = i;
        while (i < n && !is_blank(line[i])) ++i;
        if (count == max) return max + 1;
        tokens[count++] = line.substr(start, i - start);
    }
}

bool blank_line(std::string_view line) noexcept {
    return std::all_of(line.begin(), line.end(), is_blank);
}

bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    }
    return true;
}

enum class Field { Pattern, Integer, Real };

}  // namespace

void write_contacts_mtx(const std::string& path, const ContactGraph& graph) {
    const std::uint64_t n = graph.discs();
    const std::uint64_t nodes = n + 4;
    const auto& edges = graph.edges();
    detail::AtomicFile file(path);
    file.append("%%MatrixMarket matrix coordinate pattern symmetric\n% pourpack: ");
    file.put_uint(n);
    file.append(" discs, nodes ");
    file.put_uint(n + 1);
    file.append("..");
    file.put_uint(n + 4);
    file.append(" = floor,left,right,lid\n");
    file.put_uint(nodes);
    file.put(' ');
    file.put_uint(nodes);
    file.put(' ');
    file.put_uint(edges.size());
    file.put('\n');
    for (const Edge& e : edges) {
        file.put_uint(std::uint64_t{e.row} + 1);
        file.put(' ');
        file.put_uint(std::uint64_t{e.col} + 1);
        file.put('\n');
    }
    file.commit();
}

ContactGraph read_contacts_mtx(const std::string& path) {
    detail::LineReader reader(path);
    std::string_view line;
    std::string_view tok[6];

    // Banner.
    if (!reader.next(line)) bad_line(path, 1, "empty file, expected a %%MatrixMarket header");
    if (split(line, tok, 5) != 5 || !iequals(tok[0], "%%MatrixMarket"))
        bad_line(path, 1, "expected '%%MatrixMarket matrix coordinate pattern symmetric', found " +
                              detail::quote(line));
    if (!iequals(tok[1], "matrix")) bad_line(path, 1, "object " + detail::quote(tok[1]) + " is not 'matrix'");
    if (!iequals(tok[2], "coordinate"))
        bad_line(path, 1, "format " + detail::quote(tok[2]) + " is not 'coordinate'");
    Field field = Field::Pattern;
    if (iequals(tok[3], "pattern")) {
        field = Field::Pattern;
    } else if (iequals(tok[3], "integer")) {
        field = Field::Integer;
    } else if (iequals(tok[3], "real")) {
        field = Field::Real;
    } else {
        bad_line(path, 1, "field " + detail::quote(tok[3]) + " is not pattern, integer or real");
    }
    if (!iequals(tok[4], "symmetric") && !iequals(tok[4], "general"))
        bad_line(path, 1, "symmetry " + detail::quote(tok[4]) + " is not symmetric or general");

    // Comments, then the size line.
    bool have_size = false;
    while (reader.next(line)) {
        if (!line.empty() && line[0] == '%') continue;
        if (blank_line(line)) continue;
        have_size = true;
        break;
    }
    if (!have_size) bad_line(path, reader.line_number() + 1, "end of file before the size line 'N N NNZ'");
    const std::size_t size_line = reader.line_number();
    std::uint64_t rows = 0, cols = 0, nnz = 0;
    if (split(line, tok, 3) != 3 || !detail::parse_uint(tok[0], rows) || !detail::parse_uint(tok[1], cols) ||
        !detail::parse_uint(tok[2], nnz))
        bad_line(path, size_line, "expected the size line 'N N NNZ', found " + detail::quote(line));
    if (rows != cols)
        bad_line(path, size_line,
                 "matrix is not square (" + std::to_string(rows) + " x " + std::to_string(cols) + ")");
    if (rows < 4)
        bad_line(path, size_line,
                 "size " + std::to_string(rows) + " is below 4 (the 4 walls are always nodes)");
    if (rows > std::uint64_t{std::numeric_limits<std::uint32_t>::max()} + 1)
        bad_line(path, size_line, "size " + std::to_string(rows) + " is too large");
    const std::uint64_t n = rows;

    std::vector<Edge> edges;
    // Do not trust a huge NNZ before seeing the entries: a line takes >= 4 bytes.
    edges.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(nnz, reader.file_size() / 4 + 1)));
    const std::size_t want = field == Field::Pattern ? 2 : 3;
    std::uint64_t seen = 0;
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if ((!line.empty() && line[0] == '%') || blank_line(line)) continue;
        if (seen == nnz)
            bad_line(path, k, "more entries than the " + std::to_string(nnz) + " declared");
        ++seen;
        const std::size_t got = split(line, tok, want);
        if (got != want)
            bad_line(path, k,
                     "expected " + std::string(want == 2 ? "'row col'" : "'row col value'") + ", found " +
                         detail::quote(line));
        std::uint64_t i = 0, j = 0;
        if (!detail::parse_uint(tok[0], i))
            bad_line(path, k, "row index " + detail::quote(tok[0]) + " is not a positive integer");
        if (!detail::parse_uint(tok[1], j))
            bad_line(path, k, "column index " + detail::quote(tok[1]) + " is not a positive integer");
        if (i < 1 || i > n || j < 1 || j > n)
            bad_line(path, k,
                     "index (" + std::to_string(i) + ", " + std::to_string(j) + ") out of range 1.." +
                         std::to_string(n));
        if (i == j) bad_line(path, k, "diagonal entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
        if (field == Field::Integer) {
            std::int64_t v = 0;
            const auto res = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), v);
            if (res.ec != std::errc() || res.ptr != tok[2].data() + tok[2].size())
                bad_line(path, k, "value " + detail::quote(tok[2]) + " is not an integer");
            if (v == 0) continue;
        } else if (field == Field::Real) {
            double v = 0.0;
            if (!detail::parse_double(tok[2], v))
                bad_line(path, k, "value " + detail::quote(tok[2]) + " is not a number");
            if (v == 0.0) continue;
        }
        const auto hi = static_cast<std::uint32_t>(std::max(i, j) - 1);
        const auto lo = static_cast<std::uint32_t>(std::min(i, j) - 1);
        edges.push_back(Edge{hi, lo});
    }
    if (seen != nnz)
        bad_line(path, reader.line_number() + 1,
                 "end of file after " + std::to_string(seen) + " of " + std::to_string(nnz) + " entries");

    const auto less = [](const Edge& a, const Edge& b) noexcept {
        return a.row != b.row ? a.row < b.row : a.col < b.col;
    };
    if (!std::is_sorted(edges.begin(), edges.end(), less)) std::sort(edges.begin(), edges.end(), less);
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return ContactGraph(static_cast<std::size_t>(n - 4), std::move(edges));
}

}  // namespace pourpack::io
