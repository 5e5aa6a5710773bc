#include <gtest/gtest.h>

#include <cmath>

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
    const pourpack::Estimate e = pourpack::estimate({1, 2, 3, 4, 5});
    EXPECT_EQ(e.count, 5u);
    EXPECT_DOUBLE_EQ(e.mean, 3.0);
    EXPECT_NEAR(e.std, 1.5811388300841898, 1e-15);
    EXPECT_NEAR(e.ci95, 2.776445105197799 * 1.5811388300841898 / std::sqrt(5.0), 1e-12);
    EXPECT_EQ(pourpack::estimate({7}).ci95, 0.0);
    EXPECT_EQ(pourpack::estimate({}).count, 0u);
}
