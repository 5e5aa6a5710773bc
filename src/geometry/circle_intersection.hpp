// Intersection of two circles in closed form: where a disc rolling around one
// pivot first touches another disc (both contact loci are circles).
#pragma once

#include <cmath>

#include "geometry/vec2.hpp"

namespace pourpack::detail {

/// Points common to circle (c1, r1) and circle (c2, r2). Returns how many were
/// written to out (0, 1 for a tangency within rounding, or 2).
inline int intersect_circles(Vec2 c1, double r1, Vec2 c2, double r2, Vec2 out[2]) noexcept {
    const Vec2 d = c2 - c1;
    const double d2 = norm2(d);
    const double sum = r1 + r2;
    const double diff = r1 - r2;
    if (d2 > sum * sum || d2 < diff * diff || d2 == 0.0) return 0;
    const double dist = std::sqrt(d2);
    // Distance from c1 to the chord's midpoint along c1->c2, and half-chord.
    const double a = (r1 * r1 - r2 * r2 + d2) / (2.0 * dist);
    const double h2 = r1 * r1 - a * a;
    const Vec2 u = (1.0 / dist) * d;
    const Vec2 mid = c1 + a * u;
    if (h2 <= 0.0) {
        out[0] = mid;
        return 1;
    }
    const double h = std::sqrt(h2);
    out[0] = {mid.x - h * u.y, mid.y + h * u.x};
    out[1] = {mid.x + h * u.y, mid.y - h * u.x};
    return 2;
}

}  // namespace pourpack::detail
