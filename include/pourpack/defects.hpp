// What is wrong with a packing made elsewhere, said plainly before anything is
// computed from it (docs/foreign-packings.md): pairs of particles that
// overlap, particles whose centres coincide, particles that cross the box.
// A pourpack packing has none of these (validate checks it); a DEM or MATLAB
// packing often has some, and then its contact numbers mean something else.
// O(n): the overlapping pairs are the contacts of ContactGraph::build with no
// gap, filtered by their depth.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pourpack/packing.hpp"

namespace pourpack {

struct DefectOptions {
    /// Set overlap of the packing (contacts.hpp contact_radius): particles
    /// touch at rho_i + rho_j; 0 for hard particles.
    double neck = 0.0;
    /// A pair overlaps, a particle crosses a wall, by more than
    /// tolerance * Rmax (validate's tolerance).
    double tolerance = 1e-9;
};

struct DefectReport {
    std::size_t particles = 0;
    int dimension = 2;
    double tolerance = 0.0;  ///< the absolute tolerance used: tolerance * Rmax

    /// Pairs closer than rho_i + rho_j - tolerance (coincident ones included).
    std::size_t overlapping_pairs = 0;
    double worst_overlap = 0.0;  ///< the largest rho_i + rho_j - D_ij
    /// Its pair, 0-based indices into the packing (smaller first).
    std::size_t worst_pair[2] = {0, 0};
    /// Every overlapping pair, 0-based (smaller first), as `render` marks them.
    std::vector<std::array<std::size_t, 2>> overlapping;
    /// Pairs whose centres are equal (D_ij = 0).
    std::size_t coincident_pairs = 0;
    std::size_t first_coincident[2] = {0, 0};  ///< 0-based, when there are any

    /// Particles crossing a wall (the lid only when the box has one) by more
    /// than the tolerance; along a periodic axis, centres outside [0, L).
    std::size_t outside = 0;
    double worst_outside = 0.0;  ///< how far the worst one reaches past its wall
    std::size_t worst_outside_particle = 0;  ///< 0-based
    std::string worst_outside_wall;          ///< its wall's name

    bool any() const noexcept { return overlapping_pairs > 0 || outside > 0; }
};

/// Finds the defects of `packing` in its box. Throws InputError when the
/// dimension is neither 2 nor 3.
DefectReport find_defects(const Packing& packing, const DefectOptions& options = {});

/// One line: "63 overlapping pairs (worst 2.41 between particles 17 and 18),
/// no coincident particles, 2 particles outside the box (worst 0.5 past the
/// right wall, particle 9)" or "no overlapping pairs, no particles outside the
/// box". `ids` (when not empty) are the particles' ids to name them by, else
/// they are numbered 1..n.
std::string describe(const DefectReport& report, const std::vector<std::uint64_t>& ids = {});

}  // namespace pourpack
