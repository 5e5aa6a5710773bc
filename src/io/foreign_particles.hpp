// Private helpers of the readers of packings made elsewhere (extxyz_reader.cpp,
// lammps_dump_reader.cpp): whitespace-separated fields, checked numbers, and
// the one place where the columns read become a ForeignParticles (dimension,
// id order, the file's box shifted to start at 0).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/foreign.hpp"

namespace pourpack::io::detail {

// The bounds both readers hold a hostile header to: no more columns or
// key=value pairs than kMaxColumns in one file, no more particles than
// kMaxParticles, so a header cannot make a reader allocate without bound.
inline constexpr std::size_t kMaxColumns = 4096;
inline constexpr std::uint64_t kMaxParticles = std::uint64_t{1} << 32;

/// Splits `line` at runs of spaces and tabs into `fields` (room for `max`);
/// returns how many there are, or max + 1 if there are more than max.
std::size_t split_words(std::string_view line, std::string_view* fields, std::size_t max) noexcept;

/// A finite number (a leading '+' allowed, as Fortran and C printf may write
/// it), else InputError "<path> line <line>: <what> '<text>' is not ...".
double finite_number(std::string_view text, const std::string& path, std::size_t line, const std::string& what);
/// A particle id: a whole number 0..2^64-1.
std::uint64_t id_number(std::string_view text, const std::string& path, std::size_t line);
/// A count (of particles, frames): a whole number at most `max`.
std::uint64_t count_number(std::string_view text, const std::string& path, std::size_t line, const std::string& what,
                           std::uint64_t max);

/// Case-insensitive equality of ASCII names.
bool same_name(std::string_view a, std::string_view b) noexcept;

/// The columns of one frame as read, in file order.
struct ParticleColumns {
    bool has_ids = false;
    bool has_z = false;
    std::vector<std::uint64_t> ids;
    std::array<std::vector<double>, 3> c;  // x, y, z
    std::vector<double> r;

    /// Room for `count` particles, but no more than the file could hold
    /// (`bytes` / 8: a header's count is not believed).
    void reserve(std::uint64_t count, std::size_t bytes);
};

/// The box a file gives: each axis from lo to hi, periodic or not.
struct FileBox {
    std::array<double, 3> lo{0.0, 0.0, 0.0};
    std::array<double, 3> hi{0.0, 0.0, 0.0};
    std::array<bool, 3> periodic{false, false, false};
    bool has_z = true;  ///< false: the file gave two axes only
    std::size_t line = 0;  ///< where the box was given
    std::string source;    ///< "Lattice", "BOX BOUNDS"
};

/// The frame read, as particles: the dimension (options, else 2 when there
/// is no z column or every z is equal), the particles sorted by id (ids must
/// be unique), coordinates shifted by the box's lower corner, and the box
/// (when the file gives one that pourpack can hold: periodic along every side
/// axis or none, never along gravity; otherwise ForeignParticles::box stays
/// empty and box_problem says why).
ForeignParticles finish_particles(ParticleColumns&& columns, const std::optional<FileBox>& box,
                                  const ForeignReadOptions& options, const std::string& path);

}  // namespace pourpack::io::detail
