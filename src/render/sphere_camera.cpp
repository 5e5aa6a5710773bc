#include "sphere_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "pourpack/error.hpp"
#include "io/number_text.hpp"

namespace pourpack::render::detail {

namespace {

constexpr double kReference = 1024.0;  // as image.hpp: the longer side of the drawing, px
constexpr double kMargin = 16.0;
constexpr double kLegend = 64.0;
constexpr int kMaxSide = 32767;
constexpr double kAzimuth = 30.0;   // degrees from the -y axis towards -x: the front and a little of the left side
constexpr double kDistance = 3.0;   // box diagonals from the centre: a mild perspective

}  // namespace

PerspectiveLayout perspective_layout(const Packing& p, const RenderOptions& o, double elevation_deg, bool legend) {
    using pourpack::detail::cross;
    using pourpack::detail::dot;
    using pourpack::detail::normalized;
    if (!(elevation_deg >= 5.0 && elevation_deg <= 85.0))
        throw InputError("render: the elevation '" + pourpack::detail::text_g(elevation_deg) + "' is not in 5..85 degrees");
    if (o.scale != 0.0 && o.width_px != 0) throw InputError("--scale and --width-px exclude each other: give one");
    if (o.scale != 0.0 && !(o.scale > 0.0 && std::isfinite(o.scale)))
        throw InputError("--scale: '" + pourpack::detail::text_g(o.scale) + "' is not a positive number");
    if (o.width_px != 0 && o.width_px < 64)
        throw InputError("--width-px: '" + std::to_string(o.width_px) + "' is below 64");
    const double L = p.box.width, W = p.box.depth;
    double H = p.box.has_lid() ? p.box.height : p.top();
    if (!(H > 0.0)) H = std::max(L, W);  // an empty open box: a cube
    if (!(L > 0.0 && W > 0.0 && std::isfinite(L) && std::isfinite(W) && std::isfinite(H)))
        throw InputError("render: the box " + pourpack::detail::text_g(L) + " x " + pourpack::detail::text_g(W) + " x " + pourpack::detail::text_g(H) + " cannot be drawn");

    PerspectiveLayout l;
    l.box_height = H;
    SphereCamera& c = l.camera;
    const double el = elevation_deg * std::numbers::pi / 180.0, az = kAzimuth * std::numbers::pi / 180.0;
    const Vec3 centre{L / 2.0, W / 2.0, H / 2.0};
    const double diagonal = std::sqrt(L * L + W * W + H * H);
    const double dist = kDistance * diagonal;
    const Vec3 back{-std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};  // centre -> eye
    c.eye = centre + dist * back;
    c.forward = -back;
    c.right = normalized(cross(c.forward, Vec3{0.0, 0.0, 1.0}));
    c.up = cross(c.right, c.forward);

    // Extent of the projection in tangent units (focal 1, axis at 0): the
    // box's corners and every sphere's projected circle.
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    auto add = [&](Vec3 q, double rad) {
        const Vec3 v = q - c.eye;
        const double d = dot(v, c.forward);
        const double sx = dot(v, c.right) / d, sy = dot(v, c.up) / d, sr = rad / d;
        x0 = std::min(x0, sx - sr);
        x1 = std::max(x1, sx + sr);
        y0 = std::min(y0, sy - sr);
        y1 = std::max(y1, sy + sr);
    };
    if (p.box.cylinder) {
        // The cylinder's top and bottom circles, not its bounding box's corners.
        const double rc = p.box.cyl_radius;
        for (int k = 0; k < 360; ++k) {
            const double t = k * std::numbers::pi / 180.0;
            for (const double z : {0.0, H}) add({rc + rc * std::cos(t), rc + rc * std::sin(t), z}, 0.0);
        }
    } else {
        for (int k = 0; k < 8; ++k) add({(k & 1) ? L : 0.0, (k & 2) ? W : 0.0, (k & 4) ? H : 0.0}, 0.0);
    }
    for (std::size_t i = 0; i < p.size(); ++i) add({p.x[i], p.y[i], p.z[i]}, p.r[i]);
    const double ex = x1 - x0, ey = y1 - y0, longer = std::max(ex, ey);

    // The same rule as image.hpp, with the projected extent in place of the
    // box: the focal length f plays the scale times the distance.
    double f = 0.0;
    if (o.scale > 0.0) {
        f = o.scale * dist;
    } else if (o.width_px > 0) {
        const double w = o.width_px;
        f = (w - 2.0 * kMargin) / ex;
        if (f * longer > kReference) f = w / (ex + 2.0 * kMargin * longer / kReference);
    } else {
        f = kReference / longer;
    }
    l.ui = std::max(1.0, f * longer / kReference);
    l.margin = kMargin * l.ui;
    l.legend_height = legend ? static_cast<int>(std::lround(kLegend * l.ui)) : 0;
    const double w = std::round(ex * f + 2.0 * l.margin);
    const double h = std::round(ey * f + 2.0 * l.margin) + l.legend_height;
    if (!(w >= 1.0 && h >= 1.0 && w <= kMaxSide && h <= kMaxSide))
        throw InputError("render: the picture would be " + pourpack::detail::text_g(w) + " x " + pourpack::detail::text_g(h) +
                         " px; each side must be 1.." + std::to_string(kMaxSide) + " (lower --scale or --width-px)");
    l.width = static_cast<int>(w);
    l.height = static_cast<int>(h);
    c.focal = f;
    c.ox = l.margin - x0 * f;
    c.oy = l.margin + y1 * f;
    return l;
}

}  // namespace pourpack::render::detail
