// Pours far up a tall column (coordinate_rounding.hpp): a raft of touching
// particles laid by hand at a height where one ulp of a coordinate exceeds
// the engines' base tolerance of 1e-10 Rmax (2^20.6 Rmax and 2^24 Rmax), and
// the same raft on the floor. A pour onto the raft must take as few fall and
// roll segments there as on the floor, and leave no overlap; with the
// tolerance fixed at 1e-10 Rmax, tangencies went unrecognised up there and
// drops took thousands of segments (a pour of 10^9 discs slowed 150-fold).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "deposition/exact_engine.hpp"
#include "deposition/sphere_engine.hpp"
#include "geometry/coordinate_rounding.hpp"
#include "pourpack/random.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::SplitMix64;

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();
constexpr int kDrops = 1500;
// Rafts on the floor (R = 1 centres at height 1) and high up.
constexpr double kHeights[] = {1.0, 3.0 * 1048576.0, 16777216.0};

struct PourStats {
    std::uint32_t max_events = 0;
    double mean_events = 0.0;
    int locked = 0;
    double worst_overlap = 0.0;  // largest (2 - distance) between any two discs / spheres
};

// Distance overlaps of the dropped particles against each other and the raft,
// by brute force (a few million pairs).
template <class Dist>
double worst_overlap(std::size_t n, Dist dist) {
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < i; ++j) worst = std::max(worst, 2.0 - dist(i, j));
    return worst;
}

PourStats pour_discs(double h) {
    const Container box{50.0, kOpen};
    DepositionOptions options;
    pourpack::detail::ExactEngine engine(box, 1.0, options);
    std::vector<double> x, y;
    for (int k = 0; k < 25; ++k) {  // touching, and touching both walls
        x.push_back(1.0 + 2.0 * k), y.push_back(h);
        engine.insert(x.back(), y.back(), 1.0);
    }
    SplitMix64 draws(7), coins(99);
    PourStats s;
    for (int k = 0; k < kDrops; ++k) {
        const auto p = engine.drop(1.0, 1.0 + 48.0 * draws.uniform(), coins);
        engine.insert(p.x, p.y, 1.0);
        x.push_back(p.x), y.push_back(p.y);
        s.max_events = std::max(s.max_events, p.events);
        s.mean_events += p.events / static_cast<double>(kDrops);
        s.locked += p.locked;
    }
    s.worst_overlap = worst_overlap(x.size(), [&](std::size_t i, std::size_t j) {
        return std::hypot(x[i] - x[j], y[i] - y[j]);
    });
    return s;
}

PourStats pour_spheres(double h) {
    const Container box{16.0, kOpen, 16.0, 3};
    DepositionOptions options;
    pourpack::detail::SphereEngine engine(box, 1.0, options);
    std::vector<double> x, y, z;
    for (int i = 0; i < 8; ++i)  // a square raft, touching, wall to wall
        for (int j = 0; j < 8; ++j) {
            x.push_back(1.0 + 2.0 * i), y.push_back(1.0 + 2.0 * j), z.push_back(h);
            engine.insert(x.back(), y.back(), z.back(), 1.0);
        }
    SplitMix64 draws(7), coins(99);
    PourStats s;
    for (int k = 0; k < kDrops; ++k) {
        const double px = 1.0 + 14.0 * draws.uniform(), py = 1.0 + 14.0 * draws.uniform();
        const auto p = engine.drop(1.0, px, py, coins);
        engine.insert(p.x, p.y, p.z, 1.0);
        x.push_back(p.x), y.push_back(p.y), z.push_back(p.z);
        s.max_events = std::max(s.max_events, p.events);
        s.mean_events += p.events / static_cast<double>(kDrops);
        s.locked += p.locked;
    }
    s.worst_overlap = worst_overlap(x.size(), [&](std::size_t i, std::size_t j) {
        return std::hypot(x[i] - x[j], y[i] - y[j], z[i] - z[j]);
    });
    return s;
}

template <class Pour>
void expect_as_on_the_floor(Pour pour) {
    const PourStats floor = pour(kHeights[0]);
    EXPECT_LT(floor.max_events, 40u);
    for (const double h : kHeights) {
        SCOPED_TRACE(testing::Message() << "raft at height " << h);
        const PourStats s = pour(h);
        EXPECT_LE(s.max_events, 2 * floor.max_events + 4);
        EXPECT_LT(s.mean_events, 1.25 * floor.mean_events + 0.5);
        EXPECT_EQ(s.locked, 0);
        // Overlaps within a few ulps of the height (8 ulps there: 3e-8 at 2^24).
        EXPECT_LE(s.worst_overlap, 2.0 * pourpack::detail::rounding_margin(h + 100.0) + 1e-9);
    }
}

}  // namespace

TEST(TallColumns, ThresholdOfTheRaisedTolerance) {
    using pourpack::detail::tolerance_for_height;
    // 1e-10 Rmax stays until 8 ulps exceed it: from 2^16 on for Rmax = 1.
    EXPECT_EQ(tolerance_for_height(1e-10, 65535.0), 1e-10);
    EXPECT_EQ(tolerance_for_height(1e-10, 65536.0), 0x1.0p-33);
    EXPECT_EQ(tolerance_for_height(1e-10, 3.0 * 1048576.0), 0x1.0p-28);
    EXPECT_EQ(tolerance_for_height(7e-10, 262143.0), 7e-10);  // R = 7: from 2^19 on
    EXPECT_EQ(tolerance_for_height(1e-10, kOpen), 1e-10);
}

TEST(TallColumns, RoundingMarginIsEightSpacingsAsNextafterGivesThem) {
    // rounding_margin steps the bits instead of calling std::nextafter: the
    // same double for every sign and magnitude, subnormal, zero and largest.
    SplitMix64 rng(7);
    std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0x1.0p-1074, 0x1.0p-1022, 0x1.fffffffffffffp-1023,
                              std::numeric_limits<double>::max(), 65536.0, 3.0 * 1048576.0, 1e300};
    for (int k = 0; k < 100000; ++k) xs.push_back(std::ldexp(static_cast<double>(rng.next() >> 11), int(k % 200) - 150));
    for (const double x : xs) {
        const double a = std::abs(x);
        EXPECT_EQ(pourpack::detail::rounding_margin(x), 8.0 * (std::nextafter(a, kOpen) - a)) << x;
    }
}

TEST(TallColumns, DiscsPourOntoAHighRaftAsOntoTheFloor) { expect_as_on_the_floor(pour_discs); }

TEST(TallColumns, SpheresPourOntoAHighRaftAsOntoTheFloor) { expect_as_on_the_floor(pour_spheres); }
