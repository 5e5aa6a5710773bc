// Shaping a contact network before percolating it: the subgraph of chosen
// discs, and the top zone of a poured packing taken as touching the lid.
#pragma once

#include <cstdint>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// The subgraph of the kept discs: their disc-disc contacts and their wall
/// contacts, discs renumbered in order, the four walls kept. `ids`, when
/// given, receives the original id of each kept disc.
ContactGraph induced_subgraph(const ContactGraph& graph, const std::vector<bool>& keep,
                              std::vector<std::uint32_t>* ids = nullptr);

/// Discs whose top (y + r) lies within zone * rmax of the highest disc top:
/// treated as touching the lid of a poured packing, whose rough free surface
/// rarely touches it. zone <= 0 selects none.
std::vector<bool> top_zone(const Packing& packing, double zone, double rmax);

/// The graph with a disc-lid contact added for every marked disc that lacks
/// one.
ContactGraph with_lid_contacts(const ContactGraph& graph, const std::vector<bool>& touches_lid);

}  // namespace pourpack
