// Drawing a figure with cairo: panels stacked top to bottom, each with axes,
// ticks, grid, bars, series with error bars, dashed guides and a legend on the
// title line. figure_geometry() is the one place that decides where things go.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cairo_canvas.hpp"
#include "encode.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/figure.hpp"
#include "ticks.hpp"

namespace pourpack::render {

namespace {

using namespace detail;

constexpr double kBaseWidth = 900.0;
constexpr double kTitleBand = 36.0;
constexpr Colour kInk = 0x222222;
constexpr Colour kGrid = 0xE4E4E4;
constexpr Colour kGuide = 0x777777;

double ui(int width) { return std::max(0.5, width / kBaseWidth); }

struct Range {
    double lo = 0.0, hi = 1.0;
    void add(double v) {
        if (std::isnan(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
};

// The data ranges of a panel: x covers bars and points; y starts at 0 under
// bars, and its ends are rounded out to whole tick steps.
void data_range(const PlotPanel& p, PanelGeometry& g) {
    g.log_x = p.log_x;
    Range x{INFINITY, -INFINITY}, y{INFINITY, -INFINITY};
    for (const PlotBar& b : p.bars) {
        if (p.log_x && !(b.x0 > 0.0)) continue;  // not drawn on a log axis
        x.add(b.x0);
        x.add(b.x1);
        y.add(b.y + b.err);
        y.add(0.0);
    }
    for (const PlotSeries& s : p.series)
        for (std::size_t i = 0; i < s.y.size(); ++i) {
            if (p.log_x && !(s.x[i] > 0.0)) continue;
            x.add(s.x[i]);
            const double e = i < s.err.size() ? s.err[i] : 0.0;
            y.add(s.y[i] - e);
            y.add(s.y[i] + e);
        }
    for (const PlotGuide& gd : p.guides)
        if (!(p.log_x && gd.vertical && !(gd.value > 0.0))) (gd.vertical ? x : y).add(gd.value);
    if (p.log_x) {
        // Decades: the data's range padded by 4 % of its span in log10; a
        // fixed range only when it is positive.
        double a = 0.0, b = 1.0;
        if (p.x_max > p.x_min && p.x_min > 0.0) {
            g.x_lo = p.x_min;
            g.x_hi = p.x_max;
        } else {
            if (x.hi >= x.lo) a = std::log10(x.lo), b = std::log10(x.hi);
            if (b == a) a -= 0.5, b += 0.5;
            const double pad = 0.04 * (b - a);
            g.x_lo = std::pow(10.0, a - pad);
            g.x_hi = std::pow(10.0, b + pad);
        }
    } else if (p.x_max > p.x_min) {
        g.x_lo = p.x_min;
        g.x_hi = p.x_max;
    }
    if (!(x.hi >= x.lo)) x = {0.0, 1.0};
    if (!(y.hi >= y.lo)) y = {0.0, 1.0};
    if (x.hi == x.lo) x = {x.lo - 1.0, x.hi + 1.0};
    if (y.hi == y.lo)
        y = {y.lo - (y.lo == 0.0 ? 0.0 : 0.5 * std::abs(y.lo)), y.hi + (y.hi == 0.0 ? 1.0 : 0.5 * std::abs(y.hi))};
    if (p.log_x || p.x_max > p.x_min) {
        // fixed above
    } else if (p.integer_x) {
        g.x_lo = x.lo - 0.3;
        g.x_hi = x.hi + 0.3;
    } else {
        const double pad = p.bars.empty() ? 0.04 * (x.hi - x.lo) : 0.02 * (x.hi - x.lo);
        g.x_lo = x.lo - pad;
        g.x_hi = x.hi + pad;
        if (!p.bars.empty() && x.lo >= 0.0) g.x_lo = std::max(0.0, g.x_lo);
    }
    const bool from_zero = !p.bars.empty();
    const double span = y.hi - (from_zero ? 0.0 : y.lo);
    const double top = y.hi + 0.08 * span;
    const double bottom = from_zero ? 0.0 : y.lo - 0.08 * span;
    const double step = nice_step(bottom, top, 5);
    g.y_hi = std::ceil(top / step - 1e-9) * step;
    g.y_lo = from_zero ? 0.0 : std::floor(bottom / step + 1e-9) * step;
}

struct Mapper {
    const PanelGeometry& g;
    double X(double x) const {
        if (g.log_x)
            return g.area.x + (std::log10(x) - std::log10(g.x_lo)) / (std::log10(g.x_hi) - std::log10(g.x_lo)) * g.area.w;
        return g.area.x + (x - g.x_lo) / (g.x_hi - g.x_lo) * g.area.w;
    }
    double Y(double y) const { return g.area.y + g.area.h - (y - g.y_lo) / (g.y_hi - g.y_lo) * g.area.h; }
};

void check_size(int width, int height) {
    if (width < 200 || width > 32767)
        throw InputError("--width-px: '" + std::to_string(width) + "' is not in 200..32767");
    if (height < 100 || height > 32767)
        throw InputError("plot: height " + std::to_string(height) + " px is not in 100..32767");
}

void dashed_line(cairo_t* cr, double x0, double y0, double x1, double y1, double u) {
    const double dash[] = {6.0 * u, 4.0 * u};
    cairo_save(cr);
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_new_path(cr);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    set_colour(cr, kGuide);
    cairo_set_line_width(cr, 1.2 * u);
    cairo_stroke(cr);
    cairo_restore(cr);
}

void marker(cairo_t* cr, double x, double y, double radius, Colour c) {
    cairo_new_path(cr);
    cairo_arc(cr, x, y, radius, 0.0, 2.0 * std::numbers::pi);
    set_colour(cr, c);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(cr, 0.35 * radius);
    cairo_stroke(cr);
}

void error_bar(CairoCanvas& c, double x, double y0, double y1, double cap, double width, Colour colour) {
    c.line(x, y0, x, y1, width, colour);
    c.line(x - cap, y0, x + cap, y0, width, colour);
    c.line(x - cap, y1, x + cap, y1, width, colour);
}

// The legend's entries are right-aligned on the panel's title line; when they
// and the title do not fit side by side, the legend gets a line of its own
// below the title (and the panel's top margin grows by kLegendLine).
constexpr double kLegendLine = 18.0;

double legend_width(const PlotPanel& p, double u) {
    double w = 0.0;
    auto add = [&](const std::string& text) {
        if (!text.empty()) w += toy_text_width(text, 11.5 * u) + 38.0 * u;
    };
    for (const PlotGuide& gd : p.guides) add(gd.label);
    for (const PlotSeries& s : p.series) add(s.label);
    if (!p.bars.empty()) add(p.bars_label);
    return w;
}

bool legend_own_line(const PlotPanel& p, double area_width, double u) {
    return toy_text_width(p.title, 14.0 * u) + 16.0 * u + legend_width(p, u) > area_width;
}

void draw_panel(cairo_t* cr, CairoCanvas& c, const PlotPanel& p, const PanelGeometry& g, double u) {
    const Mapper m{g};
    const PlotRect& a = g.area;
    const double label = 12.5 * u, small = 11.5 * u;
    // Grid and y ticks.
    const double ystep = nice_step(g.y_lo, g.y_hi, 5);
    for (double t : ticks_in(g.y_lo, g.y_hi, ystep)) {
        const double y = m.Y(t);
        c.line(a.x, y, a.x + a.w, y, 1.0 * u, kGrid);
        c.line(a.x - 5.0 * u, y, a.x, y, 1.0 * u, kInk);
        c.text(a.x - 8.0 * u, y + 0.36 * label, tick_label(t, ystep), label, Align::Right, kInk);
    }
    if (p.log_x) {
        // Log x ticks: labelled decades (and 1-2-5 on a short axis) with a
        // grid line, short unlabelled minor ticks between them.
        const LogTicks ticks = log_ticks(g.x_lo, g.x_hi);
        for (double t : ticks.major) {
            const double x = m.X(t);
            c.line(x, a.y, x, a.y + a.h, 1.0 * u, kGrid);
            c.line(x, a.y + a.h, x, a.y + a.h + 5.0 * u, 1.0 * u, kInk);
            c.text(x, a.y + a.h + 8.0 * u + label, log_tick_label(t), label, Align::Centre, kInk);
        }
        for (double t : ticks.minor) {
            const double x = m.X(t);
            c.line(x, a.y + a.h, x, a.y + a.h + 3.0 * u, 1.0 * u, kInk);
        }
    } else {
        // x ticks: every integer under the bars of an integer histogram.
        const double xstep = p.integer_x ? nice_step(g.x_lo, g.x_hi, 12, true) : nice_step(g.x_lo, g.x_hi, 7);
        for (double t : ticks_in(g.x_lo, g.x_hi, xstep)) {
            const double x = m.X(t);
            c.line(x, a.y + a.h, x, a.y + a.h + 5.0 * u, 1.0 * u, kInk);
            c.text(x, a.y + a.h + 8.0 * u + label, tick_label(t, xstep), label, Align::Centre, kInk);
        }
    }
    // On a log axis only x > 0 is drawn.
    const auto shown = [&](double x) { return !p.log_x || x > 0.0; };
    // Bars, with a white edge so that adjacent bins stay apart.
    for (std::size_t i = 0; i < p.bars.size(); ++i) {
        if (!shown(p.bars[i].x0)) continue;
        const PlotRect& r = g.bars[i];
        c.fill_rect(r.x, r.y, r.w, r.h, p.bar_colour);
        if (r.w > 3.0 * u) c.stroke_rect(r.x, r.y, r.w, r.h, 0.8 * u, 0xFFFFFF);
    }
    for (const PlotBar& b : p.bars)
        if (b.err > 0.0 && shown(b.x0)) {
            const double x = m.X(0.5 * (b.x0 + b.x1));
            error_bar(c, x, m.Y(b.y - b.err), m.Y(b.y + b.err), 4.0 * u, 1.3 * u, kInk);
        }
    // Guide lines over the bars, under the points; their labels go in the legend.
    for (const PlotGuide& gd : p.guides) {
        if (gd.vertical) {
            if (shown(gd.value)) dashed_line(cr, m.X(gd.value), a.y, m.X(gd.value), a.y + a.h, u);
        } else
            dashed_line(cr, a.x, m.Y(gd.value), a.x + a.w, m.Y(gd.value), u);
    }
    // Series.
    for (const PlotSeries& s : p.series) {
        for (std::size_t i = 0; i < s.y.size() && i < s.err.size(); ++i)
            if (s.err[i] > 0.0 && shown(s.x[i]))
                error_bar(c, m.X(s.x[i]), m.Y(s.y[i] - s.err[i]), m.Y(s.y[i] + s.err[i]), 3.0 * u, 1.2 * u, s.colour);
        if (s.line && s.y.size() > 1) {
            cairo_new_path(cr);
            for (std::size_t i = 0; i < s.y.size(); ++i) {
                if (!shown(s.x[i])) {
                    cairo_new_sub_path(cr);  // the line breaks where x <= 0 on a log axis
                    continue;
                }
                cairo_line_to(cr, m.X(s.x[i]), m.Y(s.y[i]));
            }
            set_colour(cr, s.colour);
            cairo_set_line_width(cr, 2.0 * u);
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            cairo_stroke(cr);
        }
        if (s.markers)
            for (std::size_t i = 0; i < s.y.size(); ++i)
                if (shown(s.x[i])) marker(cr, m.X(s.x[i]), m.Y(s.y[i]), 4.0 * u, s.colour);
    }
    // Axes.
    c.line(a.x, a.y + a.h, a.x + a.w, a.y + a.h, 1.2 * u, kInk);
    c.line(a.x, a.y, a.x, a.y + a.h, 1.2 * u, kInk);
    // Labels.
    c.text(a.x + a.w / 2.0, a.y + a.h + 44.0 * u, p.x_label, 13.5 * u, Align::Centre, kInk);
    cairo_save(cr);
    cairo_translate(cr, a.x - 58.0 * u, a.y + a.h / 2.0);
    cairo_rotate(cr, -std::numbers::pi / 2.0);
    c.text(0.0, 0.0, p.y_label, 13.5 * u, Align::Centre, kInk);
    cairo_restore(cr);
    const bool own_line = legend_own_line(p, a.w, u);
    c.text(a.x, a.y - (own_line ? 12.0 + kLegendLine : 12.0) * u, p.title, 14.0 * u, Align::Left, kInk);
    // Legend, right-aligned above the area, so it never hides data.
    double x = a.x + a.w;
    const double y = a.y - (own_line ? 10.0 : 12.0) * u;
    auto entry = [&](const std::string& text, auto&& draw_key) {
        if (text.empty()) return;
        x -= c.text_width(text, small);
        c.text(x, y, text, small, Align::Left, kInk);
        x -= 22.0 * u;
        draw_key(x, y - 4.0 * u);
        x -= 16.0 * u;
    };
    for (auto gd = p.guides.rbegin(); gd != p.guides.rend(); ++gd)
        entry(gd->label, [&](double kx, double ky) {
            if (gd->vertical)
                dashed_line(cr, kx + 9.0 * u, ky - 7.0 * u, kx + 9.0 * u, ky + 7.0 * u, u);
            else
                dashed_line(cr, kx, ky, kx + 18.0 * u, ky, u);
        });
    for (auto s = p.series.rbegin(); s != p.series.rend(); ++s)
        entry(s->label, [&](double kx, double ky) {
            if (s->line) c.line(kx, ky, kx + 18.0 * u, ky, 2.0 * u, s->colour);
            if (s->markers) marker(cr, kx + 9.0 * u, ky, 4.0 * u, s->colour);
        });
    if (!p.bars.empty())
        entry(p.bars_label,
              [&](double kx, double ky) { c.fill_rect(kx + 2.0 * u, ky - 6.0 * u, 14.0 * u, 12.0 * u, p.bar_colour); });
}

}  // namespace

int figure_height(const Figure& figure, int width_px) noexcept {
    const double u = ui(width_px);
    const double title = figure.title.empty() ? 0.0 : kTitleBand * u;
    return static_cast<int>(std::lround(title + std::max<std::size_t>(1, figure.panels.size()) * 0.55 * width_px));
}

std::vector<PanelGeometry> figure_geometry(const Figure& figure, int width_px, int height_px) {
    const double u = ui(width_px);
    const double title = figure.title.empty() ? 0.0 : kTitleBand * u;
    const std::size_t panels = std::max<std::size_t>(1, figure.panels.size());
    const double ph = (height_px - title) / static_cast<double>(panels);
    const double left = 82.0 * u, right = 26.0 * u, top = 40.0 * u, bottom = 62.0 * u;
    std::vector<PanelGeometry> out;
    for (std::size_t k = 0; k < figure.panels.size(); ++k) {
        const PlotPanel& p = figure.panels[k];
        PanelGeometry g;
        const double extra = legend_own_line(p, width_px - left - right, u) ? kLegendLine * u : 0.0;
        g.area = {left, title + k * ph + top + extra, width_px - left - right, ph - top - bottom - extra};
        data_range(p, g);
        if (figure.share_x) {
            for (const PlotPanel& other : figure.panels) {
                PanelGeometry o;
                data_range(other, o);
                g.x_lo = std::min(g.x_lo, o.x_lo);
                g.x_hi = std::max(g.x_hi, o.x_hi);
            }
        }
        const Mapper m{g};
        for (const PlotBar& b : p.bars) {
            const double x0 = m.X(b.x0), x1 = m.X(b.x1), y0 = m.Y(0.0 > g.y_lo ? 0.0 : g.y_lo), y1 = m.Y(b.y);
            g.bars.push_back({x0, y1, x1 - x0, y0 - y1});
        }
        out.push_back(std::move(g));
    }
    return out;
}

std::string render_figure(const Figure& figure, ImageFormat format, int width_px, int height_px) {
    if (height_px == 0) height_px = figure_height(figure, width_px);
    check_size(width_px, height_px);
    const std::vector<PanelGeometry> geometry = figure_geometry(figure, width_px, height_px);
    const double u = ui(width_px);
    EncodedSurface surface(format, width_px, height_px);
    {
        ContextPtr cr(cairo_create(surface.surface()));
        CairoCanvas c(cr.get());
        c.fill_rect(0, 0, width_px, height_px, kBackground);
        if (!figure.title.empty()) {
            select_font(cr.get(), 17.0 * u, true);
            const std::string t = figure.title;
            cairo_text_extents_t e;
            cairo_text_extents(cr.get(), t.c_str(), &e);
            set_colour(cr.get(), kInk);
            cairo_move_to(cr.get(), (width_px - e.x_advance) / 2.0, 25.0 * u);
            cairo_show_text(cr.get(), t.c_str());
        }
        for (std::size_t k = 0; k < figure.panels.size(); ++k)
            draw_panel(cr.get(), c, figure.panels[k], geometry[k], u);
        check_cairo(cairo_status(cr.get()), "drawing the plot");
    }
    return surface.finish();
}

void write_figure(const Figure& figure, const std::string& path, int width_px, int height_px) {
    const ImageFormat format = image_format(path);
    io::write_text_file(path, render_figure(figure, format, width_px, height_px));
}

}  // namespace pourpack::render
