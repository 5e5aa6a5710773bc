#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pourpack::render::detail {

namespace {

constexpr double kOutlineAlpha = 0.45;

inline void put(std::uint32_t& pixel, std::uint32_t colour, double a) {
    pixel = (pixel & 0xFF000000u) | (mix(pixel, colour, a) & 0xFFFFFF);
}

}  // namespace

void raster_discs(cairo_surface_t* surface, const DiscLayer& d, const DeviceMap& map) {
    Pixels px(surface);
    if (!px.ok()) return;
    const int width = px.width, height = px.height;
    const double sx = map.sx, sy = map.sy, tx = map.tx, ty = map.ty;
    const Packing& p = d.packing;
    const ImageLayout& l = d.layout;
    const double scale = std::sqrt(std::abs(sx * sy));
    const double half = 0.5 * d.outline_width * scale;
    for (std::size_t i = 0; i < d.count; ++i) {
        const double cx = sx * l.px(p.x[i]) + tx, cy = sy * l.py(p.y[i]) + ty;
        const double r = p.r[i] * l.scale * scale;
        const double reach = r + half + 0.5;  // beyond it no pixel is touched
        // Discs smaller than a pixel: coverage scaled down towards their area.
        const double small = r < 0.5 ? 2.0 * r : 1.0;
        const std::uint32_t fill = d.colours[i] & 0xFFFFFF;
        const int y0 = std::max(0, static_cast<int>(std::floor(cy - reach)));
        const int y1 = std::min(height - 1, static_cast<int>(std::ceil(cy + reach)));
        const int x0 = std::max(0, static_cast<int>(std::floor(cx - reach)));
        const int x1 = std::min(width - 1, static_cast<int>(std::ceil(cx + reach)));
        // Pixels whose centre is this close are wholly inside the fill and
        // clear of the outline.
        const double solid = r - half - 0.71;
        const double solid2 = solid > 0.0 ? solid * solid : -1.0;
        for (int y = y0; y <= y1; ++y) {
            std::uint32_t* row = px.row(y);
            const double dy = y + 0.5 - cy;
            for (int x = x0; x <= x1; ++x) {
                const double dx = x + 0.5 - cx;
                const double dist2 = dx * dx + dy * dy;
                if (dist2 < solid2) {
                    row[x] = (row[x] & 0xFF000000u) | fill;
                    continue;
                }
                const double dist = std::sqrt(dist2);
                if (dist >= reach) continue;
                std::uint32_t pixel = row[x];
                const double a = small * clamp01(r - dist + 0.5);
                if (a > 0.0) pixel = mix(pixel, fill, a);
                if (half > 0.0) {
                    const double ring = clamp01(r + half - dist + 0.5) - clamp01(r - half - dist + 0.5);
                    if (ring > 0.0) pixel = mix(pixel, 0x000000, kOutlineAlpha * ring);
                }
                row[x] = (row[x] & 0xFF000000u) | (pixel & 0xFFFFFF);
            }
        }
    }
}

void raster_contacts(cairo_surface_t* surface, const ContactLayer& c, const DeviceMap& map) {
    Pixels px(surface);
    if (!px.ok()) return;
    const double scale = std::sqrt(std::abs(map.sx * map.sy));
    const double w = c.width * scale;
    // Lines thinner than a pixel: one pixel wide at proportionally less ink.
    const double half = 0.5 * std::max(w, 1.0), ink = std::min(w, 1.0);
    const double reach = half + 0.5;
    const std::uint32_t colour = c.colour & 0xFFFFFF;
    for_each_contact_segment(c, [&](double ax, double ay, double bx, double by) {
        ax = map.sx * ax + map.tx;
        bx = map.sx * bx + map.tx;
        ay = map.sy * ay + map.ty;
        by = map.sy * by + map.ty;
        const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        const int y0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - reach)));
        const int y1 = std::min(px.height - 1, static_cast<int>(std::ceil(std::max(ay, by) + reach)));
        for (int y = y0; y <= y1; ++y) {
            const double yc = y + 0.5;
            // The part of the segment within `reach` of this row, as a
            // parameter range, bounds the pixels to look at.
            double t0 = 0.0, t1 = 1.0;
            if (std::abs(dy) > 1e-12) {
                t0 = (yc - reach - ay) / dy;
                t1 = (yc + reach - ay) / dy;
                if (t0 > t1) std::swap(t0, t1);
                t0 = std::max(0.0, t0);
                t1 = std::min(1.0, t1);
                if (t0 > t1) {  // only an end cap reaches the row
                    t0 = t1 = (std::abs(yc - ay) < std::abs(yc - by)) ? 0.0 : 1.0;
                }
            }
            const double xa = ax + t0 * dx, xb = ax + t1 * dx;
            const int x0 = std::max(0, static_cast<int>(std::floor(std::min(xa, xb) - reach)));
            const int x1 = std::min(px.width - 1, static_cast<int>(std::ceil(std::max(xa, xb) + reach)));
            std::uint32_t* row = px.row(y);
            for (int x = x0; x <= x1; ++x) {
                const double qx = x + 0.5 - ax, qy = yc - ay;
                const double t = len2 > 0.0 ? clamp01((qx * dx + qy * dy) / len2) : 0.0;
                const double ex = qx - t * dx, ey = qy - t * dy;
                const double a = ink * clamp01(half - std::sqrt(ex * ex + ey * ey) + 0.5);
                if (a > 0.0) put(row[x], colour, a);
            }
        }
    });
}

}  // namespace pourpack::render::detail
