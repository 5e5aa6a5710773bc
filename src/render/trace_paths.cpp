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

std::vector<std::vector<pourpack::detail::Vec3>> trace_points_3d(const DiscTrace& trace, double top, double max_step) {
    using pourpack::detail::Vec3;
    std::vector<std::vector<Vec3>> lines;
    for (const TraceSegment& s : trace.segments) {
        const Vec3 start{s.x0, s.y0, std::min(s.z0, top)};
        if (lines.empty() || !(lines.back().back().x == s.x0 && lines.back().back().y == s.y0 &&
                               lines.back().back().z == s.z0))
            lines.push_back({start});
        std::vector<Vec3>& pts = lines.back();
        if (s.kind == TraceSegment::Kind::Roll) {
            const int pieces = std::max(1, static_cast<int>(std::ceil(s.angle / max_step)));
            for (int k = 1; k < pieces; ++k) {
                const double a = s.angle * k / pieces, c = std::cos(a), n = std::sin(a);
                pts.push_back({s.cx + s.radius * (c * s.e1[0] + n * s.e2[0]),
                               s.cy + s.radius * (c * s.e1[1] + n * s.e2[1]),
                               s.cz + s.radius * (c * s.e1[2] + n * s.e2[2])});
            }
        }
        pts.push_back({s.x1, s.y1, s.z1});  // exactly the recorded end
    }
    return lines;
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
