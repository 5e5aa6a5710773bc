// Recorded paths (trace.csv) drawn over a picture: in 2D a fall is a vertical
// line, a roll an arc around its pivot; in 3D a roll is the arc the sphere
// engine followed (trace.hpp). Arcs are flattened into short straight pieces
// so that every canvas draws them with plain lines.
#pragma once

#include <utility>
#include <vector>

#include "canvas.hpp"
#include "geometry/vec3.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::render::detail {

/// The path of one disc as points (in length units), a fall's infinite start
/// put at height `top`; arcs are cut into pieces of at most `max_step`
/// radians.
std::vector<std::pair<double, double>> trace_points(const DiscTrace& trace, double top, double max_step);

/// The path of one sphere (trace.dimension == 3) as polylines of centres, a
/// fall's infinite start put at height `top` (when above it). Each roll is
/// sampled on its recorded arc C + radius (cos s e1 + sin s e2) at most
/// `max_step` radians apart and ends exactly at the recorded end. A new
/// polyline starts where a segment does not start at the previous end (a
/// periodic box wraps the centre back between segments).
std::vector<std::vector<pourpack::detail::Vec3>> trace_points_3d(const DiscTrace& trace, double top, double max_step);

/// Draws every path in kTraceColour.
void draw_traces(Canvas& canvas, const std::vector<DiscTrace>& traces, const ImageLayout& layout);

}  // namespace pourpack::render::detail
