// The perspective picture of spheres.hpp: floor and far edges of the box,
// the shaded spheres far to near, the near edges over them, the legend.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "cairo_canvas.hpp"
#include "encode.hpp"
#include "legend.hpp"
#include "sphere_camera.hpp"
#include "sphere_paint.hpp"
#include "sphere_scene.hpp"
#include "sphere_style.hpp"
#include "trace_paths.hpp"

namespace pourpack::render::detail {

namespace {

constexpr Colour kFloor = 0xE9E9E6;
constexpr double kNearEdgeAlpha = 0.5;  // the edges in front of the pile, so it shows through
constexpr double kRimAlpha = 0.3;       // the top rim of an open box
// The contact network (as the 2D picture: red on plain spheres, near-black on
// coloured ones) is drawn over the spheres faded towards the background by
// kWash, so that the whole network shows; the far end of the network is
// drawn at kFarAlpha, the near end opaque.
constexpr Colour kContactsOnPlain = 0xB2182B;
constexpr Colour kContactsOnColour = 0x1A1A1A;
constexpr double kWash = 0.6;
constexpr double kFarAlpha = 0.35;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Frame {
    std::array<Vec3, 8> corner;  // bit 0: x = L, bit 1: y = W, bit 2: z = top
    int nearest = 0;             // the bottom corner nearest the camera
};

Frame box_frame(const Packing& p, const PerspectiveLayout& l) {
    Frame f;
    for (int k = 0; k < 8; ++k)
        f.corner[static_cast<std::size_t>(k)] = {(k & 1) ? p.box.width : 0.0, (k & 2) ? p.box.depth : 0.0,
                                                 (k & 4) ? l.box_height : 0.0};
    double best = 0.0;
    for (int k = 0; k < 4; ++k) {
        const double d = pourpack::detail::norm2(f.corner[static_cast<std::size_t>(k)] - l.camera.eye);
        if (k == 0 || d < best) {
            best = d;
            f.nearest = k;
        }
    }
    return f;
}

void edge(cairo_t* cr, const SphereCamera& c, Vec3 a, Vec3 b) {
    double x0, y0, x1, y1;
    c.project(a, x0, y0);
    c.project(b, x1, y1);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
}

// The 12 edges as corner pairs: 4 on the floor, 4 vertical, 4 on the top.
constexpr std::array<std::pair<int, int>, 12> kEdges{{{0, 1}, {1, 3}, {3, 2}, {2, 0}, {0, 4}, {1, 5},
                                                      {2, 6}, {3, 7}, {4, 5}, {5, 7}, {7, 6}, {6, 4}}};

void draw_cylinder_frame(cairo_t* cr, const Packing& p, const PerspectiveLayout& l, bool near);

/// Strokes the box's edges that are behind the pile (near = false) or in
/// front of it (near = true): in front are the edges at the nearest bottom
/// corner and the top rectangle (the lid, or for an open box the rim at the
/// pile's top, fainter); the near ones but the floor's are translucent, so
/// the pile shows through.
void draw_frame(cairo_t* cr, const Packing& p, const PerspectiveLayout& l, bool near) {
    if (p.box.cylinder) {
        draw_cylinder_frame(cr, p, l, near);
        return;
    }
    const Frame f = box_frame(p, l);
    const SphereCamera& c = l.camera;
    if (!near) {  // the floor, lightly filled
        cairo_new_path(cr);
        for (int k : {0, 1, 3, 2}) {
            double x, y;
            c.project(f.corner[static_cast<std::size_t>(k)], x, y);
            if (k == 0) cairo_move_to(cr, x, y);
            else cairo_line_to(cr, x, y);
        }
        cairo_close_path(cr);
        set_colour(cr, kFloor);
        cairo_fill(cr);
    }
    cairo_set_line_width(cr, 1.5 * l.ui);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    enum Group { Far, NearFloor, NearSide, Top };
    auto group = [&](std::size_t e) {
        const auto [a, b] = kEdges[e];
        if (e >= 8) return Top;
        if (a != f.nearest && b != f.nearest) return Far;
        return e < 4 ? NearFloor : NearSide;
    };
    const double top_alpha = p.box.has_lid() ? kNearEdgeAlpha : kRimAlpha;
    for (const Group g : {Far, NearFloor, NearSide, Top}) {
        if ((g == Far) == near) continue;
        cairo_new_path(cr);
        for (std::size_t e = 0; e < kEdges.size(); ++e)
            if (group(e) == g)
                edge(cr, c, f.corner[static_cast<std::size_t>(kEdges[e].first)],
                     f.corner[static_cast<std::size_t>(kEdges[e].second)]);
        set_colour(cr, kWallColour, g == NearSide ? kNearEdgeAlpha : g == Top ? top_alpha : 1.0);
        cairo_stroke(cr);
    }
}

/// A cylinder's outline in place of the box's edges: the floor's ellipse
/// (filled), its far arc and the two silhouette lines behind the pile
/// (near = false); the floor's near arc, and the top ellipse (the lid, or
/// for an open cylinder the rim at the pile's top, fainter) in front. A point
/// of the circle faces the eye when its outward normal n satisfies
/// n . (eye - point) > 0; the silhouette generators are where that is 0:
/// A cos t + B sin t = Rc with (A, B) the eye's offset from the axis, so
/// t = phi +- acos(Rc / |(A, B)|).
void draw_cylinder_frame(cairo_t* cr, const Packing& p, const PerspectiveLayout& l, bool near) {
    const SphereCamera& c = l.camera;
    const double rc = p.box.cyl_radius, top = l.box_height;
    const double ax = l.camera.eye.x - rc, ay = l.camera.eye.y - rc;
    const double phi = std::atan2(ay, ax), reach = std::hypot(ax, ay);
    const double half = reach > rc ? std::acos(rc / reach) : 0.0;  // the eye over the disc: no silhouette
    auto at = [&](double t, double z) { return Vec3{rc + rc * std::cos(t), rc + rc * std::sin(t), z}; };
    // The arc from t0 to t1 at height z, as a polyline of about one point per degree.
    auto arc = [&](double t0, double t1, double z, bool start) {
        const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(t1 - t0) / (std::numbers::pi / 180.0))));
        for (int k = 0; k <= steps; ++k) {
            double x, y;
            c.project(at(t0 + (t1 - t0) * k / steps, z), x, y);
            if (k == 0 && start) cairo_move_to(cr, x, y);
            else cairo_line_to(cr, x, y);
        }
    };
    const double two_pi = 2.0 * std::numbers::pi;
    cairo_set_line_width(cr, 1.5 * l.ui);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (!near) {
        cairo_new_path(cr);
        arc(0.0, two_pi, 0.0, true);
        cairo_close_path(cr);
        set_colour(cr, kFloor);
        cairo_fill(cr);
        // The far arc of the floor: the normals facing away, phi + half .. phi + 2 pi - half.
        cairo_new_path(cr);
        arc(phi + half, phi + two_pi - half, 0.0, true);
        for (const double t : {phi + half, phi - half}) {
            double x0, y0, x1, y1;
            c.project(at(t, 0.0), x0, y0);
            c.project(at(t, top), x1, y1);
            cairo_move_to(cr, x0, y0);
            cairo_line_to(cr, x1, y1);
        }
        set_colour(cr, kWallColour, 1.0);
        cairo_stroke(cr);
        return;
    }
    cairo_new_path(cr);
    arc(phi - half, phi + half, 0.0, true);
    set_colour(cr, kWallColour, 1.0);
    cairo_stroke(cr);
    cairo_new_path(cr);
    arc(0.0, two_pi, top, true);
    cairo_close_path(cr);
    set_colour(cr, kWallColour, p.box.has_lid() ? kNearEdgeAlpha : kRimAlpha);
    cairo_stroke(cr);
}

/// The spheres as projected circles, far to near.
std::vector<SphereSprite> sprites(const Packing& p, const std::vector<Colour>& colours, const SphereCamera& c) {
    const std::size_t n = p.size();
    std::vector<std::pair<double, std::uint32_t>> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[i] = {pourpack::detail::norm2(Vec3{p.x[i], p.y[i], p.z[i]} - c.eye), static_cast<std::uint32_t>(i)};
    // Non-overlapping spheres of one size are drawn correctly by the distance
    // of their centres from the eye; mixed sizes nearly always.
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<SphereSprite> out(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = order[k].second;
        const Vec3 q{p.x[i], p.y[i], p.z[i]};
        SphereSprite& s = out[k];
        c.project(q, s.cx, s.cy);
        s.r = c.focal * p.r[i] / c.depth(q);
        s.colour = colours[i];
    }
    return out;
}

/// The contact network: a segment from centre to centre for every touching
/// pair (periodic: to the partner's image nearest the lower-numbered sphere)
/// and from the centre to the contact point on the wall for every wall
/// contact; drawn far to near by the depth of their midpoints, nearer ones
/// wider (the perspective) and more opaque.
void draw_contacts(cairo_t* cr, const Packing& p, const ContactGraph& g, const PerspectiveLayout& l,
                   double width, Colour colour) {
    struct Segment {
        double depth;
        Vec3 a, b;
    };
    std::vector<Segment> segments;
    segments.reserve(g.edges().size());
    const std::size_t n = g.discs();
    for (const Edge& e : g.edges()) {
        const std::size_t j = e.col;
        const Vec3 a{p.x[j], p.y[j], p.z[j]};
        Vec3 b = a;
        if (e.row < n) {
            const std::size_t i = e.row;
            b = {a.x + p.box.min_image(0, p.x[i] - a.x), a.y + p.box.min_image(1, p.y[i] - a.y), p.z[i]};
        } else {
            const Wall w = g.wall_of_node(e.row);
            if (p.box.cylinder && w == Wall::Left) {
                // The contact point on the curved wall: out from the axis through the centre.
                const double rc = p.box.cyl_radius, dx = a.x - rc, dy = a.y - rc, d = std::hypot(dx, dy);
                if (d > 0.0) b = {rc + rc * dx / d, rc + rc * dy / d, a.z};
                segments.push_back({l.camera.depth(0.5 * (a + b)), a, b});
                continue;
            }
            switch (w) {
                case Wall::Floor: b.z = 0.0; break;
                case Wall::Left: b.x = 0.0; break;
                case Wall::Right: b.x = p.box.width; break;
                case Wall::Front: b.y = 0.0; break;
                case Wall::Back: b.y = p.box.depth; break;
                case Wall::Lid: b.z = l.box_height; break;
            }
        }
        segments.push_back({l.camera.depth(0.5 * (a + b)), a, b});
    }
    if (segments.empty()) return;
    std::sort(segments.begin(), segments.end(), [](const Segment& u, const Segment& v) { return u.depth > v.depth; });
    // The depth cue over the box's depth range, whatever part of it the network fills.
    double near = kInfinity, far = -kInfinity;
    for (const Vec3 c : box_frame(p, l).corner) {
        near = std::min(near, l.camera.depth(c));
        far = std::max(far, l.camera.depth(c));
    }
    const double centre = l.camera.depth({p.box.width / 2.0, p.box.depth / 2.0, l.box_height / 2.0});
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const Segment& s : segments) {
        const double t = std::clamp(far > near ? (far - s.depth) / (far - near) : 1.0, 0.0, 1.0);  // 0 far, 1 near
        double x0, y0, x1, y1;
        l.camera.project(s.a, x0, y0);
        l.camera.project(s.b, x1, y1);
        cairo_new_path(cr);
        cairo_move_to(cr, x0, y0);
        cairo_line_to(cr, x1, y1);
        cairo_set_line_width(cr, width * centre / s.depth);
        set_colour(cr, colour, kFarAlpha + (1.0 - kFarAlpha) * t);
        cairo_stroke(cr);
    }
}

/// The recorded paths over everything: each a polyline of the centre (over a
/// white halo, so that it shows on any sphere), and the traced sphere where
/// it rests ringed, all in kTraceColour.
void draw_paths(cairo_t* cr, const Packing& p, const std::vector<DiscTrace>& traces, const PerspectiveLayout& l) {
    const SphereCamera& c = l.camera;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const DiscTrace& t : traces) {
        const std::size_t i = t.disc;
        const Vec3 q{p.x[i], p.y[i], p.z[i]};
        double qx, qy;
        c.project(q, qx, qy);
        const double qr = c.focal * p.r[i] / c.depth(q);
        const auto lines = trace_points_3d(t, l.box_height, 2.0 * std::numbers::pi / 180.0);
        for (const bool halo : {true, false}) {
            cairo_new_path(cr);
            for (const auto& line : lines)
                for (std::size_t k = 0; k < line.size(); ++k) {
                    double x, y;
                    c.project(line[k], x, y);
                    if (k == 0) cairo_move_to(cr, x, y);
                    else cairo_line_to(cr, x, y);
                }
            cairo_new_sub_path(cr);
            cairo_arc(cr, qx, qy, qr, 0.0, 2.0 * std::numbers::pi);
            if (halo) set_colour(cr, kBackground, 0.8);
            else set_colour(cr, kTraceColour);
            cairo_set_line_width(cr, (halo ? 4.0 : 2.0) * l.ui);
            cairo_stroke(cr);
        }
    }
}

}  // namespace

std::string render_perspective(const Packing& p, const ContactGraph* graph, const DiscStyle& style,
                               const RenderOptions& o, const SphereView& view, ImageFormat format) {
    const bool legend = sphere_legend(o, view.by_height);
    const PerspectiveLayout l = perspective_layout(p, o, view.elevation, legend);
    std::vector<SphereSprite> spheres = sprites(p, style.colours, l.camera);
    // The outline of the smallest sphere at the box centre's distance, as the
    // 2D picture sizes it; none on spheres of a pixel or two.
    const double centre_depth = l.camera.depth({p.box.width / 2.0, p.box.depth / 2.0, l.box_height / 2.0});
    const double rmin_px = l.camera.focal * p.min_radius() / centre_depth;
    const double outline = rmin_px < 1.5 ? 0.0 : std::min(l.ui, std::max(0.4, 0.06 * rmin_px));
    cull_hidden(spheres, l.width, l.height - l.legend_height, outline);

    EncodedSurface surface(format, l.width, l.height);
    {
        ContextPtr cr(cairo_create(surface.surface()));
        CairoCanvas canvas(cr.get());
        canvas.fill_rect(0.0, 0.0, l.width, l.height, kBackground);
        draw_frame(cr.get(), p, l, false);
        if (format == ImageFormat::Png)
            raster_spheres(surface.surface(), spheres, outline, DeviceMap{});
        else
            vector_spheres(cr.get(), spheres, outline);
        if (o.contacts) {
            cairo_rectangle(cr.get(), 0.0, 0.0, l.width, l.height - l.legend_height);
            set_colour(cr.get(), kBackground, kWash);
            cairo_fill(cr.get());
            const double width = std::clamp(0.16 * rmin_px, 0.4, 1.6 * l.ui);
            const bool plain = style.legend.kind == Legend::Kind::None;
            draw_contacts(cr.get(), p, *graph, l, width, plain ? kContactsOnPlain : kContactsOnColour);
        }
        draw_frame(cr.get(), p, l, true);
        draw_paths(cr.get(), p, o.traces, l);
        if (legend)
            draw_legend(canvas, style.legend, l.margin, l.height - l.legend_height, l.width - 2.0 * l.margin,
                        l.legend_height - 0.5 * l.margin, l.ui);
        check_cairo(cairo_status(cr.get()), "drawing the spheres");
    }
    return surface.finish();
}

}  // namespace pourpack::render::detail
