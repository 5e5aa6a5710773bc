#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cairo_canvas.hpp"
#include "encode.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/image.hpp"
#include "svg_canvas.hpp"
#include "overlaps.hpp"
#include "trace_paths.hpp"

namespace pourpack::render {

namespace detail {

namespace {

constexpr Colour kContactsOnPlain = 0xB2182B;
constexpr Colour kContactsOnColour = 0x1A1A1A;
constexpr Colour kSeam = 0x9A9A9A;

// A periodic box has no side walls: its seams x = 0 and x = L are thin grey
// lines instead.
void draw_walls(Canvas& c, const Packing& p, const ImageLayout& l) {
    const double t = 3.0 * l.ui;  // bands just outside the box
    using Cut = ImageLayout::CylinderCut;
    if (l.cylinder_cut == Cut::Circle) {  // a horizontal slice of a cylinder: its wall, a band just outside
        c.wall_circle(l.px(l.cut_a), l.py(l.cut_b), l.cut_radius * l.scale + t / 2.0, t, "cylinder");
        return;
    }
    double x0 = l.px(0.0), x1 = l.px(l.box_width);
    if (l.cylinder_cut == Cut::Lines) {
        x0 = l.px(l.cut_a);
        x1 = l.px(l.cut_b);
    }
    const double y_top = l.py(l.box_height), y_bot = l.py(0.0);
    const bool lid = p.box.has_lid();
    const double side_top = lid ? y_top - t : y_top;
    c.wall(x0 - t, y_bot + t / 2.0, x1 + t, y_bot + t / 2.0, t, "floor");
    if (l.cylinder_cut == Cut::Missed) {
        // The plane misses the cylinder: nothing but the floor and the lid.
    } else if (p.box.periodic) {
        c.line(x0, y_bot, x0, y_top, 0.5 * l.ui, kSeam);
        c.line(x1, y_bot, x1, y_top, 0.5 * l.ui, kSeam);
    } else {
        const bool cylinder = l.cylinder_cut == Cut::Lines;  // the chord's ends are the curved wall
        c.wall(x0 - t / 2.0, y_bot + t, x0 - t / 2.0, side_top, t, cylinder ? "cylinder" : "left");
        c.wall(x1 + t / 2.0, y_bot + t, x1 + t / 2.0, side_top, t, cylinder ? "cylinder" : "right");
    }
    if (lid) c.wall(x0 - t, y_top - t / 2.0, x1 + t, y_top - t / 2.0, t, "lid");
}

// A periodic box: the discs across a seam again on the other side (after
// the packing's own, same colours), so that the picture tiles.
Packing with_seam_copies(const Packing& p, std::vector<Colour>& colours) {
    Packing out = p;
    const double L = p.box.width;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double shift = p.x[i] - p.r[i] < 0.0 ? L : p.x[i] + p.r[i] > L ? -L : 0.0;
        if (shift == 0.0) continue;
        out.push_back(p.x[i] + shift, p.y[i], p.r[i]);
        colours.push_back(colours[i]);
    }
    return out;
}

}  // namespace

void check_graph(const Packing& packing, const ContactGraph& graph, const RenderOptions& o) {
    const bool needed = o.contacts || o.coloring == Coloring::Coordination || o.coloring == Coloring::Cluster ||
                        o.coloring == Coloring::Psi6;
    if (needed && graph.discs() != packing.size())
        throw InputError("render: the contact graph has " + std::to_string(graph.discs()) + " discs, the packing " +
                         std::to_string(packing.size()) + " (is contacts.mtx from another packing?)");
}

void draw_scene(Canvas& c, const Packing& shown, const ContactGraph& graph, const DiscStyle& style,
                const ImageLayout& l, bool contacts, bool legend) {
    c.fill_rect(0.0, 0.0, l.width, l.height, kBackground);
    const bool periodic = shown.box.periodic && shown.dimension() == 2;
    if (!periodic) draw_walls(c, shown, l);
    const double rmin_px = shown.min_radius() * l.scale;
    // A thin outline separates touching discs of one colour; on discs of a
    // pixel or two it would cover the fill, so they get none.
    const double outline = rmin_px < 1.5 ? 0.0 : std::min(l.ui, std::max(0.4, 0.06 * rmin_px));
    if (periodic) {
        std::vector<Colour> colours = style.colours;
        const Packing tiled = with_seam_copies(shown, colours);
        c.discs({tiled, tiled.size(), colours, l, outline});
    } else {
        c.discs({shown, shown.size(), style.colours, l, outline});
    }
    if (contacts) {
        const double width = std::clamp(0.16 * rmin_px, 0.4, 1.6 * l.ui);
        const bool plain = style.legend.kind == Legend::Kind::None;
        c.contacts({shown, graph, l, width, plain ? kContactsOnPlain : kContactsOnColour, 1.0});
    }
    if (periodic) {
        // The copies and the seam's contacts run out of the box: the side
        // margins are cleared again, then the floor, lid and seams drawn.
        const double x0 = l.px(0.0), x1 = l.px(l.box_width), y1 = l.py(0.0) + 0.5 * l.margin;
        c.fill_rect(0.0, 0.0, x0, y1, kBackground);
        c.fill_rect(x1, 0.0, l.width - x1, y1, kBackground);
        draw_walls(c, shown, l);
    }
    if (legend && l.legend_height > 0) {
        const double top = std::round(l.box_height * l.scale + 2.0 * l.margin);
        draw_legend(c, style.legend, l.margin, top, l.box_width * l.scale, l.legend_height - 0.5 * l.margin, l.ui);
    }
}

}  // namespace detail

std::vector<Colour> disc_colours(const Packing& packing, const ContactGraph& graph, Coloring coloring) {
    RenderOptions o;
    o.coloring = coloring;
    detail::check_graph(packing, graph, o);
    return detail::style_discs(packing, graph, detail::colour_scale(packing, o)).colours;
}

std::string render_image(const Packing& packing, const ContactGraph& graph, const RenderOptions& options,
                         ImageFormat format) {
    using namespace detail;
    check_graph(packing, graph, options);
    const ImageLayout layout = image_layout(packing, options);
    const DiscStyle style = style_discs(packing, graph, colour_scale(packing, options));
    if (format == ImageFormat::Svg) {
        SvgCanvas canvas(layout.width, layout.height);
        draw_scene(canvas, packing, graph, style, layout, options.contacts, options.legend);
        draw_traces(canvas, options.traces, layout);
        draw_overlaps(canvas, packing, options.overlaps, layout);
        return canvas.finish();
    }
    EncodedSurface surface(format, layout.width, layout.height);
    {
        ContextPtr cr(cairo_create(surface.surface()));
        CairoCanvas canvas(cr.get());
        draw_scene(canvas, packing, graph, style, layout, options.contacts, options.legend);
        draw_traces(canvas, options.traces, layout);
        draw_overlaps(canvas, packing, options.overlaps, layout);
        check_cairo(cairo_status(cr.get()), "drawing the packing");
    }
    return surface.finish();
}

void write_image(const Packing& packing, const ContactGraph& graph, const RenderOptions& options,
                 const std::string& path) {
    const ImageFormat format = image_format(path);
    io::write_text_file(path, render_image(packing, graph, options, format));
}

}  // namespace pourpack::render
