// The parsing of contacts.mtx (mtx_parsing.hpp).

#include "io/mtx_parsing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::io::detail {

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

bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    }
    return true;
}

std::string wall_names(int dimension) {
    std::string names;
    for (const Wall w : walls_of(dimension)) {
        if (!names.empty()) names += ',';
        names += wall_name(w);
    }
    return names;
}

bool parse_pourpack_comment(std::string_view line, PourpackComment& out) {
    std::string_view rest = line.substr(kPourpackComment.size());
    const auto skip_blanks = [&] {
        while (!rest.empty() && is_blank(rest.front())) rest.remove_prefix(1);
    };
    const auto number = [&](std::uint64_t& v) {
        std::size_t k = 0;
        while (k < rest.size() && rest[k] >= '0' && rest[k] <= '9') ++k;
        if (!parse_uint(rest.substr(0, k), v)) return false;
        rest.remove_prefix(k);
        return true;
    };
    const auto literal = [&](std::string_view text) {
        if (rest.substr(0, text.size()) != text) return false;
        rest.remove_prefix(text.size());
        return true;
    };
    std::uint64_t n = 0, first = 0, last = 0;
    skip_blanks();
    if (!number(n) || !literal(" ")) return false;
    // The particles' noun: discs (2D), spheres (3D) or any other word.
    std::size_t k = 0;
    while (k < rest.size() && std::isalpha(static_cast<unsigned char>(rest[k]))) ++k;
    if (k == 0) return false;
    rest.remove_prefix(k);
    if (!literal(", nodes ") || !number(first) || !literal("..") || !number(last) || !literal(" = ")) return false;
    while (!rest.empty() && is_blank(rest.back())) rest.remove_suffix(1);
    int dimension = 0;
    for (const int d : {2, 3})
        if (rest == wall_names(d)) dimension = d;
    if (dimension == 0) return false;
    const auto walls = static_cast<std::uint64_t>(wall_count(dimension));
    if (n > std::numeric_limits<std::uint64_t>::max() - walls || first != n + 1 || last != n + walls) return false;
    out.particles = n;
    out.dimension = dimension;
    return true;
}

MtxHeader read_mtx_header(LineReader& reader, const std::string& path, int dimension) {
    std::string_view line;
    std::string_view tok[5];

    // Banner.
    if (!reader.next(line)) bad_line(path, 1, "empty file, expected a %%MatrixMarket header");
    if (split(line, tok, 5) != 5 || !iequals(tok[0], "%%MatrixMarket"))
        bad_line(path, 1, "expected '%%MatrixMarket matrix coordinate pattern symmetric', found " + quote(line));
    if (!iequals(tok[1], "matrix")) bad_line(path, 1, "object " + quote(tok[1]) + " is not 'matrix'");
    if (!iequals(tok[2], "coordinate")) bad_line(path, 1, "format " + quote(tok[2]) + " is not 'coordinate'");
    MtxHeader h;
    if (iequals(tok[3], "pattern")) {
        h.field = Field::Pattern;
    } else if (iequals(tok[3], "integer")) {
        h.field = Field::Integer;
    } else if (iequals(tok[3], "real")) {
        h.field = Field::Real;
    } else {
        bad_line(path, 1, "field " + quote(tok[3]) + " is not pattern, integer or real");
    }
    if (!iequals(tok[4], "symmetric") && !iequals(tok[4], "general"))
        bad_line(path, 1, "symmetry " + quote(tok[4]) + " is not symmetric or general");

    // Comments (one of them may be pourpack's, naming the walls), then the
    // size line.
    bool have_size = false;
    bool have_comment = false;
    std::size_t comment_line = 0;
    PourpackComment comment;
    while (reader.next(line)) {
        if (!line.empty() && line[0] == '%') {
            if (line.substr(0, kPourpackComment.size()) == kPourpackComment) {
                if (have_comment)
                    bad_line(path, reader.line_number(),
                             "a second '% pourpack:' comment (the first is on line " + std::to_string(comment_line) +
                                 ")");
                if (!parse_pourpack_comment(line, comment))
                    bad_line(path, reader.line_number(),
                             "malformed comment " + quote(line) + ", expected '% pourpack: N discs, nodes " +
                                 "N+1..N+4 = " + wall_names(2) + "' (or the 6 walls of a 3D box)");
                have_comment = true;
                comment_line = reader.line_number();
                dimension = comment.dimension;
            }
            continue;
        }
        if (blank_line(line)) continue;
        have_size = true;
        break;
    }
    if (!have_size) bad_line(path, reader.line_number() + 1, "end of file before the size line 'N N NNZ'");
    const std::size_t size_line = reader.line_number();
    std::uint64_t rows = 0, cols = 0;
    if (split(line, tok, 3) != 3 || !parse_uint(tok[0], rows) || !parse_uint(tok[1], cols) ||
        !parse_uint(tok[2], h.nnz))
        bad_line(path, size_line, "expected the size line 'N N NNZ', found " + quote(line));
    if (rows != cols)
        bad_line(path, size_line,
                 "matrix is not square (" + std::to_string(rows) + " x " + std::to_string(cols) + ")");
    const auto walls = static_cast<std::uint64_t>(wall_count(dimension));
    if (rows < walls)
        bad_line(path, size_line,
                 "size " + std::to_string(rows) + " is below " + std::to_string(walls) + " (the " +
                     std::to_string(walls) + " walls of a " + std::to_string(dimension) + "D box are always nodes)");
    if (rows > std::uint64_t{std::numeric_limits<std::uint32_t>::max()} + 1)
        bad_line(path, size_line, "size " + std::to_string(rows) + " is too large");
    if (have_comment && rows != comment.particles + walls)
        bad_line(path, size_line,
                 "size " + std::to_string(rows) + " does not fit the comment on line " + std::to_string(comment_line) +
                     " (" + std::to_string(comment.particles) + " particles and " + std::to_string(walls) +
                     " walls make " + std::to_string(comment.particles + walls) + ")");
    h.nodes = rows;
    h.dimension = dimension;
    return h;
}

bool parse_mtx_entry(const std::string& path, std::size_t k, std::string_view line, Field field,
                     std::uint64_t discs, std::uint64_t nodes, Edge& e) {
    const std::size_t want = field == Field::Pattern ? 2 : 3;
    std::string_view tok[3];
    const std::size_t got = split(line, tok, want);
    if (got != want)
        bad_line(path, k, "expected " + std::string(want == 2 ? "'row col'" : "'row col value'") + ", found " + quote(line));
    std::uint64_t i = 0, j = 0;
    if (!parse_uint(tok[0], i)) bad_line(path, k, "row index " + quote(tok[0]) + " is not a positive integer");
    if (!parse_uint(tok[1], j)) bad_line(path, k, "column index " + quote(tok[1]) + " is not a positive integer");
    const auto pair = [&] {
        std::string text = "(";  // (appended: g++ 12 warns falsely on "(" + std::string, -Wrestrict)
        text += std::to_string(i);
        text += ", ";
        text += std::to_string(j);
        text += ')';
        return text;
    };
    if (i < 1 || i > nodes || j < 1 || j > nodes)
        bad_line(path, k, "index " + pair() + " out of range 1.." + std::to_string(nodes));
    if (i == j) bad_line(path, k, "diagonal entry " + pair());
    if (field == Field::Integer) {
        std::int64_t v = 0;
        const auto res = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), v);
        if (res.ec != std::errc() || res.ptr != tok[2].data() + tok[2].size())
            bad_line(path, k, "value " + quote(tok[2]) + " is not an integer");
        if (v == 0) return false;
    } else if (field == Field::Real) {
        double v = 0.0;
        if (!parse_double(tok[2], v) || !std::isfinite(v))
            bad_line(path, k, "value " + quote(tok[2]) + " is not a finite number");
        if (v == 0.0) return false;
    }
    // (An explicit zero is no contact, between walls too: returned above.)
    if (i > discs && j > discs)
        bad_line(path, k,
                 "entry " + pair() + " joins two walls (nodes " + std::to_string(discs + 1) + ".." + std::to_string(nodes) +
                     ")");
    // 1 <= i, j <= nodes <= 2^32: the 0-based indices fit 32 bits.
    const auto hi = static_cast<std::uint32_t>(std::max(i, j) - 1);
    const auto lo = static_cast<std::uint32_t>(std::min(i, j) - 1);
    e = Edge{hi, lo};
    return true;
}

}  // namespace pourpack::io::detail
