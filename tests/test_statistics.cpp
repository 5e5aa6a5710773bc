#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pourpack/statistics.hpp"

TEST(Statistics, StudentTQuantiles) {
    EXPECT_NEAR(pourpack::student_t_975(1), 12.7062, 1e-4);
    EXPECT_NEAR(pourpack::student_t_975(19), 2.0930, 1e-4);
    EXPECT_NEAR(pourpack::student_t_975(40), 2.021075390306273, 1e-5);
    EXPECT_NEAR(pourpack::student_t_975(99), 1.984216951626, 1e-6);
    EXPECT_NEAR(pourpack::student_t_975(100000), 1.96, 1e-3);
    // Monotone decreasing in df, across the table's end.
    for (std::size_t df = 1; df < 200; ++df) EXPECT_GT(pourpack::student_t_975(df), pourpack::student_t_975(df + 1));
}

TEST(Statistics, EstimateOfKnownValues) {
    const std::vector<double> values{1, 2, 3, 4, 5};
    const pourpack::Estimate e = pourpack::estimate(values);
    EXPECT_EQ(e.count, 5u);
    EXPECT_DOUBLE_EQ(e.mean, 3.0);
    EXPECT_NEAR(e.std, 1.5811388300841898, 1e-15);
    EXPECT_NEAR(e.ci95, 2.776445105197799 * 1.5811388300841898 / std::sqrt(5.0), 1e-12);
    EXPECT_EQ(pourpack::estimate(std::vector<double>{7}).ci95, 0.0);
    EXPECT_EQ(pourpack::estimate(std::vector<double>{}).count, 0u);
}

TEST(Statistics, StudentQuantileMatchesTables) {
    const std::vector<std::pair<double, double>> t975{{1, 12.7062}, {2, 4.3027},  {5, 2.5706},
                                                      {10, 2.2281}, {30, 2.0423}, {99, 1.9842}};
    for (const auto& [df, t] : t975) EXPECT_NEAR(pourpack::student_t_quantile(0.975, df), t, 1e-4) << df;
    EXPECT_NEAR(pourpack::student_t_quantile(0.975, 1e7), 1.959964, 1e-5);
    EXPECT_NEAR(pourpack::student_t_quantile(0.995, 4), 4.6041, 1e-4);
    EXPECT_NEAR(pourpack::student_t_quantile(0.025, 10), -2.2281, 1e-4);
    EXPECT_NEAR(pourpack::student_t_cdf(2.2281, 10), 0.975, 1e-5);
}

TEST(Statistics, EstimateAndLineFit) {
    const std::vector<double> v{1, 2, 3, 4, 5};
    const auto s = pourpack::estimate(v);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_NEAR(s.std, std::sqrt(2.5), 1e-12);
    EXPECT_NEAR(s.ci95, 2.7764 * std::sqrt(2.5) / std::sqrt(5.0), 1e-4);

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
}
