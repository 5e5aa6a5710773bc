#include "cairo_canvas.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "encode.hpp"
#include "raster.hpp"

namespace pourpack::render::detail {

namespace {

// A path of millions of arcs costs hundreds of megabytes in cairo: fill and
// stroke in chunks of this many discs or segments instead.
constexpr std::size_t kChunk = 4096;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

// cairo's toy fonts come from fontconfig, which keeps its configuration and
// patterns for the life of the process (cairo's font cache holds some); they
// are not leaks of ours. LeakSanitizer reads its default suppressions from
// this hook, which sits beside the one function that loads fonts so that every
// program drawing text links it.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

void select_font(cairo_t* cr, double size, bool bold) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

double toy_text_width(cairo_t* cr, std::string_view s, double size) {
    const std::string text(s);
    select_font(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    return e.x_advance;
}

double toy_text_width(std::string_view s, double size) {
    thread_local SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
    thread_local ContextPtr cr(cairo_create(surface.get()));
    return toy_text_width(cr.get(), s, size);
}

bool CairoCanvas::raster_target(DeviceMap& map) const {
    cairo_surface_t* target = cairo_get_target(cr_);
    cairo_matrix_t m;
    cairo_get_matrix(cr_, &m);
    if (cairo_surface_get_type(target) != CAIRO_SURFACE_TYPE_IMAGE || m.xy != 0.0 || m.yx != 0.0) return false;
    map = {m.xx, m.yy, m.x0, m.y0};
    return true;
}

void CairoCanvas::fill_rect(double x, double y, double w, double h, Colour fill) {
    cairo_new_path(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    set_colour(cr_, fill);
    cairo_fill(cr_);
}

void CairoCanvas::stroke_rect(double x, double y, double w, double h, double width, Colour colour) {
    cairo_new_path(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    set_colour(cr_, colour);
    cairo_set_line_width(cr_, width);
    cairo_stroke(cr_);
}

void CairoCanvas::line(double x0, double y0, double x1, double y1, double width, Colour colour) {
    cairo_new_path(cr_);
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    set_colour(cr_, colour);
    cairo_set_line_width(cr_, width);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
    cairo_stroke(cr_);
}

void CairoCanvas::ring(double cx, double cy, double r, double width, Colour colour) {
    cairo_new_path(cr_);
    cairo_arc(cr_, cx, cy, r, 0.0, 2.0 * 3.14159265358979323846);
    set_colour(cr_, colour);
    cairo_set_line_width(cr_, width);
    cairo_stroke(cr_);
}

void CairoCanvas::wall(double x0, double y0, double x1, double y1, double width, const char*) {
    line(x0, y0, x1, y1, width, kWallColour);
}

void CairoCanvas::wall_circle(double cx, double cy, double r, double width, const char*) {
    ring(cx, cy, r, width, kWallColour);
}

void CairoCanvas::colour_bar(double x, double y, double w, double h) {
    cairo_pattern_t* p = cairo_pattern_create_linear(x, 0.0, x + w, 0.0);
    for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        const Colour c = colour_map(t);
        cairo_pattern_add_color_stop_rgb(p, t, ((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0,
                                         (c & 0xFF) / 255.0);
    }
    cairo_new_path(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_set_source(cr_, p);
    cairo_fill(cr_);
    cairo_pattern_destroy(p);
}

void CairoCanvas::text(double x, double y, std::string_view s, double size, Align align, Colour colour) {
    const std::string t(s);
    select_font(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, t.c_str(), &e);
    if (align == Align::Centre) x -= e.x_advance / 2.0;
    if (align == Align::Right) x -= e.x_advance;
    set_colour(cr_, colour);
    cairo_move_to(cr_, x, y);
    cairo_show_text(cr_, t.c_str());
    cairo_new_path(cr_);
}

double CairoCanvas::text_width(std::string_view s, double size) { return toy_text_width(cr_, s, size); }

void CairoCanvas::discs(const DiscLayer& d) {
    if (DeviceMap map; raster_target(map)) {
        raster_discs(cairo_get_target(cr_), d, map);  // PNG: see raster.hpp
        return;
    }
    // Vector output: one arc per disc, filled colour by colour.
    const Packing& p = d.packing;
    const ImageLayout& l = d.layout;
    const std::size_t n = d.count;
    // Counting sort of the discs by colour: each colour is then filled in a
    // few large paths instead of n small ones. Pictures hold few colours
    // (the continuous map is quantised to 256 levels).
    std::vector<Colour> palette;
    std::unordered_map<Colour, std::uint32_t> id_of;
    std::vector<std::uint32_t> id(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto [it, inserted] = id_of.try_emplace(d.colours[i], static_cast<std::uint32_t>(palette.size()));
        if (inserted) palette.push_back(d.colours[i]);
        id[i] = it->second;
    }
    std::vector<std::size_t> start(palette.size() + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++start[id[i] + 1];
    for (std::size_t k = 0; k < palette.size(); ++k) start[k + 1] += start[k];
    std::vector<std::uint32_t> order(n);
    {
        std::vector<std::size_t> next(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) order[next[id[i]]++] = static_cast<std::uint32_t>(i);
    }
    auto add_disc = [&](std::size_t i) {
        cairo_new_sub_path(cr_);
        cairo_arc(cr_, l.px(p.x[i]), l.py(p.y[i]), p.r[i] * l.scale, 0.0, kTwoPi);
    };
    cairo_new_path(cr_);
    for (std::size_t k = 0; k < palette.size(); ++k) {
        set_colour(cr_, palette[k]);
        for (std::size_t s = start[k]; s < start[k + 1]; ++s) {
            add_disc(order[s]);
            if ((s - start[k]) % kChunk == kChunk - 1) cairo_fill(cr_);
        }
        cairo_fill(cr_);
    }
    if (d.outline_width > 0.0) {
        cairo_set_source_rgba(cr_, 0.0, 0.0, 0.0, 0.45);
        cairo_set_line_width(cr_, d.outline_width);
        for (std::size_t i = 0; i < n; ++i) {
            add_disc(i);
            if (i % kChunk == kChunk - 1) cairo_stroke(cr_);
        }
        cairo_stroke(cr_);
    }
}

void CairoCanvas::contacts(const ContactLayer& c) {
    if (DeviceMap map; raster_target(map)) {
        raster_contacts(cairo_get_target(cr_), c, map);
        return;
    }
    set_colour(cr_, c.colour, c.alpha);
    cairo_set_line_width(cr_, c.width);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_new_path(cr_);
    std::size_t pending = 0;
    for_each_contact_segment(c, [&](double x0, double y0, double x1, double y1) {
        cairo_move_to(cr_, x0, y0);
        cairo_line_to(cr_, x1, y1);
        if (++pending == kChunk) {
            cairo_stroke(cr_);
            pending = 0;
        }
    });
    cairo_stroke(cr_);
}

}  // namespace pourpack::render::detail
