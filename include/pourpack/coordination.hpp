// Coordination statistics away from the boundaries. The walls and the rough
// top surface lower a disc's coordination number; the paper (after its ref.
// [7]) excludes a zone of width 4 Rmax next to them.
#pragma once

#include <cstdint>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// Which discs lie in the interior: centre farther than zone * Rmax from the
/// side walls and the floor, and at least zone * Rmax below the top surface.
/// The top surface at abscissa x is the lowest disc top (y + r) among the
/// columns of width 2 Rmax within zone * Rmax of x, so a dip in a rough
/// surface counts as surface. With a lid the lid bounds it too.
std::vector<std::uint8_t> interior_mask(const Packing& packing, double zone);

/// The lowest point of the top surface: the minimum over columns of width
/// 2 Rmax of the highest disc top in the column (and the lid, if lower).
double lowest_surface(const Packing& packing);

struct CoordinationStats {
    std::size_t count = 0;  ///< discs counted
    double mean = 0.0;
    std::uint32_t min = 0;
    std::uint32_t max = 0;
};

/// Statistics of f_i (disc-disc contacts) over the discs with mask[i] != 0,
/// or over all discs when mask is empty.
CoordinationStats coordination_stats(const std::vector<std::uint32_t>& f, const std::vector<std::uint8_t>& mask);

}  // namespace pourpack
