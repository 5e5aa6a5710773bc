// contacts.mtx (SPEC section 3): a symmetric pattern Matrix Market file of
// size (n+w) x (n+w), w = 4 walls in 2D and 6 in 3D, 1-based, each contact once
// with row > column; a comment line names the wall nodes.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/packing_rows.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/wall.hpp"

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

constexpr std::string_view kPourpackComment = "% pourpack:";

/// The comma-separated wall names of a box of dimension d, in node order.
std::string wall_names(int dimension) {
    std::string names;
    for (const Wall w : walls_of(dimension)) {
        if (!names.empty()) names += ',';
        names += wall_name(w);
    }
    return names;
}

/// What the comment line `% pourpack: N discs, nodes A..B = floor,left,...`
/// says: the particle count and the dimension (from the wall names).
struct PourpackComment {
    std::uint64_t particles = 0;
    int dimension = 2;
};

/// Parses the comment line (which starts with kPourpackComment); false if it
/// does not have that form or its numbers do not agree with each other.
bool parse_pourpack_comment(std::string_view line, PourpackComment& out) {
    std::string_view rest = line.substr(kPourpackComment.size());
    const auto skip_blanks = [&] {
        while (!rest.empty() && is_blank(rest.front())) rest.remove_prefix(1);
    };
    const auto number = [&](std::uint64_t& v) {
        std::size_t k = 0;
        while (k < rest.size() && rest[k] >= '0' && rest[k] <= '9') ++k;
        if (!detail::parse_uint(rest.substr(0, k), v)) return false;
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

}  // namespace

std::string detail::mtx_header(std::uint64_t discs, std::uint64_t nodes, std::uint64_t edges, int dimension) {
    std::string h = "%%MatrixMarket matrix coordinate pattern symmetric\n% pourpack: ";
    h += std::to_string(discs);
    h += dimension == 3 ? " spheres, nodes " : " discs, nodes ";
    h += std::to_string(discs + 1) + ".." + std::to_string(nodes) + " = ";
    h += wall_names(dimension);
    h += '\n';
    h += std::to_string(nodes) + ' ' + std::to_string(nodes) + ' ' + std::to_string(edges) + '\n';
    return h;
}

void detail::put_edge_rows_mtx(AtomicFile& file, const Edge* edges, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        file.put_uint(std::uint64_t{edges[k].row} + 1);
        file.put(' ');
        file.put_uint(std::uint64_t{edges[k].col} + 1);
        file.put('\n');
    }
}

void write_contacts_mtx(const std::string& path, const ContactGraph& graph) {
    const auto& edges = graph.edges();
    detail::AtomicFile file(path);
    file.append(detail::mtx_header(graph.discs(), graph.nodes(), edges.size(), graph.dimension()));
    detail::put_edge_rows_mtx(file, edges.data(), edges.size());
    file.commit();
}

ContactGraph read_contacts_mtx(const std::string& path, int dimension) {
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument("read_contacts_mtx: dimension must be 2 or 3");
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
                             "malformed comment " + detail::quote(line) + ", expected '% pourpack: N discs, nodes " +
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
    std::uint64_t rows = 0, cols = 0, nnz = 0;
    if (split(line, tok, 3) != 3 || !detail::parse_uint(tok[0], rows) || !detail::parse_uint(tok[1], cols) ||
        !detail::parse_uint(tok[2], nnz))
        bad_line(path, size_line, "expected the size line 'N N NNZ', found " + detail::quote(line));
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
    const std::uint64_t nodes = rows;
    const std::uint64_t n = nodes - walls;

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
                bad_line(path, k, "value " + detail::quote(tok[2]) + " is not an integer");
            if (v == 0) continue;
        } else if (field == Field::Real) {
            double v = 0.0;
            if (!detail::parse_double(tok[2], v) || !std::isfinite(v))
                bad_line(path, k, "value " + detail::quote(tok[2]) + " is not a finite number");
            if (v == 0.0) continue;
        }
        // (An explicit zero is no contact, between walls too: skipped above.)
        if (i > n && j > n)
            bad_line(path, k,
                     "entry " + pair() + " joins two walls (nodes " + std::to_string(n + 1) + ".." +
                         std::to_string(nodes) + ")");
        // 1 <= i, j <= nodes <= 2^32: the 0-based indices fit 32 bits.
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
    try {
        return ContactGraph(static_cast<std::size_t>(n), std::move(edges), dimension);
    } catch (const InputError& e) {  // every entry was checked above: not expected
        throw InputError(path + ": " + e.what());
    }
}

}  // namespace pourpack::io
