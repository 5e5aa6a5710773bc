// The slice picture of spheres.hpp: the circles a plane cuts, as a 2D
// packing drawn by the 2D scene (image.hpp), and the --slice spec.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "cairo_canvas.hpp"
#include "encode.hpp"
#include "pourpack/error.hpp"
#include "scene.hpp"
#include "sphere_scene.hpp"
#include "sphere_style.hpp"
#include "svg_canvas.hpp"
#include "trace_paths.hpp"
#include "io/number_text.hpp"

namespace pourpack::render {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

SphereView parse_slice(std::string_view spec) {
    const std::string quoted = "--slice: '" + std::string(spec) + "'";
    const auto eq = spec.find('=');
    if (eq == std::string_view::npos) throw InputError(quoted + " is not AXIS=VALUE (e.g. z=3.5)");
    const std::string_view axis = trim(spec.substr(0, eq)), value = trim(spec.substr(eq + 1));
    SphereView v;
    v.kind = SphereView::Kind::Slice;
    if (axis == "x" || axis == "X") v.slice_axis = 0;
    else if (axis == "y" || axis == "Y") v.slice_axis = 1;
    else if (axis == "z" || axis == "Z") v.slice_axis = 2;
    else throw InputError(quoted + ": the axis '" + std::string(axis) + "' is not x, y or z");
    double at = 0.0;
    const char* end = value.data() + value.size();
    const auto res = std::from_chars(value.data(), end, at);
    if (value.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(at))
        throw InputError(quoted + ": the value '" + std::string(value) + "' is not a finite number");
    v.slice_at = at;
    return v;
}

namespace detail {

namespace {

// The plane's axes: across and up, in 3D axes.
constexpr int kAcross[3] = {1, 0, 0};
constexpr int kUp[3] = {2, 2, 1};

// The cut circles into c.plane (the up extent: the depth for a z slice,
// its far wall drawn as the "lid"; else the box height) and c.sphere.
void cut(const Packing& p, int axis, double at, double height, SliceScene& c) {
    c.plane.box.dimension = 2;
    c.plane.box.width = axis == 0 ? p.box.depth : p.box.width;
    c.plane.box.height = axis == 2 ? p.box.depth : height;
    const std::vector<double>& a = p.coord(axis);
    const std::vector<double>& u = p.coord(kAcross[axis]);
    const std::vector<double>& w = p.coord(kUp[axis]);
    // A periodic box: a circle across a seam is drawn again on the other side
    // (once along each wrapping axis of the plane, and at the corner).
    const int across = kAcross[axis], up = kUp[axis];
    const double period_u = p.box.wraps(across) ? p.box.extent(across) : 0.0;
    const double period_w = p.box.wraps(up) ? p.box.extent(up) : 0.0;
    auto images = [](double v, double rho, double period, double (&out)[2]) {
        int k = 0;
        out[k++] = 0.0;
        if (period > 0.0 && v - rho < 0.0) out[k++] = period;
        else if (period > 0.0 && v + rho > period) out[k++] = -period;
        return k;
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double d = a[i] - at;
        const double r2 = (p.r[i] - d) * (p.r[i] + d);
        if (!(r2 > 0.0)) continue;
        const double rho = std::sqrt(r2);
        double su[2], sw[2];
        const int nu = images(u[i], rho, period_u, su), nw = images(w[i], rho, period_w, sw);
        for (int ku = 0; ku < nu; ++ku)
            for (int kw = 0; kw < nw; ++kw) {
                c.plane.push_back(u[i] + su[ku], w[i] + sw[kw], rho);
                c.sphere.push_back(i);
            }
    }
}

/// Draws the discs with the outline of the uncut spheres: the 2D scene sizes
/// it from the smallest disc, which a grazing cut makes arbitrarily small.
class SliceCanvas final : public Canvas {
public:
    SliceCanvas(Canvas& inner, double outline) : inner_(inner), outline_(outline) {}
    void fill_rect(double x, double y, double w, double h, Colour f) override { inner_.fill_rect(x, y, w, h, f); }
    void stroke_rect(double x, double y, double w, double h, double width, Colour c) override {
        inner_.stroke_rect(x, y, w, h, width, c);
    }
    void line(double x0, double y0, double x1, double y1, double width, Colour c) override {
        inner_.line(x0, y0, x1, y1, width, c);
    }
    void ring(double cx, double cy, double r, double width, Colour c) override { inner_.ring(cx, cy, r, width, c); }
    void wall(double x0, double y0, double x1, double y1, double width, const char* name) override {
        inner_.wall(x0, y0, x1, y1, width, name);
    }
    void wall_circle(double cx, double cy, double r, double width, const char* name) override {
        inner_.wall_circle(cx, cy, r, width, name);
    }
    void colour_bar(double x, double y, double w, double h) override { inner_.colour_bar(x, y, w, h); }
    void text(double x, double y, std::string_view s, double size, Align align, Colour c) override {
        inner_.text(x, y, s, size, align, c);
    }
    double text_width(std::string_view s, double size) override { return inner_.text_width(s, size); }
    void discs(const DiscLayer& layer) override {
        inner_.discs({layer.packing, layer.count, layer.colours, layer.layout, outline_});
    }
    void contacts(const ContactLayer& layer) override { inner_.contacts(layer); }

private:
    Canvas& inner_;
    double outline_;
};

/// The contacts of the spheres the plane cuts, as a graph over the cut
/// circles: two circles whose spheres touch (in a periodic box, the images
/// placed as the spheres' minimum image), and a circle and the
/// plane's wall that its sphere touches (the walls perpendicular to the plane
/// only: the floor and the lid of a z slice are not in it).
ContactGraph slice_contacts(const Packing& p, const ContactGraph& g, const SliceScene& scene, int axis) {
    const std::size_t n = p.size(), m = scene.plane.size();
    // The circles of sphere i are first[i] .. first[i + 1] - 1 (cut() goes in sphere order).
    std::vector<std::size_t> first(n + 1, 0);
    for (const std::size_t i : scene.sphere) ++first[i + 1];
    for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
    // The plane's wall for each 3D wall, or none (-1).
    // A cylinder's curved wall is no wall of the plane's box: its contacts are left out.
    const bool cylinder = p.box.cylinder;
    auto plane_wall = [axis, cylinder](Wall w) -> int {
        if (cylinder && w == Wall::Left) return -1;
        switch (w) {
            case Wall::Floor: return axis == 2 ? -1 : wall_offset(Wall::Floor, 2);
            case Wall::Lid: return axis == 2 ? -1 : wall_offset(Wall::Lid, 2);
            case Wall::Left: return axis == 0 ? -1 : wall_offset(Wall::Left, 2);
            case Wall::Right: return axis == 0 ? -1 : wall_offset(Wall::Right, 2);
            case Wall::Front: return axis == 1 ? -1 : wall_offset(axis == 0 ? Wall::Left : Wall::Floor, 2);
            case Wall::Back: return axis == 1 ? -1 : wall_offset(axis == 0 ? Wall::Right : Wall::Lid, 2);
        }
        return -1;
    };
    const Packing& c = scene.plane;
    const int across = kAcross[axis], up = kUp[axis];
    const std::vector<double>& u = p.coord(across);
    const std::vector<double>& w = p.coord(up);
    const double tol = 1e-9 * std::max({p.box.width, p.box.depth, p.max_radius()});
    std::vector<Edge> edges;
    for (const Edge& e : g.edges()) {
        const std::size_t j = e.col;
        if (e.row >= n) {
            const int pw = plane_wall(g.wall_of_node(e.row));
            if (pw < 0) continue;
            for (std::size_t b = first[j]; b < first[j + 1]; ++b)
                edges.push_back({static_cast<std::uint32_t>(m + static_cast<std::size_t>(pw)),
                                 static_cast<std::uint32_t>(b)});
            continue;
        }
        // The pairs of circles as far apart in the plane as the spheres'
        // minimum image (one pair in a walled box; across a periodic seam,
        // one on each side).
        const std::size_t i = e.row;
        const double su = p.box.min_image(across, u[i] - u[j]), sw = p.box.min_image(up, w[i] - w[j]);
        for (std::size_t a = first[i]; a < first[i + 1]; ++a)
            for (std::size_t b = first[j]; b < first[j + 1]; ++b) {
                const double du = c.x[a] - c.x[b], dw = c.y[a] - c.y[b];
                if (std::abs(du - su) <= tol && std::abs(dw - sw) <= tol)
                    edges.push_back({static_cast<std::uint32_t>(std::max(a, b)),
                                     static_cast<std::uint32_t>(std::min(a, b))});
            }
    }
    return ContactGraph(m, std::move(edges), 2);
}

/// The recorded paths projected onto the plane (across, up), over the
/// picture, in kTraceColour: a z slice shows them from above, an x or y
/// slice from the side.
void draw_slice_paths(Canvas& canvas, const std::vector<DiscTrace>& traces, const ImageLayout& l, int axis) {
    const int across = kAcross[axis], up = kUp[axis];
    const double width = 1.5 * l.ui;
    for (const DiscTrace& t : traces)
        for (const auto& line : trace_points_3d(t, axis == 2 ? 0.0 : l.box_height, 3.0 * std::numbers::pi / 180.0))
            for (std::size_t k = 1; k < line.size(); ++k) {
                const double u0 = pourpack::detail::component(line[k - 1], across);
                const double w0 = pourpack::detail::component(line[k - 1], up);
                const double u1 = pourpack::detail::component(line[k], across);
                const double w1 = pourpack::detail::component(line[k], up);
                canvas.line(l.px(u0), l.py(w0), l.px(u1), l.py(w1), width, kTraceColour);
            }
}

}  // namespace

SliceScene slice_scene(const Packing& p, const RenderOptions& o, const SphereView& view) {
    const int axis = view.slice_axis;
    if (axis < 0 || axis > 2) throw InputError("--slice: the axis " + std::to_string(axis) + " is not 0, 1 or 2");
    double height = p.box.has_lid() ? p.box.height : p.top();
    if (!(height > 0.0)) height = std::max(p.box.width, p.box.depth);
    const double extent = axis == 2 ? height : p.box.extent(axis);
    static constexpr const char* kName[3] = {"x", "y", "z"};
    if (!(view.slice_at >= 0.0 && view.slice_at <= extent))
        throw InputError(std::string("--slice: '") + kName[axis] + "=" + pourpack::detail::text_g(view.slice_at) +
                         "' is outside the box (" + kName[axis] + " in 0.." + pourpack::detail::text_g(extent) + ")");
    SliceScene scene;
    cut(p, axis, view.slice_at, height, scene);
    RenderOptions layout_options = o;
    layout_options.contacts = false;
    // The legend band when there is a legend (the height colouring is not a Coloring).
    scene.legend = sphere_legend(o, view.by_height);
    if (scene.legend) layout_options.coloring = Coloring::Radius;
    else layout_options.legend = false;
    scene.layout = image_layout(scene.plane, layout_options);
    if (axis != 2 && !p.box.has_lid()) scene.plane.box.height = std::numeric_limits<double>::infinity();
    if (p.box.cylinder) {
        // The plane cuts the cylinder in a circle (z) or two vertical lines
        // (x or y: the chord at the plane's distance from the axis).
        using Cut = ImageLayout::CylinderCut;
        const double rc = p.box.cyl_radius;
        ImageLayout& l = scene.layout;
        if (axis == 2) {
            l.cylinder_cut = Cut::Circle;
            l.cut_a = l.cut_b = l.cut_radius = rc;
        } else {
            const double off = view.slice_at - rc, h2 = (rc - off) * (rc + off);
            l.cylinder_cut = h2 > 0.0 ? Cut::Lines : Cut::Missed;
            const double h = std::sqrt(std::max(0.0, h2));
            l.cut_a = rc - h;
            l.cut_b = rc + h;
        }
    }
    return scene;
}

std::string render_slice(const Packing& p, const ContactGraph* graph, const DiscStyle& style, const RenderOptions& o,
                         const SphereView& view, ImageFormat format) {
    const SliceScene scene = slice_scene(p, o, view);
    const ImageLayout& layout = scene.layout;
    DiscStyle shown;
    shown.legend = style.legend;
    shown.colours.reserve(scene.sphere.size());
    for (std::size_t i : scene.sphere) shown.colours.push_back(style.colours[i]);
    const double rmin_px = p.min_radius() * layout.scale;
    const double outline = rmin_px < 1.5 ? 0.0 : std::min(layout.ui, std::max(0.4, 0.06 * rmin_px));
    const ContactGraph cut_contacts =
        o.contacts ? slice_contacts(p, *graph, scene, view.slice_axis) : ContactGraph{};
    if (format == ImageFormat::Svg) {
        SvgCanvas svg(layout.width, layout.height);
        SliceCanvas canvas(svg, outline);
        draw_scene(canvas, scene.plane, cut_contacts, shown, layout, o.contacts, scene.legend);
        draw_slice_paths(canvas, o.traces, layout, view.slice_axis);
        return svg.finish();
    }
    EncodedSurface surface(format, layout.width, layout.height);
    {
        ContextPtr cr(cairo_create(surface.surface()));
        CairoCanvas cairo(cr.get());
        SliceCanvas canvas(cairo, outline);
        draw_scene(canvas, scene.plane, cut_contacts, shown, layout, o.contacts, scene.legend);
        draw_slice_paths(canvas, o.traces, layout, view.slice_axis);
        check_cairo(cairo_status(cr.get()), "drawing the slice");
    }
    return surface.finish();
}

}  // namespace detail

}  // namespace pourpack::render
