// Discs and contact segments painted straight into the pixels of a cairo
// image surface (PNG). cairo spends microseconds on every arc or line it fills
// or strokes (10^6 outlined discs took 15-25 s at 4096 px, their 2 * 10^6
// contacts as long again); scanning each shape's few pixels with an analytic
// coverage ramp one pixel wide takes a fraction of that and gives the same
// picture, composited on what is already there.
#pragma once

#include <cairo.h>

#include "canvas.hpp"

namespace pourpack::render::detail {

/// The picture's pixel coordinates mapped to the surface's device pixels:
/// x' = sx x + tx, y' = sy y + ty (the cairo context's matrix).
struct DeviceMap {
    double sx = 1.0, sy = 1.0, tx = 0.0, ty = 0.0;
};

/// Paints the discs into `surface` (an RGB24 image surface): each fill, then
/// its outline (black at 45 % opacity over r +- width/2).
void raster_discs(cairo_surface_t* surface, const DiscLayer& layer, const DeviceMap& map);

/// Paints the contact segments (round caps, opaque colour; layer.alpha is
/// ignored) into `surface`.
void raster_contacts(cairo_surface_t* surface, const ContactLayer& layer, const DeviceMap& map);

}  // namespace pourpack::render::detail
