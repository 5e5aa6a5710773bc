// The overlapping pairs of a packing from elsewhere, marked on its picture.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "canvas.hpp"

namespace pourpack::render::detail {

/// Rings both discs of every pair (just inside their edge) and joins their
/// centres (the nearest image across a periodic seam), in kOverlapColour.
void draw_overlaps(Canvas& canvas, const Packing& packing, const std::vector<std::array<std::size_t, 2>>& pairs,
                   const ImageLayout& layout);

}  // namespace pourpack::render::detail
