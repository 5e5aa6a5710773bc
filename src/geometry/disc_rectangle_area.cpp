// Exact areas for the analysis: a lens of two discs, and a disc inside an
// axis-aligned rectangle, by inclusion and
// exclusion of the quadrant areas F(X, Y) = |disc ∩ {x <= X, y <= Y}|, each
// an integral of chord lengths in closed form.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "pourpack/analysis.hpp"

namespace pourpack {

namespace {

// Integral of sqrt(R^2 - x^2) from -R to t, for t in [-R, R].
double chord_integral(double t, double R) noexcept {
    t = std::clamp(t, -R, R);
    const double s = std::sqrt(std::max(0.0, R * R - t * t));
    return 0.5 * (t * s + R * R * std::asin(t / R)) + 0.25 * std::numbers::pi * R * R;
}

// Integral of sqrt(R^2 - x^2) over [a, b] ∩ [-R, R] (0 if empty).
double chord_segment(double a, double b, double R) noexcept {
    return b > a ? chord_integral(b, R) - chord_integral(a, R) : 0.0;
}

// Area of the disc of radius R centred at the origin with x <= X and y <= Y.
// The vertical chord at x spans [-s, s], s = sqrt(R^2 - x^2); its part below Y
// is 2s where s <= Y, Y + s where |Y| < s, and nothing where s <= -Y.
double quadrant_area(double X, double Y, double R) noexcept {
    if (Y <= -R || X <= -R) return 0.0;
    const double xe = std::min(X, R);
    if (Y >= R) return 2.0 * chord_segment(-R, xe, R);
    const double xs = std::sqrt(std::max(0.0, R * R - Y * Y));
    // |x| < xs: the chord reaches above Y (Y >= 0) or below it (Y < 0): Y + s.
    const double hi = std::min(xs, xe);
    double area = hi > -xs ? Y * (hi + xs) + chord_segment(-xs, hi, R) : 0.0;
    if (Y >= 0.0) {  // |x| >= xs: the whole chord lies below Y
        area += 2.0 * chord_segment(-R, std::min(-xs, xe), R);
        area += 2.0 * chord_segment(xs, xe, R);
    }
    return area;
}

}  // namespace

double lens_area(double a, double b, double d) noexcept {
    if (d >= a + b) return 0.0;
    const double small = std::min(a, b);
    if (d <= std::abs(a - b)) return std::numbers::pi * small * small;
    const double ca = std::clamp((d * d + a * a - b * b) / (2 * d * a), -1.0, 1.0);
    const double cb = std::clamp((d * d + b * b - a * a) / (2 * d * b), -1.0, 1.0);
    const double k = (-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b);
    return a * a * std::acos(ca) + b * b * std::acos(cb) - 0.5 * std::sqrt(std::max(0.0, k));
}

double disc_rectangle_area(double cx, double cy, double r, double x0, double x1, double y0, double y1) noexcept {
    if (!(r > 0.0) || x1 <= x0 || y1 <= y0) return 0.0;
    if (cx - r >= x0 && cx + r <= x1 && cy - r >= y0 && cy + r <= y1) return std::numbers::pi * r * r;
    if (cx + r <= x0 || cx - r >= x1 || cy + r <= y0 || cy - r >= y1) return 0.0;
    const double a0 = x0 - cx, a1 = x1 - cx, b0 = y0 - cy, b1 = y1 - cy;
    const double area = quadrant_area(a1, b1, r) - quadrant_area(a0, b1, r) - quadrant_area(a1, b0, r) +
                        quadrant_area(a0, b0, r);
    return std::clamp(area, 0.0, std::numbers::pi * r * r);
}

}  // namespace pourpack
