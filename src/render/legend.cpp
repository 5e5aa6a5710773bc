#include "legend.hpp"

#include <algorithm>

#include "ticks.hpp"

namespace pourpack::render::detail {

namespace {

constexpr Colour kText = 0x222222;
constexpr Colour kFrame = 0x555555;

}  // namespace

void draw_legend(Canvas& c, const Legend& g, double x, double y, double w, double h, double u) {
    if (g.kind == Legend::Kind::None) return;
    const double label = 13.0 * u, title = 14.0 * u;
    const double box = 14.0 * u;                  // bar height, swatch side
    const double top = y + (h - 40.0 * u) / 2.0;  // the block is about 40 u tall
    const double mid = top + box / 2.0;
    double cursor = x;
    if (!g.title.empty()) {
        c.text(cursor, mid + 0.36 * title, g.title, title, Align::Left, kText);
        cursor += c.text_width(g.title, title) + 14.0 * u;
    }
    if (g.kind == Legend::Kind::Bar) {
        const double step = nice_step(g.lo, g.hi, 6, g.integer_ticks);
        const std::vector<double> ticks = ticks_in(g.lo, g.hi, step);
        const double right_pad = ticks.empty() ? 0.0 : c.text_width(tick_label(ticks.back(), step), label) / 2.0;
        const double x0 = cursor, x1 = std::max(x0 + 40.0 * u, x + w - right_pad);
        c.colour_bar(x0, top, x1 - x0, box);
        c.stroke_rect(x0, top, x1 - x0, box, 0.6 * u, kFrame);
        for (double t : ticks) {
            const double tx = x0 + (x1 - x0) * (g.hi > g.lo ? (t - g.lo) / (g.hi - g.lo) : 0.5);
            c.line(tx, top + box, tx, top + box + 4.0 * u, 0.8 * u, kFrame);
            c.text(tx, top + box + 4.0 * u + label, tick_label(t, step), label, Align::Centre, kText);
        }
        return;
    }
    for (std::size_t k = 0; k < g.swatches.size(); ++k) {
        const auto& [colour, text] = g.swatches[k];
        const double item = box + 6.0 * u + c.text_width(text, label);
        if (cursor + item > x + w) {
            c.text(cursor, mid + 0.36 * label, "...", label, Align::Left, kText);
            return;
        }
        c.fill_rect(cursor, top, box, box, colour);
        c.stroke_rect(cursor, top, box, box, 0.6 * u, kFrame);
        c.text(cursor + box + 6.0 * u, mid + 0.36 * label, text, label, Align::Left, kText);
        cursor += item + 16.0 * u;
    }
    if (!g.note.empty() && cursor + c.text_width(g.note, label) <= x + w)
        c.text(cursor, mid + 0.36 * label, g.note, label, Align::Left, kText);
}

}  // namespace pourpack::render::detail
