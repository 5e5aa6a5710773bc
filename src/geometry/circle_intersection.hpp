// Intersection of two circles in closed form: where a disc rolling around one
// pivot first touches another disc (both contact loci are circles).
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry/vec2.hpp"

namespace pourpack::detail {

/// Where a point moving along circle (c1, r1) enters circle (c2, r2): of the
/// two common points, the one met first when moving clockwise (dir = +1) or
/// anticlockwise (dir = -1); at the other the point leaves circle 2. Writes it
/// to `at` and returns whether the circles meet at all (`at` is meaningless
/// when they do not). A tangency within rounding gives the touching point: the
/// caller decides whether grazing counts. No branches: the roll's candidate
/// loop stays free of unpredictable jumps.
inline bool entry_point(Vec2 c1, double r1, Vec2 c2, double r2, int dir, Vec2& at) noexcept {
    const Vec2 d = c2 - c1;
    const double d2 = norm2(d);
    const double sum = r1 + r2;
    const double diff = r1 - r2;
    const bool meets = (d2 <= sum * sum) & (d2 >= diff * diff) & (d2 != 0.0);
    // With k = a / |d| (a: distance from c1 to the chord's midpoint) and
    // t = half-chord / |d|, mid = c1 + k d and the points are mid +- t perp(d),
    // perp turning d by +90 degrees: one division and one square root.
    const double inv = 1.0 / d2;
    const double k = 0.5 * (r1 * r1 - r2 * r2 + d2) * inv;
    const double t2 = r1 * r1 * inv - k * k;
    const Vec2 mid = c1 + k * d;
    // Moving clockwise, the entry is on the anticlockwise side of the line c1->c2.
    const double t = dir * std::sqrt(std::max(t2, 0.0));
    at = {mid.x - t * d.y, mid.y + t * d.x};
    return meets;
}

}  // namespace pourpack::detail
