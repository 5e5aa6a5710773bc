// The stepped reference engine (the paper's method), driven directly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "deposition/stepped_engine.hpp"
#include "geometry/support.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::SplitMix64;
using pourpack::detail::Normal;
using pourpack::detail::Placement;
using pourpack::detail::SteppedEngine;

namespace {

constexpr double kTol = 1e-9;

DepositionOptions options_with_step(double dy) {
    DepositionOptions o;
    o.dy = dy;
    return o;
}

double dist(double x1, double y1, double x2, double y2) { return std::hypot(x1 - x2, y1 - y2); }

struct Disc {
    double x, y, r;
};

/// The deposition loop of the brief: attempts until `max_failures`
/// consecutive discards (y + r > H) or `max_attempts`.
std::vector<Disc> fill(const Container& box, double rmin, double rmax, std::uint64_t seed,
                       int max_failures, int max_attempts, int* locked = nullptr) {
    SteppedEngine engine(box, rmax, options_with_step(0.01 * rmin));
    SplitMix64 g(seed);
    std::vector<Disc> discs;
    int failures = 0;
    if (locked) *locked = 0;
    for (int k = 0; k < max_attempts && failures < max_failures; ++k) {
        const double r = rmin == rmax ? rmax : rmin + (rmax - rmin) * g.uniform();
        const double x0 = r + (box.width - 2.0 * r) * g.uniform();
        const Placement p = engine.drop(r, x0, g);
        if (p.y + r > box.height) {
            ++failures;
            continue;
        }
        failures = 0;
        if (p.locked && locked) ++*locked;
        engine.insert(p.x, p.y, r);
        discs.push_back({p.x, p.y, r});
    }
    return discs;
}

/// Checks the invariants of SPEC section 5 (geometry part) on a packing.
void expect_valid(const Container& box, const std::vector<Disc>& d, double rmax) {
    const double tol = kTol * rmax;
    for (std::size_t i = 0; i < d.size(); ++i) {
        ASSERT_GE(d[i].x - d[i].r, -tol) << "disc " << i;
        ASSERT_LE(d[i].x + d[i].r, box.width + tol) << "disc " << i;
        ASSERT_GE(d[i].y - d[i].r, -tol) << "disc " << i;
        ASSERT_LE(d[i].y + d[i].r, box.height + tol) << "disc " << i;
        std::vector<Normal> normals;
        for (std::size_t j = 0; j < d.size(); ++j) {
            if (j == i) continue;
            const double dd = dist(d[i].x, d[i].y, d[j].x, d[j].y);
            ASSERT_GE(dd, d[i].r + d[j].r - tol) << "discs " << i << " and " << j << " overlap";
            if (j < i && dd <= d[i].r + d[j].r + tol)
                normals.push_back({(d[i].x - d[j].x) / dd, (d[i].y - d[j].y) / dd});
        }
        if (d[i].y - d[i].r <= tol) continue;  // on the floor
        if (d[i].x - d[i].r <= tol) normals.push_back({1.0, 0.0});
        if (box.width - d[i].x - d[i].r <= tol) normals.push_back({-1.0, 0.0});
        EXPECT_TRUE(pourpack::detail::is_supported(normals.data(), normals.size(), 1e-12))
            << "disc " << i << " at (" << d[i].x << ", " << d[i].y << ") r " << d[i].r
            << " is not supported by earlier discs and walls";
    }
}

}  // namespace

TEST(SteppedEngine, StepDefaultsToOneHundredthOfRmin) {
    DepositionOptions o;
    o.radii = pourpack::RadiusDistribution::mono(5.0);
    o.dy = 0.0;
    EXPECT_DOUBLE_EQ(SteppedEngine(Container{100.0, 100.0}, 5.0, o).step(), 0.05);
    o.dy = 0.2;
    EXPECT_DOUBLE_EQ(SteppedEngine(Container{100.0, 100.0}, 5.0, o).step(), 0.2);
}

TEST(SteppedEngine, FirstDiscLandsOnTheFloorAtX0) {
    SteppedEngine e(Container{100.0, 100.0}, 5.0, options_with_step(0.05));
    SplitMix64 coins(1);
    const Placement p = e.drop(5.0, 37.3, coins);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.x, 37.3);
    EXPECT_EQ(p.y, 5.0);
    EXPECT_EQ(p.events, 1u);
    EXPECT_EQ(e.size(), 0u);
}

TEST(SteppedEngine, DiscExactlyAboveAFloorDiscRollsToEitherSideOntoTheFloor) {
    SteppedEngine e(Container{100.0, 100.0}, 5.0, options_with_step(0.05));
    e.insert(50.0, 5.0, 5.0);
    bool left = false, right = false;
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
        SplitMix64 coins(seed);
        const Placement p = e.drop(5.0, 50.0, coins);
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.y, 5.0);
        EXPECT_NEAR(dist(p.x, p.y, 50.0, 5.0), 10.0, kTol);
        EXPECT_GE(p.events, 2u);  // fall, roll
        (p.x > 50.0 ? right : left) = true;
    }
    EXPECT_TRUE(left);   // the coin decides the side
    EXPECT_TRUE(right);
}

TEST(SteppedEngine, SmallDiscRollsOffDetachesAtPivotHeightAndFalls) {
    SteppedEngine e(Container{100.0, 100.0}, 5.0, options_with_step(0.02));
    e.insert(50.0, 5.0, 5.0);
    SplitMix64 coins(3);
    const Placement p = e.drop(2.0, 51.0, coins);
    EXPECT_FALSE(p.locked);
    // Detaches exactly at (50 + 7, 5), then falls straight down to the floor.
    EXPECT_NEAR(p.x, 57.0, kTol);
    EXPECT_EQ(p.y, 2.0);
    EXPECT_EQ(p.events, 3u);  // fall, roll, fall
}

TEST(SteppedEngine, RestsOnTwoFloorDiscsWithAGap) {
    SteppedEngine e(Container{100.0, 100.0}, 5.0, options_with_step(0.05));
    e.insert(40.0, 5.0, 5.0);
    e.insert(50.5, 5.0, 5.0);  // 2R + 0.5 apart
    SplitMix64 coins(1);
    const Placement p = e.drop(5.0, 45.25 + 0.3, coins);
    EXPECT_FALSE(p.locked);
    EXPECT_NEAR(dist(p.x, p.y, 40.0, 5.0), 10.0, kTol);
    EXPECT_NEAR(dist(p.x, p.y, 50.5, 5.0), 10.0, kTol);
    EXPECT_GT(p.x, 40.0);
    EXPECT_LT(p.x, 50.5);
    EXPECT_NEAR(p.x, 45.25, 1e-8);  // the symmetric rest position
    EXPECT_GT(p.y, 5.0);
}

TEST(SteppedEngine, RestsOnTwoUnequalDiscsAfterRollingAroundTheFirst) {
    SteppedEngine e(Container{100.0, 100.0}, 5.0, options_with_step(0.03));
    e.insert(40.0, 5.0, 5.0);
    e.insert(49.0, 3.0, 3.0);
    SplitMix64 coins(1);
    const Placement p = e.drop(3.0, 41.0, coins);  // lands on the big one, rolls right
    EXPECT_FALSE(p.locked);
    EXPECT_NEAR(dist(p.x, p.y, 40.0, 5.0), 8.0, kTol);
    EXPECT_NEAR(dist(p.x, p.y, 49.0, 3.0), 6.0, kTol);
    EXPECT_GT(p.x, 40.0);
    EXPECT_LT(p.x, 49.0);
    EXPECT_EQ(p.events, 2u);  // fall, roll
}

TEST(SteppedEngine, MeetingADiscOnTheSameSideKeepsRollingAroundIt) {
    // The disc lands on P, rolls right, meets Q whose centre is also left of
    // its own: unstable, so it rolls on around Q, detaches at Q's height and
    // falls to the floor.
    SteppedEngine e(Container{100.0, 100.0}, 3.0, options_with_step(0.01));
    e.insert(50.0, 20.0, 1.0);         // P (floating; the engine does not care)
    e.insert(53.236, 15.391, 3.0);     // Q
    SplitMix64 coins(1);
    const Placement p = e.drop(3.0, 50.3, coins);
    EXPECT_FALSE(p.locked);
    EXPECT_NEAR(p.x, 53.236 + 6.0, kTol);
    EXPECT_EQ(p.y, 3.0);
    EXPECT_EQ(p.events, 4u);  // fall, roll around P, roll around Q, fall
}

TEST(SteppedEngine, RollingTowardsTheRightWallEndsTouchingWallAndPivot) {
    SteppedEngine e(Container{30.0, 100.0}, 5.0, options_with_step(0.05));
    e.insert(24.0, 5.0, 5.0);  // 1 from the right wall
    SplitMix64 coins(1);
    const Placement p = e.drop(5.0, 25.0, coins);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.x, 25.0);  // set exactly to L - r
    EXPECT_NEAR(dist(p.x, p.y, 24.0, 5.0), 10.0, kTol);
    EXPECT_NEAR(p.y, 5.0 + std::sqrt(99.0), kTol);
}

TEST(SteppedEngine, RollingTowardsTheLeftWallEndsTouchingWallAndPivot) {
    SteppedEngine e(Container{30.0, 100.0}, 5.0, options_with_step(0.05));
    e.insert(6.0, 5.0, 5.0);  // 1 from the left wall
    SplitMix64 coins(1);
    const Placement p = e.drop(5.0, 5.5, coins);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.x, 5.0);  // set exactly to r
    EXPECT_NEAR(dist(p.x, p.y, 6.0, 5.0), 10.0, kTol);
    EXPECT_NEAR(p.y, 5.0 + std::sqrt(99.0), kTol);
}

TEST(SteppedEngine, DiscsOfHalfTheWidthStackVertically) {
    const Container box{10.0, 100.0};
    SteppedEngine e(box, 5.0, options_with_step(0.05));
    SplitMix64 coins(1);
    for (int k = 0; k < 6; ++k) {
        const Placement p = e.drop(5.0, 5.0, coins);
        EXPECT_FALSE(p.locked) << "disc " << k;
        EXPECT_EQ(p.x, 5.0) << "disc " << k;
        EXPECT_NEAR(p.y, 5.0 + 10.0 * k, kTol) << "disc " << k;
        e.insert(p.x, p.y, 5.0);
    }
}

TEST(SteppedEngine, MonodisperseFillIsValid) {
    const Container box{100.0, 100.0};
    int locked = 0;
    const std::vector<Disc> d = fill(box, 5.0, 5.0, 11, 200, 20000, &locked);
    EXPECT_EQ(locked, 0);
    // 100 x 100 holds about 0.8 * 10^4 / (25 pi) ~ 100 discs of R = 5 when dense.
    EXPECT_GT(d.size(), 70u);
    EXPECT_LT(d.size(), 120u);
    expect_valid(box, d, 5.0);
}

TEST(SteppedEngine, PolydisperseFillIsValid) {
    const Container box{100.0, 80.0};
    int locked = 0;
    const std::vector<Disc> d = fill(box, 2.0, 5.0, 5, 200, 20000, &locked);
    EXPECT_EQ(locked, 0);
    EXPECT_GT(d.size(), 100u);
    expect_valid(box, d, 5.0);
}
