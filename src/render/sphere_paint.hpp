// Shaded spheres on a picture: each a projected circle lit from the upper
// left (diffuse plus a specular highlight, a thin dark outline), painted far
// to near. PNG pixels are shaded one by one (as raster.hpp paints discs);
// vector output gets one radial gradient per sphere sampled from the same
// shading, so the two look alike.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <vector>

#include "pourpack/render/colour.hpp"
#include "raster.hpp"

namespace pourpack::render::detail {

/// A sphere as drawn: its projected centre and radius in picture pixels.
struct SphereSprite {
    double cx, cy, r;
    Colour colour;
};

/// Light reflected at the point (u, v) of a sphere's disc, in units of its
/// radius (u to the right, v up, u^2 + v^2 <= 1), over `colour`.
Colour shade_sphere(Colour colour, double u, double v) noexcept;

/// Drops the sprites (given far to near) that nearer ones cover entirely in
/// a width x height picture, or that lie outside it: they would not change a
/// pixel. `outline` as for painting.
void cull_hidden(std::vector<SphereSprite>& far_to_near, int width, int height, double outline);

/// Paints the sprites in order into an RGB24 image surface.
void raster_spheres(cairo_surface_t* surface, const std::vector<SphereSprite>& sprites, double outline,
                    const DeviceMap& map);

/// Fills the sprites in order with cairo (PDF, SVG): a radial gradient each,
/// then the outline.
void vector_spheres(cairo_t* cr, const std::vector<SphereSprite>& sprites, double outline);

}  // namespace pourpack::render::detail
