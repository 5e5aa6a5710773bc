// The colour of each disc and the matching legend, for a colouring. The colour
// scale comes from the whole packing, so that the frames of the filling
// process keep their colours; the colours themselves are computed for the
// discs shown (coordination and clusters of the partial packing).
#pragma once

#include <vector>

#include "legend.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render::detail {

struct ColourScale {
    Coloring coloring = Coloring::None;
    double lo = 0.0, hi = 0.0;  ///< radius range, or 1..n for the order
};

ColourScale colour_scale(const Packing& full, const RenderOptions& options);

struct DiscStyle {
    std::vector<Colour> colours;  ///< one per disc of the packing shown
    Legend legend;
};

/// `graph` covers exactly the discs of `shown`.
DiscStyle style_discs(const Packing& shown, const ContactGraph& graph, const ColourScale& scale);

}  // namespace pourpack::render::detail
