// The parsing of contacts.mtx shared by the whole-file reader and writer
// (matrix_market.cpp) and the streamed reader of validate_streamed
// (packing_file_stream.cpp): blank-separated tokens, the "% pourpack:"
// comment naming the wall nodes, the header (banner, comments, size line) and
// an entry line, with their checks and messages. Private to the io/ sources.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "pourpack/contacts.hpp"

namespace pourpack::io::detail {

inline bool is_blank(char c) noexcept { return c == ' ' || c == '\t'; }

/// Splits `line` at runs of blanks into at most `max` tokens; returns the
/// number of tokens found, or max + 1 if there are more.
std::size_t split(std::string_view line, std::string_view* tokens, std::size_t max);

inline bool blank_line(std::string_view line) noexcept {
    return std::all_of(line.begin(), line.end(), is_blank);
}

/// Equal but for ASCII case.
bool iequals(std::string_view a, std::string_view b) noexcept;

/// The banner's field: what an entry line holds after "row col".
enum class Field { Pattern, Integer, Real };

inline constexpr std::string_view kPourpackComment = "% pourpack:";

/// The comma-separated wall names of a box of dimension d, in node order.
std::string wall_names(int dimension);

/// What the comment line `% pourpack: N discs, nodes A..B = floor,left,...`
/// says: the particle count and the dimension (from the wall names).
struct PourpackComment {
    std::uint64_t particles = 0;
    int dimension = 2;
};

/// Parses the comment line (which starts with kPourpackComment); false if it
/// does not have that form or its numbers do not agree with each other.
bool parse_pourpack_comment(std::string_view line, PourpackComment& out);

/// What the header of a contacts.mtx says.
struct MtxHeader {
    Field field = Field::Pattern;
    std::uint64_t nnz = 0;    ///< the entries the size line declares
    std::uint64_t nodes = 0;  ///< the matrix's size: particles + walls
    int dimension = 2;        ///< the pourpack comment's, else the one given
};

/// Reads the banner, the comments and the size line from `reader` (at the
/// start of `path`), `dimension` (2 or 3) the box's unless the pourpack
/// comment says otherwise. Throws InputError (bad_line) on a malformed header.
MtxHeader read_mtx_header(LineReader& reader, const std::string& path, int dimension);

/// Parses entry line `line` (line k of `path`; neither a comment nor blank)
/// of a matrix of `nodes` nodes, the first `discs` of them particles: false
/// for an explicit zero of an integer or real matrix (no contact), else true
/// with `e` the entry as row > col, 0-based. Throws InputError (bad_line).
bool parse_mtx_entry(const std::string& path, std::size_t k, std::string_view line, Field field, std::uint64_t discs,
                     std::uint64_t nodes, Edge& e);

}  // namespace pourpack::io::detail
