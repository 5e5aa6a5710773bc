#include "overlaps.hpp"

#include <algorithm>

namespace pourpack::render::detail {

void draw_overlaps(Canvas& canvas, const Packing& p, const std::vector<std::array<std::size_t, 2>>& pairs,
                   const ImageLayout& l) {
    if (pairs.empty()) return;
    const double width = std::clamp(0.15 * p.min_radius() * l.scale, 1.5, 3.0 * l.ui);
    for (const auto& [i, j] : pairs) {
        for (const std::size_t k : {i, j}) {
            const double r = p.r[k] * l.scale;
            canvas.ring(l.px(p.x[k]), l.py(p.y[k]), std::max(0.5 * width, r - 0.5 * width), width, kOverlapColour);
        }
        const double dx = p.box.min_image(0, p.x[j] - p.x[i]);
        canvas.line(l.px(p.x[i]), l.py(p.y[i]), l.px(p.x[i] + dx), l.py(p.y[j]), width, kOverlapColour);
    }
}

}  // namespace pourpack::render::detail
