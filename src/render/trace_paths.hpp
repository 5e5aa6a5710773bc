// Recorded paths (trace.csv) drawn over a picture: a fall is a vertical line,
// a roll an arc around its pivot, flattened into short straight pieces so
// that both canvases draw them with plain lines.
#pragma once

#include <utility>
#include <vector>

#include "canvas.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::render::detail {

/// The path of one disc as points (in length units), a fall's infinite start
/// put at height `top`; arcs are cut into pieces of at most `max_step`
/// radians.
std::vector<std::pair<double, double>> trace_points(const DiscTrace& trace, double top, double max_step);

/// Draws every path in kTraceColour.
void draw_traces(Canvas& canvas, const std::vector<DiscTrace>& traces, const ImageLayout& layout);

}  // namespace pourpack::render::detail
