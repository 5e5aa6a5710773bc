// Discs and contact segments painted straight into the pixels of a cairo
// image surface (PNG). cairo spends microseconds on every arc or line it fills
// or strokes (10^6 outlined discs took 15-25 s at 4096 px, their 2 * 10^6
// contacts as long again); scanning each shape's few pixels with an analytic
// coverage ramp one pixel wide takes a fraction of that and gives the same
// picture, composited on what is already there.
#pragma once

#include <cairo.h>

#include <cstddef>
#include <cstdint>

#include "canvas.hpp"

namespace pourpack::render::detail {

/// v clamped to [0, 1].
inline double clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

/// Colour c (0xRRGGBB) mixed over the pixel with weight a.
inline std::uint32_t mix(std::uint32_t pixel, std::uint32_t c, double a) {
    std::uint32_t out = 0;
    for (int shift = 0; shift <= 16; shift += 8) {
        const double p = (pixel >> shift) & 0xFF, q = (c >> shift) & 0xFF;
        out |= static_cast<std::uint32_t>(p + (q - p) * a + 0.5) << shift;
    }
    return out;
}

/// The pixels of an image surface, between flush() and mark_dirty().
class Pixels {
public:
    explicit Pixels(cairo_surface_t* s) : surface_(s) {
        cairo_surface_flush(s);
        data_ = cairo_image_surface_get_data(s);
        width = cairo_image_surface_get_width(s);
        height = cairo_image_surface_get_height(s);
        stride_ = cairo_image_surface_get_stride(s);
    }
    ~Pixels() { cairo_surface_mark_dirty(surface_); }
    Pixels(const Pixels&) = delete;
    Pixels& operator=(const Pixels&) = delete;

    bool ok() const noexcept { return data_ != nullptr; }
    std::uint32_t* row(int y) const noexcept {
        return reinterpret_cast<std::uint32_t*>(data_ + static_cast<std::ptrdiff_t>(y) * stride_);
    }
    int width = 0, height = 0;

private:
    cairo_surface_t* surface_;
    unsigned char* data_ = nullptr;
    int stride_ = 0;
};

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
