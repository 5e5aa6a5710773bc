#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "pourpack/random.hpp"

using pourpack::SplitMix64;

TEST(Random, SplitMix64KnownValues) {
    // Reference values of SplitMix64 seeded with 0 (from the published C code).
    SplitMix64 g(0);
    EXPECT_EQ(g.next(), 0xE220A8397B1DCDAFULL);
    EXPECT_EQ(g.next(), 0x6E789E6AA1B965F4ULL);
    EXPECT_EQ(g.next(), 0x06C45D188009454FULL);
}

TEST(Random, UnitIntervalIsHalfOpenAndUniform) {
    EXPECT_EQ(SplitMix64::to_unit(0), 0.0);
    EXPECT_LT(SplitMix64::to_unit(~0ULL), 1.0);
    SplitMix64 g(42);
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = g.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        sum2 += u * u;
    }
    EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}

TEST(Random, DerivedSeedsDiffer) {
    std::set<std::uint64_t> seen;
    for (std::uint64_t s = 0; s < 4; ++s)
        for (std::uint64_t k = 0; k < 1000; ++k) seen.insert(pourpack::derive_seed(s, k));
    EXPECT_EQ(seen.size(), 4000u);
}
