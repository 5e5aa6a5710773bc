#include "trace_paths.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pourpack::render::detail {

std::vector<std::pair<double, double>> trace_points(const DiscTrace& trace, double top, double max_step) {
    std::vector<std::pair<double, double>> pts;
    for (const TraceSegment& s : trace.segments) {
        if (pts.empty()) pts.emplace_back(s.x0, std::min(s.y0, top));
        if (s.kind == TraceSegment::Kind::Fall) {
            pts.emplace_back(s.x1, s.y1);
            continue;
        }
        // From the start angle to the end angle in the direction of the roll
        // (clockwise, dir = +1, is decreasing angle); a roll turns by less
        // than a half turn.
        const double a0 = std::atan2(s.y0 - s.cy, s.x0 - s.cx);
        double a1 = std::atan2(s.y1 - s.cy, s.x1 - s.cx);
        if (s.dir > 0 && a1 > a0) a1 -= 2.0 * std::numbers::pi;
        if (s.dir < 0 && a1 < a0) a1 += 2.0 * std::numbers::pi;
        const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(a1 - a0) / max_step)));
        for (int k = 1; k < pieces; ++k) {
            const double a = a0 + (a1 - a0) * k / pieces;
            pts.emplace_back(s.cx + s.radius * std::cos(a), s.cy + s.radius * std::sin(a));
        }
        pts.emplace_back(s.x1, s.y1);  // exactly the recorded end
    }
    return pts;
}

void draw_traces(Canvas& canvas, const std::vector<DiscTrace>& traces, const ImageLayout& l) {
    const double width = 1.5 * l.ui;
    for (const DiscTrace& t : traces) {
        const auto pts = trace_points(t, l.box_height, 3.0 * std::numbers::pi / 180.0);
        for (std::size_t k = 1; k < pts.size(); ++k)
            canvas.line(l.px(pts[k - 1].first), l.py(pts[k - 1].second), l.px(pts[k].first), l.py(pts[k].second),
                        width, kTraceColour);
    }
}

}  // namespace pourpack::render::detail
