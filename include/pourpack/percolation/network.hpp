// Shaping a contact network before percolating it: the subgraph of chosen
// discs, the top zone of a poured packing taken as touching the lid, and the
// geometry of the network's discs (positions, periodic axes).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// Where the discs (spheres) of a network are: `dimension` coordinates each
/// (x, y and, in 3D, z; the last is the height), and the side axes that wrap
/// around (periodic boundaries, SPEC section 7). Views: the arrays must
/// outlive it. Empty (no positions) is allowed: then nothing wraps and there
/// is no fractal dimension.
struct NetworkGeometry {
    int dimension = 2;
    std::span<const double> x, y, z;
    /// The period of side axis 0 (x) and 1 (y, 3D) when it wraps, else 0.
    std::array<double, 2> period{0.0, 0.0};

    bool has_positions() const noexcept { return !x.empty() || !y.empty() || !z.empty(); }
    std::span<const double> coord(int axis) const noexcept { return axis == 0 ? x : axis == 1 ? y : z; }
    /// Whether side axis `axis` wraps around (never the vertical one).
    bool wraps(int axis) const noexcept { return axis >= 0 && axis < 2 && axis < dimension - 1 && period[static_cast<std::size_t>(axis)] > 0.0; }
    bool periodic() const noexcept { return wraps(0) || wraps(1); }

    /// The packing's centres and its box's periodic axes.
    static NetworkGeometry of(const Packing& packing) noexcept;
    /// Points in the plane, no periodic axis.
    static NetworkGeometry plane(std::span<const double> x, std::span<const double> y) noexcept;
};

/// The subgraph of the kept discs: their disc-disc contacts and their wall
/// contacts, discs renumbered in order, the walls kept. `ids`, when given,
/// receives the original id of each kept disc.
ContactGraph induced_subgraph(const ContactGraph& graph, const std::vector<bool>& keep,
                              std::vector<std::uint32_t>* ids = nullptr);

/// The kept particles of a packing (same box), in order: the positions of an
/// induced_subgraph with the same mask.
Packing induced_packing(const Packing& packing, const std::vector<bool>& keep);

/// Particles whose top (height + r; y in 2D, z in 3D) lies within zone * rmax
/// of the highest top: treated as touching the lid of a poured packing, whose
/// rough free surface rarely touches it. zone <= 0 selects none.
std::vector<bool> top_zone(const Packing& packing, double zone, double rmax);

/// The graph with a disc-lid contact added for every marked disc that lacks
/// one.
ContactGraph with_lid_contacts(const ContactGraph& graph, const std::vector<bool>& touches_lid);

}  // namespace pourpack
