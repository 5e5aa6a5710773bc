// The colours of pourpack's pictures: the colourings of the discs (by radius,
// coordination, placement order or cluster), their palettes, and the colour of
// every disc as drawn.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::render {

/// A colour as 0xRRGGBB.
using Colour = std::uint32_t;

inline constexpr Colour kBackground = 0xFFFFFF;
inline constexpr Colour kWallColour = 0x3A3A3A;
inline constexpr Colour kPlainDisc = 0xA6C8E0;  ///< Coloring::None

enum class Coloring {
    None,          ///< one colour for every disc
    Radius,        ///< continuous map over [Rmin, Rmax], with a colour bar
    Coordination,  ///< disc-disc contacts: blue below 4, yellow at 4, red above
    Order,         ///< placement index 1..n (the filling history), colour bar
    Cluster,       ///< connected component of the disc-disc contact graph
    /// Bond order over the contacts (bond_order.hpp), colour bar: |psi6| of
    /// discs on [0, 1]; local Steinhardt q6 of spheres on [0, 0.6] (fcc
    /// 0.575, hcp 0.485; above 0.6 the top colour).
    Psi6,
};

/// "none", "radius", "coordination", "order", "cluster", "psi6"; otherwise
/// InputError("--color: 'X' is not one of none|radius|coordination|order|cluster|psi6").
Coloring parse_coloring(std::string_view name);
const char* coloring_name(Coloring c) noexcept;

/// The continuous map (viridis-like, 9 stops interpolated linearly), t in
/// [0, 1], quantised to 256 levels.
Colour colour_map(double t) noexcept;
/// The coordination palette (f >= 8 share the last colour).
Colour coordination_colour(std::uint32_t f) noexcept;
/// The cluster palette: rank 0 is the largest cluster; isolated discs are grey.
Colour cluster_colour(std::uint32_t rank, std::size_t size) noexcept;

/// Connected components of the disc-disc contacts (wall contacts ignored):
/// per disc, the rank of its component by size, largest first (ties: the
/// component holding the smaller disc index first).
std::vector<std::uint32_t> contact_clusters(const ContactGraph& graph);

/// The colour of every disc, as drawn.
std::vector<Colour> disc_colours(const Packing& packing, const ContactGraph& graph, Coloring coloring);

}  // namespace pourpack::render
