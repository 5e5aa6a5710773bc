// The closed-form disc-rectangle area against numeric integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pourpack/analysis.hpp"
#include "pourpack/random.hpp"

namespace {

// Composite Simpson of the clipped chord length, over x = cx + r sin(t) so
// that the square-root ends of the disc do not spoil the convergence.
double numeric(double cx, double cy, double r, double x0, double x1, double y0, double y1) {
    const double a = std::max(x0, cx - r), b = std::min(x1, cx + r);
    if (b <= a) return 0.0;
    const double ta = std::asin(std::clamp((a - cx) / r, -1.0, 1.0));
    const double tb = std::asin(std::clamp((b - cx) / r, -1.0, 1.0));
    const int n = 20000;
    const double h = (tb - ta) / n;
    auto f = [&](double t) {
        const double s = r * std::cos(t);
        return std::max(0.0, std::min(y1, cy + s) - std::max(y0, cy - s)) * r * std::cos(t);
    };
    double sum = f(ta) + f(tb);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(ta + i * h);
    return sum * h / 3.0;
}

}  // namespace

TEST(DiscRectangleArea, SimpleCases) {
    const double pi = std::numbers::pi;
    EXPECT_DOUBLE_EQ(pourpack::disc_rectangle_area(0, 0, 1, -2, 2, -2, 2), pi);
    EXPECT_DOUBLE_EQ(pourpack::disc_rectangle_area(0, 0, 1, 2, 3, -2, 2), 0.0);
    EXPECT_NEAR(pourpack::disc_rectangle_area(0, 0, 1, 0, 2, -2, 2), pi / 2, 1e-14);
    EXPECT_NEAR(pourpack::disc_rectangle_area(0, 0, 1, 0, 2, 0, 2), pi / 4, 1e-14);
    EXPECT_NEAR(pourpack::disc_rectangle_area(0, 0, 1, -2, 2, 0.5, 2), pi / 3 - std::sqrt(3.0) / 4, 1e-14);
    // A square inscribed in the circle: all of the square.
    const double h = std::sqrt(0.5);
    EXPECT_NEAR(pourpack::disc_rectangle_area(0, 0, 1, -h, h, -h, h), 2.0, 1e-14);
}

TEST(DiscRectangleArea, MatchesNumericIntegrationOnRandomCases) {
    pourpack::SplitMix64 g(11);
    for (int k = 0; k < 400; ++k) {
        const double r = 0.2 + 2 * g.uniform();
        const double cx = 4 * g.uniform() - 2, cy = 4 * g.uniform() - 2;
        double x0 = 4 * g.uniform() - 2, x1 = 4 * g.uniform() - 2, y0 = 4 * g.uniform() - 2, y1 = 4 * g.uniform() - 2;
        if (x1 < x0) std::swap(x0, x1);
        if (y1 < y0) std::swap(y0, y1);
        const double exact = pourpack::disc_rectangle_area(cx, cy, r, x0, x1, y0, y1);
        EXPECT_NEAR(exact, numeric(cx, cy, r, x0, x1, y0, y1), 1e-7) << k;
    }
}

TEST(LensArea, KnownValuesAndLimits) {
    const double pi = std::numbers::pi;
    EXPECT_NEAR(pourpack::lens_area(1, 1, 1), 2 * pi / 3 - std::sqrt(3.0) / 2, 1e-14);
    EXPECT_EQ(pourpack::lens_area(1, 1, 2), 0.0);
    EXPECT_NEAR(pourpack::lens_area(2, 0.5, 1.0), pi * 0.25, 1e-14);  // small disc inside
    // Against the disc-rectangle area: a unit disc cut by its chord at x = 0.5
    // is half of the lens of two unit discs 1 apart.
    EXPECT_NEAR(pourpack::lens_area(1, 1, 1) / 2, pourpack::disc_rectangle_area(0, 0, 1, 0.5, 2, -2, 2), 1e-14);
}
