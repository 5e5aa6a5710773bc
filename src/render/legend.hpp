// The legend below a picture: a colour bar (radius, order) or a row of
// swatches (coordination, clusters, a single radius).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "canvas.hpp"

namespace pourpack::render::detail {

struct Legend {
    enum class Kind { None, Bar, Swatches };
    Kind kind = Kind::None;
    std::string title;
    double lo = 0.0, hi = 1.0;  ///< Bar: values at its two ends
    bool integer_ticks = false;
    std::vector<std::pair<Colour, std::string>> swatches;
    std::string note;  ///< after the swatches, e.g. "and 12 more"
};

/// Draws the legend in the band [x, x + w] x [y, y + h]; ui scales text and
/// sizes (ImageLayout::ui).
void draw_legend(Canvas& canvas, const Legend& legend, double x, double y, double w, double h, double ui);

}  // namespace pourpack::render::detail
