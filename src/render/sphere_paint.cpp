#include "sphere_paint.hpp"

#include "raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace pourpack::render::detail {

namespace {

constexpr double kOutlineAlpha = 0.55;
constexpr double kAmbient = 0.30;  // the unlit side keeps this share of its colour
constexpr double kSpecular = 0.55;

// Light from the upper left, in front: (right, up, towards the viewer).
struct Light {
    double lx, ly, lz;  // unit light direction
    double hx, hy, hz;  // unit half vector between the light and the viewer
};

Light make_light() {
    const double n = std::sqrt(0.45 * 0.45 + 0.55 * 0.55 + 0.70 * 0.70);
    const double lx = -0.45 / n, ly = 0.55 / n, lz = 0.70 / n;
    const double m = std::sqrt(lx * lx + ly * ly + (lz + 1.0) * (lz + 1.0));
    return {lx, ly, lz, lx / m, ly / m, (lz + 1.0) / m};
}
const Light kLight = make_light();

// Pixels whose centre is this close to a sprite's centre are painted opaque
// with its shading and clear of its outline (see raster_spheres).
inline double solid_radius(double r, double half) { return r - half - 0.71; }

inline double outline_half(double r, double outline) { return r < 1.5 ? 0.0 : 0.5 * outline; }

}  // namespace

Colour shade_sphere(Colour colour, double u, double v) noexcept {
    const double w = std::sqrt(std::max(0.0, 1.0 - u * u - v * v));
    const double diffuse = std::max(0.0, u * kLight.lx + v * kLight.ly + w * kLight.lz);
    double s = std::max(0.0, u * kLight.hx + v * kLight.hy + w * kLight.hz);
    s *= s;  // s^32: a small, sharp highlight
    s *= s;
    s *= s;
    s *= s;
    s *= s;
    const double k = kAmbient + (1.0 - kAmbient) * diffuse, spec = kSpecular * s;
    Colour out = 0;
    for (int shift = 0; shift <= 16; shift += 8) {
        const double c = k * ((colour >> shift) & 0xFF);
        out |= static_cast<Colour>(c + (255.0 - c) * spec + 0.5) << shift;  // in [0, 255.5)
    }
    return out;
}

void cull_hidden(std::vector<SphereSprite>& sprites, int width, int height, double outline) {
    if (width <= 0 || height <= 0) return;
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    std::vector<std::uint8_t> keep(sprites.size(), 0);
    for (std::size_t k = sprites.size(); k-- > 0;) {  // near to far
        const SphereSprite& s = sprites[k];
        const double half = outline_half(s.r, outline);
        const double reach = s.r + half + 0.5;
        const int x0 = std::max(0, static_cast<int>(std::floor(s.cx - reach)));
        const int x1 = std::min(width - 1, static_cast<int>(std::ceil(s.cx + reach)));
        const int y0 = std::max(0, static_cast<int>(std::floor(s.cy - reach)));
        const int y1 = std::min(height - 1, static_cast<int>(std::ceil(s.cy + reach)));
        // Covered: strictly inside the opaque part of a nearer sprite.
        const double solid = solid_radius(s.r, half) - 0.3;
        const double solid2 = solid > 0.0 ? solid * solid : -1.0;
        const double reach2 = reach * reach;
        bool visible = false;
        for (int y = y0; y <= y1 && !visible; ++y) {
            const std::uint8_t* row = covered.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
            const double dy = y + 0.5 - s.cy;
            for (int x = x0; x <= x1 && !visible; ++x) {
                const double dx = x + 0.5 - s.cx;
                visible = dx * dx + dy * dy < reach2 && !row[x];
            }
        }
        if (!visible) continue;
        keep[k] = 1;
        for (int y = y0; y <= y1; ++y) {
            std::uint8_t* row = covered.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
            const double dy = y + 0.5 - s.cy;
            for (int x = x0; x <= x1; ++x) {
                const double dx = x + 0.5 - s.cx;
                if (dx * dx + dy * dy < solid2) row[x] = 1;
            }
        }
    }
    std::size_t out = 0;
    for (std::size_t k = 0; k < sprites.size(); ++k)
        if (keep[k]) sprites[out++] = sprites[k];
    sprites.resize(out);
}

void raster_spheres(cairo_surface_t* surface, const std::vector<SphereSprite>& sprites, double outline,
                    const DeviceMap& map) {
    Pixels px(surface);
    if (!px.ok()) return;
    const double scale = std::sqrt(std::abs(map.sx * map.sy));
    for (const SphereSprite& s : sprites) {
        const double cx = map.sx * s.cx + map.tx, cy = map.sy * s.cy + map.ty, r = s.r * scale;
        const double half = outline_half(r, outline * scale);
        const double reach = r + half + 0.5;
        const double small = r < 0.5 ? 2.0 * r : 1.0;  // sub-pixel spheres: less ink
        const int x0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
        const int x1 = std::min(px.width - 1, static_cast<int>(std::ceil(cx + reach)));
        const int y0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
        const int y1 = std::min(px.height - 1, static_cast<int>(std::ceil(cy + reach)));
        const double solid = solid_radius(r, half);
        const double solid2 = solid > 0.0 ? solid * solid : -1.0;
        const double inv = r > 0.0 ? 1.0 / r : 0.0;
        for (int y = y0; y <= y1; ++y) {
            std::uint32_t* row = px.row(y);
            const double dy = y + 0.5 - cy;
            for (int x = x0; x <= x1; ++x) {
                const double dx = x + 0.5 - cx, d2 = dx * dx + dy * dy;
                if (d2 >= reach * reach) continue;
                const Colour lit = shade_sphere(s.colour, dx * inv, -dy * inv);
                if (d2 < solid2) {
                    row[x] = (row[x] & 0xFF000000u) | lit;
                    continue;
                }
                const double dist = std::sqrt(d2);
                std::uint32_t pixel = row[x];
                const double a = small * clamp01(r - dist + 0.5);
                if (a > 0.0) pixel = mix(pixel, lit, a);
                if (half > 0.0) {
                    const double ring = clamp01(r + half - dist + 0.5) - clamp01(r - half - dist + 0.5);
                    if (ring > 0.0) pixel = mix(pixel, 0x000000, kOutlineAlpha * ring);
                }
                row[x] = (row[x] & 0xFF000000u) | (pixel & 0xFFFFFF);
            }
        }
    }
}

void vector_spheres(cairo_t* cr, const std::vector<SphereSprite>& sprites, double outline) {
    // The gradient's focus sits at the highlight, its outer circle is the
    // sphere; the colour at parameter t is the shading averaged over the
    // gradient's circle of parameter t (centre F + t (C - F), radius t r), the
    // same for every sphere of one colour.
    static constexpr std::array<double, 10> kStops{0.0, 0.06, 0.15, 0.27, 0.4, 0.53, 0.66, 0.78, 0.9, 1.0};
    constexpr int kRing = 24;
    const double fu = kLight.hx, fv = kLight.hy;  // highlight, in units of the radius
    std::unordered_map<Colour, std::array<Colour, kStops.size()>> ramps;
    auto ramp = [&](Colour colour) -> const std::array<Colour, kStops.size()>& {
        auto [it, fresh] = ramps.try_emplace(colour);
        if (!fresh) return it->second;
        for (std::size_t k = 0; k < kStops.size(); ++k) {
            const double t = kStops[k];
            double sum[3] = {0.0, 0.0, 0.0};
            for (int j = 0; j < kRing; ++j) {
                const double a = 2.0 * std::numbers::pi * j / kRing;
                double u = fu * (1.0 - t) + t * std::cos(a), v = fv * (1.0 - t) + t * std::sin(a);
                const double m = std::sqrt(u * u + v * v);
                if (m > 1.0) u /= m, v /= m;
                const Colour c = shade_sphere(colour, u, v);
                for (int ch = 0; ch < 3; ++ch) sum[ch] += (c >> (16 - 8 * ch)) & 0xFF;
            }
            Colour mean = 0;
            for (int ch = 0; ch < 3; ++ch)
                mean |= static_cast<Colour>(sum[ch] / kRing + 0.5) << (16 - 8 * ch);
            it->second[k] = mean;
        }
        return it->second;
    };
    for (const SphereSprite& s : sprites) {
        const double fx = s.cx + fu * s.r, fy = s.cy - fv * s.r;
        cairo_pattern_t* g = cairo_pattern_create_radial(fx, fy, 0.0, s.cx, s.cy, s.r);
        const auto& stops = ramp(s.colour);
        for (std::size_t k = 0; k < kStops.size(); ++k) {
            const Colour c = stops[k];
            cairo_pattern_add_color_stop_rgb(g, kStops[k], ((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0,
                                             (c & 0xFF) / 255.0);
        }
        cairo_new_path(cr);
        cairo_arc(cr, s.cx, s.cy, s.r, 0.0, 2.0 * std::numbers::pi);
        cairo_set_source(cr, g);
        if (outline > 0.0 && s.r >= 1.5) {
            cairo_fill_preserve(cr);
            cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, kOutlineAlpha);
            cairo_set_line_width(cr, outline);
            cairo_stroke(cr);
        } else {
            cairo_fill(cr);
        }
        cairo_pattern_destroy(g);
    }
}

}  // namespace pourpack::render::detail
