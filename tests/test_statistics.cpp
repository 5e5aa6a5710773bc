#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pourpack/statistics.hpp"

namespace {

/// The t of the confidence interval estimate() gives for n values (half of
/// them -1, half +1, the odd one 0): ci95 * sqrt(n) / std = t_{0.975, n-1}.
double implied_t(std::size_t n) {
    std::vector<double> v(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; i += 2) {
        v[i] = -1.0;
        v[i + 1] = 1.0;
    }
    const pourpack::Estimate e = pourpack::estimate(v);
    return e.ci95 * std::sqrt(static_cast<double>(n)) / e.std;
}

}  // namespace

TEST(Statistics, ConfidenceIntervalUsesStudentTQuantiles) {
    // t_{0.975, df} from the tables (Abramowitz & Stegun 26.10; R's qt).
    EXPECT_NEAR(implied_t(2), 12.706204736, 1e-8);
    EXPECT_NEAR(implied_t(3), 4.302652730, 1e-8);
    EXPECT_NEAR(implied_t(6), 2.570581836, 1e-8);
    EXPECT_NEAR(implied_t(11), 2.228138852, 1e-8);
    EXPECT_NEAR(implied_t(20), 2.093024054, 1e-8);
    EXPECT_NEAR(implied_t(31), 2.042272456, 1e-8);
    EXPECT_NEAR(implied_t(100), 1.984216952, 1e-8);
    // Towards the normal quantile 1.959964 (t = z + (z^3 + z) / (4 df) + ...).
    EXPECT_NEAR(implied_t(1000001), 1.959964 + 2.4e-6, 1e-6);
}

TEST(Statistics, EstimateOfKnownValues) {
    const std::vector<double> values{1, 2, 3, 4, 5};
    const pourpack::Estimate e = pourpack::estimate(values);
    EXPECT_EQ(e.count, 5u);
    EXPECT_DOUBLE_EQ(e.mean, 3.0);
    EXPECT_NEAR(e.std, 1.5811388300841898, 1e-15);
    EXPECT_NEAR(e.ci95, 2.776445105197799 * 1.5811388300841898 / std::sqrt(5.0), 1e-12);
    EXPECT_EQ(pourpack::estimate(std::vector<double>{7}).ci95, 0.0);
    EXPECT_EQ(pourpack::estimate(std::vector<double>{7}).std, 0.0);
    EXPECT_EQ(pourpack::estimate(std::vector<double>{}).count, 0u);
    // Two values: t_{0.975, 1} * |a - b| / 2.
    EXPECT_NEAR(pourpack::estimate(std::vector<double>{0.0, 1.0}).ci95, 12.706204736 * 0.5, 1e-8);
}

TEST(Statistics, LineFit) {
    const std::vector<double> x{0, 1, 2, 3}, y{1, 3, 5, 7};
    const auto f = pourpack::fit_line(x, y);
    EXPECT_NEAR(f.slope, 2.0, 1e-12);
    EXPECT_NEAR(f.intercept, 1.0, 1e-12);
    EXPECT_NEAR(f.error, 0.0, 1e-12);
    // Residuals +-0.1 alternating: slope error sqrt(rss / (n-2) / sxx).
    const std::vector<double> y2{1.1, 2.9, 5.1, 6.9};
    const auto g = pourpack::fit_line(x, y2);
    double rss = 0;
    for (int i = 0; i < 4; ++i) rss += std::pow(y2[i] - g.intercept - g.slope * x[i], 2);
    EXPECT_NEAR(g.error, std::sqrt(rss / 2.0 / 5.0), 1e-12);
    EXPECT_GT(g.error, 0.0);
    // Fewer than two distinct x: no line.
    const std::vector<double> same{2, 2, 2}, any{1, 2, 3};
    EXPECT_TRUE(std::isnan(pourpack::fit_line(same, any).slope));
}
