// The exact sphere engine (SPEC section 6): hand-computed scenarios, the
// event solver and the cone test, an independent brute-force checker of the
// invariants over many seeds and distributions, and the bulk figures of the
// monodisperse pile against Visscher & Bolsterli (eta ~ 0.58, mean
// coordination 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "deposition/exact_engine.hpp"
#include "deposition/sphere_engine.hpp"
#include "geometry/sphere_support.hpp"
#include "pourpack/error.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::RadiusDistribution;
using pourpack::SplitMix64;
using pourpack::detail::arc_entry;
using pourpack::detail::SphereEngine;
using pourpack::detail::SpherePlacement;
using pourpack::detail::SpherePour;

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();

Container box3(double L, double W, double H = kOpen) { return Container{L, H, W, 3}; }
Container periodic3(double L, double W, double H = kOpen) {
    Container c{L, H, W, 3};
    c.periodic = true;
    return c;
}

DepositionOptions options_with(double neck) {
    DepositionOptions o;
    o.neck = neck;
    return o;
}

struct Scene {
    Container box;
    DepositionOptions options;
    SphereEngine engine;
    SplitMix64 coins{99};
    Scene(double L, double W, double rmax, double neck = 0.0)
        : box(box3(L, W)), options(options_with(neck)), engine(box, rmax, options) {}
    Scene(const Container& c, double rmax) : box(c), options(options_with(0.0)), engine(box, rmax, options) {}
    SpherePlacement drop(double r, double x, double y) { return engine.drop(r, x, y, coins); }
    SpherePlacement place(double r, double x, double y) {
        const SpherePlacement p = drop(r, x, y);
        engine.insert(p.x, p.y, p.z, r);
        return p;
    }
    void put(double x, double y, double z, double r) { engine.insert(x, y, z, r); }
};

double dist3(double x1, double y1, double z1, double x2, double y2, double z2) {
    return std::sqrt((x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2) + (z1 - z2) * (z1 - z2));
}

const double kS3 = std::sqrt(3.0);

}  // namespace

// ---- the event solver ----------------------------------------------------------------

TEST(ArcEntry, FindsTheDecreasingCrossing) {
    // f = cos s - 1/2 enters the negative side at s = pi/3.
    EXPECT_NEAR(arc_entry(-0.5, 1.0, 0.0, 1e8, 1e-12), std::tan(std::numbers::pi / 6), 1e-15);
    // f = -1 + cos s + sin s: zero at s = 0 (leaving) and s = pi/2 (entering).
    EXPECT_NEAR(arc_entry(-1.0, 1.0, 1.0, 1e8, 1e-12), 1.0, 1e-15);
    // ... which is beyond an arc ending at s = pi/4.
    EXPECT_EQ(arc_entry(-1.0, 1.0, 1.0, std::tan(std::numbers::pi / 8), 1e-12), std::numeric_limits<double>::infinity());
    // Touching at s = 0 and going in: entered at once, never skipped.
    EXPECT_EQ(arc_entry(-1.0, 1.0, -1.0, 1e8, 1e-12), 0.0);
    // Tangent at s = 0 and curving in (second order): entered at once.
    EXPECT_EQ(arc_entry(-1.0, 1.0, 0.0, 1e8, 1e-12), 0.0);
    // Tangent and curving away, or a dip shallower than the tolerance: a graze.
    EXPECT_EQ(arc_entry(1.0, -1.0, 0.0, 1e8, 1e-12), std::numeric_limits<double>::infinity());
    EXPECT_EQ(arc_entry(1.0 + 1e-14, -1.0, 1e-7, 1e8, 1e-12), std::numeric_limits<double>::infinity());
    // Identically zero (a wall parallel to the motion): no event.
    EXPECT_EQ(arc_entry(0.0, 0.0, 0.0, 1e8, 1e-12), std::numeric_limits<double>::infinity());
    // A crossing in the past (s < 0) is not an event.
    EXPECT_EQ(arc_entry(-0.5, 1.0, 1.0, 0.01, 1e-12), std::numeric_limits<double>::infinity());
}

TEST(ArcEntry, SmallRootsAreAccurate) {
    // f = sin(s0 - s) scaled: K = 0, A = sin s0, B = -cos s0; root at s = s0.
    for (double s0 : {1e-9, 1e-6, 1e-3, 0.5, 2.0, 3.0}) {
        const double t = arc_entry(0.0, std::sin(s0), -std::cos(s0), 1e8, 0.0);
        EXPECT_NEAR(2.0 * std::atan(t), s0, 1e-15 * std::max(1.0, s0)) << s0;
    }
}

// ---- the definition of rest in 3D -------------------------------------------------------

TEST(SphereSupport, ConeOfNormals) {
    using pourpack::detail::is_supported_3d;
    using pourpack::detail::project_gravity;
    using pourpack::detail::Vec3;
    const double c = std::sqrt(2.0 / 3.0), s = std::sqrt(1.0 / 3.0);
    // A tetrahedral pocket: three normals tilted by the same angle, 120 degrees apart.
    Vec3 pocket[3];
    for (int k = 0; k < 3; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 3.0;
        pocket[k] = {s * std::cos(a), s * std::sin(a), c};
    }
    EXPECT_TRUE(is_supported_3d(pocket, 3));
    EXPECT_FALSE(is_supported_3d(pocket, 2));  // two: the sphere rolls along their circle
    const auto two = project_gravity(pocket, 2, 1e-10);
    EXPECT_EQ(two.size, 2);
    EXPECT_FALSE(two.balanced);
    // Dead centre on one sphere: balanced, but every horizontal direction is free.
    const Vec3 up{0.0, 0.0, 1.0};
    EXPECT_TRUE(project_gravity(&up, 1, 1e-10).balanced);
    EXPECT_FALSE(is_supported_3d(&up, 1));
    // ... held in a square column by four walls; two parallel walls leave two directions.
    const Vec3 column[5] = {up, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    EXPECT_TRUE(is_supported_3d(column, 5));
    EXPECT_FALSE(is_supported_3d(column, 3));
    // Two supports in a vertical plane: balanced, but unstable in 3D.
    const Vec3 plane[2] = {{0.6, 0.0, 0.8}, {-0.6, 0.0, 0.8}};
    EXPECT_TRUE(project_gravity(plane, 2, 1e-10).balanced);
    EXPECT_FALSE(is_supported_3d(plane, 2));
    // Four normals of a square pyramid: up is on the edge of every triangle of
    // three of them, strictly inside the cone of all four.
    Vec3 square[4];
    for (int k = 0; k < 4; ++k) {
        const double a = std::numbers::pi / 2 * k;
        square[k] = {s * std::cos(a), s * std::sin(a), c};
    }
    EXPECT_TRUE(is_supported_3d(square, 4));
    EXPECT_FALSE(is_supported_3d(square, 3));
    // A sphere and a wall in a corner-free configuration: the wall on the far side
    // of the support is no help.
    const Vec3 one_side[2] = {{0.6, 0.0, 0.8}, {1.0, 0.0, 0.0}};
    EXPECT_FALSE(project_gravity(one_side, 2, 1e-10).balanced);
    // A sphere resting on one sphere in a corner of two walls.
    const double h = 1.0 / std::sqrt(2.0);
    const Vec3 corner[3] = {{-0.5, -0.5, h}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_TRUE(is_supported_3d(corner, 3));
}

// ---- hand-computed scenarios ---------------------------------------------------------

TEST(SphereEngine, FirstSphereLandsOnTheFloorBelowItsStart) {
    Scene s(10, 10, 1);
    const SpherePlacement p = s.drop(1.0, 3.25, 4.5);
    EXPECT_EQ(p.x, 3.25);
    EXPECT_EQ(p.y, 4.5);
    EXPECT_EQ(p.z, 1.0);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.events, 1u);
}

TEST(SphereEngine, RestsOnThreeTouchingSpheresAtTheirCentroid) {
    Scene s(12, 12, 1);
    s.put(5, 5, 1, 1);
    s.put(7, 5, 1, 1);
    s.put(6, 5 + kS3, 1, 1);
    const SpherePlacement p = s.drop(1.0, 6.0, 5.0 + kS3 / 3);
    EXPECT_NEAR(p.x, 6.0, 1e-12);
    EXPECT_NEAR(p.y, 5.0 + kS3 / 3, 1e-12);
    EXPECT_NEAR(p.z - 1.0, 2.0 * std::sqrt(2.0 / 3.0), 1e-12);  // 2R sqrt(2/3) above theirs
    EXPECT_NEAR(p.z, 1.0 + 2.0 * std::sqrt(2.0 / 3.0), 1e-12);  // R + 2R sqrt(2/3) above the floor
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.balances, 0u);
    EXPECT_EQ(p.events, 1u);  // lands on all three at once
}

TEST(SphereEngine, DroppedOffCentreRollsIntoThePocketOfThree) {
    const double cy = 5.0 + kS3 / 3, zp = 1.0 + 2.0 * std::sqrt(2.0 / 3.0);
    const double offsets[][2] = {{0.1, 0.0}, {-0.2, 0.13}, {0.05, -0.3}, {0.31, 0.2}, {-0.4, -0.17}, {0.0, 0.45}};
    for (const auto& o : offsets) {
        Scene s(12, 12, 1);
        s.put(5, 5, 1, 1);
        s.put(7, 5, 1, 1);
        s.put(6, 5 + kS3, 1, 1);
        const SpherePlacement p = s.drop(1.0, 6.0 + o[0], cy + o[1]);
        EXPECT_NEAR(p.x, 6.0, 1e-10) << o[0] << "," << o[1];
        EXPECT_NEAR(p.y, cy, 1e-10) << o[0] << "," << o[1];
        EXPECT_NEAR(p.z, zp, 1e-10) << o[0] << "," << o[1];
        EXPECT_GE(p.events, 2u);  // fall, then at least one roll
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.balances, 0u);
    }
}

TEST(SphereEngine, RollsOffOneSphereIntoTheGrooveOfTwoAndDownToTheFloor) {
    Scene s(12, 12, 1);
    s.put(5, 5, 1, 1);
    s.put(7, 5, 1, 1);
    // Lands on the first, rolls along its meridian towards (0.6, 0.8), meets the
    // second in the plane x = 6, rolls down the groove (the circle of centre
    // (6, 5, 1), radius sqrt 3 in that plane) to the floor.
    const SpherePlacement p = s.drop(1.0, 5.3, 5.4);
    EXPECT_NEAR(p.x, 6.0, 1e-12);
    EXPECT_NEAR(p.y, 5.0 + kS3, 1e-12);
    EXPECT_DOUBLE_EQ(p.z, 1.0);
    EXPECT_EQ(p.events, 3u);
    EXPECT_FALSE(p.locked);
}

TEST(SphereEngine, RollsDownTheGrooveIntoASideWallAndRestsThere) {
    // As above, with the back wall at y = 7: the groove ends at y = 6, where
    // the sphere rests on both spheres and the wall (forces 1/sqrt2 each).
    Scene s(12, 7, 1);
    s.put(5, 5, 1, 1);
    s.put(7, 5, 1, 1);
    const SpherePlacement p = s.drop(1.0, 5.3, 5.4);
    EXPECT_NEAR(p.x, 6.0, 1e-12);
    EXPECT_NEAR(p.y, 6.0, 1e-12);
    EXPECT_NEAR(p.z, 1.0 + std::sqrt(2.0), 1e-12);
    EXPECT_FALSE(p.locked);
}

TEST(SphereEngine, RollsIntoASideWallAndAlongItToTheFloor) {
    // Lands on A, rolls towards the left wall, meets it, then rolls on the
    // circle of A and the wall (plane x = 1, centre (1, 5, 1), radius sqrt 3)
    // down to the floor.
    Scene s(10, 10, 1);
    s.put(2, 5, 1, 1);
    const SpherePlacement p = s.drop(1.0, 1.3, 5.2);
    EXPECT_DOUBLE_EQ(p.x, 1.0);
    EXPECT_NEAR(p.y, 5.0 + kS3, 1e-12);
    EXPECT_DOUBLE_EQ(p.z, 1.0);
    EXPECT_EQ(p.events, 3u);
}

TEST(SphereEngine, RollsIntoACornerOfTwoWallsAndRestsOnOneSphere) {
    // A at (2, 2, 1); the dropped sphere meets the front wall, rolls along it
    // into the left wall and rests at (1, 1, 1 + sqrt 2): forces sqrt 2 on A,
    // sqrt 2 / 2 on each wall.
    for (const auto& start : {std::array<double, 2>{1.2, 1.1}, std::array<double, 2>{1.1, 1.25},
                              std::array<double, 2>{1.5, 1.5}}) {
        Scene s(10, 10, 1);
        s.put(2, 2, 1, 1);
        const SpherePlacement p = s.drop(1.0, start[0], start[1]);
        EXPECT_DOUBLE_EQ(p.x, 1.0);
        EXPECT_DOUBLE_EQ(p.y, 1.0);
        EXPECT_NEAR(p.z, 1.0 + std::sqrt(2.0), 1e-12);
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.balances, 0u);
    }
}

TEST(SphereEngine, DeadCentreLandingOnOneSphereRollsOffToTheFloor) {
    int quadrant[4] = {0, 0, 0, 0};
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        Scene s(10, 10, 1);
        s.coins = SplitMix64(seed);
        s.put(5, 5, 1, 1);
        const SpherePlacement p = s.drop(1.0, 5.0, 5.0);
        EXPECT_EQ(p.balances, 1u);
        EXPECT_FALSE(p.locked);
        EXPECT_DOUBLE_EQ(p.z, 1.0);
        EXPECT_NEAR(std::hypot(p.x - 5.0, p.y - 5.0), 2.0, 1e-12);
        quadrant[(p.x > 5.0 ? 1 : 0) + (p.y > 5.0 ? 2 : 0)]++;
    }
    for (int q : quadrant) EXPECT_GT(q, 5);
}

TEST(SphereEngine, DeadCentreLandingWithANeck) {
    // Contact radius rho = sqrt(1 - 0.36) = 0.8: spheres touch at 1.6.
    Scene s(10, 10, 1, 0.6);
    s.put(5, 5, 1, 1);
    const SpherePlacement p = s.drop(1.0, 5.0, 5.0);
    EXPECT_EQ(p.balances, 1u);
    EXPECT_DOUBLE_EQ(p.z, 1.0);  // the floor meets the full radius
    EXPECT_NEAR(std::hypot(p.x - 5.0, p.y - 5.0), 1.6, 1e-12);
    Scene t(10, 10, 1, 0.6);
    t.put(5, 5, 1, 1);
    const SpherePlacement q = t.drop(1.0, 5.5, 5.0);
    EXPECT_EQ(q.balances, 0u);
    EXPECT_NEAR(q.x, 6.6, 1e-12);
    EXPECT_NEAR(q.y, 5.0, 1e-12);
}

TEST(SphereEngine, SymmetricDropOnTwoSpheresIsABalanceThatRollsAlongTheGroove) {
    // Dropped exactly between two touching floor spheres it lands on both at
    // the top of their common circle: two positive forces in a vertical
    // plane, unstable in 3D; it rolls off along +y or -y, down the groove.
    int plus = 0, minus = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        Scene s(12, 12, 1);
        s.coins = SplitMix64(seed);
        s.put(5, 5, 1, 1);
        s.put(7, 5, 1, 1);
        const SpherePlacement p = s.drop(1.0, 6.0, 5.0);
        EXPECT_EQ(p.balances, 1u);
        EXPECT_FALSE(p.locked);
        EXPECT_NEAR(p.x, 6.0, 1e-9);
        EXPECT_NEAR(std::abs(p.y - 5.0), kS3, 1e-9);
        EXPECT_NEAR(p.z, 1.0, 1e-12);
        (p.y > 5.0 ? plus : minus)++;
    }
    EXPECT_GT(plus, 5);
    EXPECT_GT(minus, 5);
}

TEST(SphereEngine, ExactColumnInABoxTwoRadiiWide) {
    // x0 = y0 = R: each sphere lands dead-centre on the one below, touching
    // all four walls, which hold it: a column, no roll-off.
    Scene s(2, 2, 1);
    for (int k = 0; k < 10; ++k) {
        const SpherePlacement p = s.place(1.0, 1.0, 1.0);
        EXPECT_EQ(p.x, 1.0);
        EXPECT_EQ(p.y, 1.0);
        EXPECT_NEAR(p.z, 1.0 + 2.0 * k, 1e-12);
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.balances, 0u);
    }
}

TEST(SphereEngine, TwoToOneCoincidenceRollsOffTheSmallSphereTop) {
    // Large spheres (R = 2) touching on the floor, a small one (r = 1) on the
    // floor in their groove at x = 12. A small sphere dropped into the groove
    // rolls along it and lands exactly on top of the small one (the 2:1
    // coincidence of SPEC section 6 item 4): a balance with zero forces on
    // the large ones; it rolls off along a free direction (x-component >= |y|).
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Scene s(24, 20, 2);
        s.coins = SplitMix64(seed);
        s.put(10, 8, 2, 2);
        s.put(10, 12, 2, 2);
        s.put(12, 10, 1, 1);
        const SpherePlacement p = s.drop(1.0, 10.3, 10.0);
        EXPECT_EQ(p.balances, 1u);
        EXPECT_FALSE(p.locked);
        EXPECT_GT(p.x, 12.0);
        // Ends on the floor or against one of the large spheres, never overlapping.
        EXPECT_GE(dist3(p.x, p.y, p.z, 10, 8, 2), 3.0 - 1e-9);
        EXPECT_GE(dist3(p.x, p.y, p.z, 10, 12, 2), 3.0 - 1e-9);
        EXPECT_GE(dist3(p.x, p.y, p.z, 12, 10, 1), 2.0 - 1e-9);
        EXPECT_NEAR(p.z, 1.0, 1e-12);
    }
}

TEST(SphereEngine, PlanarBoxReproducesTheDiscEngine) {
    // Depth exactly 2R: every sphere is centred on y = R and touches the front
    // and back walls, which leave only the motions of the plane: the packing
    // is the 2D one of the disc engine, disc for disc.
    const double L = 24.0;
    Container box2{L, 1e9};
    DepositionOptions o2;
    SplitMix64 coins2(1);
    Scene t(L, 2.0, 1.0);
    pourpack::detail::ExactEngine disc1(box2, 1.0, o2);
    SplitMix64 draws1(11);
    for (int k = 0; k < 300; ++k) {
        const double x0 = 1.0 + (L - 2.0) * draws1.uniform();
        const SpherePlacement p = t.engine.drop(1.0, x0, 1.0, t.coins);
        const pourpack::detail::Placement q = disc1.drop(1.0, x0, coins2);
        ASSERT_NEAR(p.x, q.x, 1e-9) << k;
        ASSERT_NEAR(p.z, q.y, 1e-9) << k;
        EXPECT_EQ(p.y, 1.0);
        EXPECT_FALSE(p.locked);
        t.engine.insert(p.x, p.y, p.z, 1.0);
        disc1.insert(q.x, q.y, 1.0);
    }
}

namespace {

/// Whether the spheres at `c` (R = 1) within `reach` of the rest p hold it
/// up strictly (is_supported_3d), and the largest overlap.
struct PocketRest {
    bool strict = false;    // contacts within the engine's 1e-10
    bool validate = false;  // contacts within validate's 1e-9, cone tolerance 0.5e-10 (check_packing)
    double overlap = 0.0;
};
PocketRest pocket_rest(const SpherePlacement& p, const double (*c)[3], int n) {
    std::vector<pourpack::detail::Vec3> strict, loose;
    PocketRest out;
    for (int k = 0; k < n; ++k) {
        const double dx = p.x - c[k][0], dy = p.y - c[k][1], dz = p.z - c[k][2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        out.overlap = std::max(out.overlap, 2.0 - d);
        if (d - 2.0 <= 1e-10) strict.push_back({dx / d, dy / d, dz / d});
        if (d - 2.0 <= 1e-9) loose.push_back({dx / d, dy / d, dz / d});
    }
    out.strict = pourpack::detail::is_supported_3d(strict.data(), static_cast<int>(strict.size()), 1e-10);
    out.validate = pourpack::detail::is_supported_3d(loose.data(), static_cast<int>(loose.size()), 0.5e-10);
    return out;
}

}  // namespace

TEST(SphereEngine, PocketOfFourMissedByAboutTheToleranceIsARestNotACycle) {
    // Regression (a crystalline pile over a square raft, tests/test_tall_columns.cpp):
    // four spheres in a square, two opposite ones (13, 11) and (15, 13) moved
    // outwards along their diagonal by d17 and d21 (each a gap of about d at
    // the pocket's centre (14, 12, 1 + sqrt 2)). A sphere rolls in on the
    // circle of (13, 11) and (15, 11) and meets (13, 13) at A, just short of
    // the top of the circle of the diagonal pair (15, 11), (13, 13): a balance
    // by the tolerance (|v| ~ d < 1e-10), whose only free direction (free by
    // the tolerance) climbs over that top and down into (15, 13) at B, where
    // (13, 11) is left by d17 + d21 > 1e-10: the mirror image of A. Before
    // the fix it rolled A -> B -> A ... to the guard of 100000 segments
    // (locked); a circle roll that at once entered a contact it was touching
    // locked at once. Now it rests in the pocket (where all four are within
    // 1e-10, when they can be), or held where it came to (exactly held: all
    // forces positive, its fourth within validate's 1e-9) when they cannot.
    const double ds[] = {0.0, 3e-11, 7.5e-11, 1.2e-10, 2e-10, 1e-9};
    const double starts[][2] = {{13.7, 11.1}, {14.3, 12.9}, {13.1, 11.7}, {14.9, 12.3}, {13.95, 12.02}, {14.6, 11.4}};
    for (const double d17 : ds)
        for (const double d21 : ds)
            for (const auto& st : starts) {
                Scene s(16, 16, 1);
                const double c[4][3] = {{13 - d17, 11 - d17, 1}, {15, 11, 1}, {13, 13, 1}, {15 + d21, 13 + d21, 1}};
                for (const auto& q : c) s.put(q[0], q[1], q[2], 1);
                const SpherePlacement p = s.drop(1.0, st[0], st[1]);
                const PocketRest rest = pocket_rest(p, c, 4);
                SCOPED_TRACE(testing::Message() << "d17 " << d17 << " d21 " << d21 << " start " << st[0] << ","
                                                << st[1]);
                EXPECT_FALSE(p.locked);
                EXPECT_LE(p.events, 6u);
                EXPECT_LE(rest.overlap, 1e-12);
                EXPECT_NEAR(p.x, 14.0, 1e-8);
                EXPECT_NEAR(p.y, 12.0, 1e-8);
                EXPECT_NEAR(p.z, 1.0 + std::sqrt(2.0), 1e-8);
                // Held: by validate's rule always, by the engine's own (its
                // contacts within 1e-10) whenever a point within 1e-10 of all
                // four exists (d17 + d21 <= 2e-10) or the fourth is far.
                EXPECT_TRUE(rest.validate || d17 + d21 > 5e-10);
                if (d17 + d21 < 1.9e-10 || d17 + d21 > 5e-10) {
                    EXPECT_TRUE(rest.strict);
                }
            }
}

TEST(SphereEngine, PocketOfFourFromTheCrystallinePileRestsInFourSegments) {
    // The four spheres around the drop that locked in the pour over a square
    // raft (TallColumns, drop 1468), as they were placed there: the pocket's
    // fourth sphere is missed by 1.5e-10 at the three-contact points. Fall,
    // meridian, circle into a balance at A, then the roll-off stops where
    // the gaps of the two side spheres are equal (7.5e-11): a rest on four.
    Scene s(16, 16, 1);
    const double c[4][3] = {{15, 13.000000000057046, 37.769552621749355},
                            {14.999999999948477, 11.000000000057046, 37.76955262186673},
                            {12.999999999976296, 13.000000000028228, 37.76955262175143},
                            {12.999999999948477, 11.000000000015055, 37.769552621762635}};
    for (const auto& q : c) s.put(q[0], q[1], q[2], 1);
    const SpherePlacement p = s.drop(1.0, 13.667527686404688, 11.054064910583243);
    const PocketRest rest = pocket_rest(p, c, 4);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(p.events, 4u);
    EXPECT_EQ(p.balances, 1u);
    EXPECT_TRUE(rest.strict);
    EXPECT_LE(rest.overlap, 1e-12);
    EXPECT_NEAR(p.x, 14.0, 1e-9);
    EXPECT_NEAR(p.y, 12.0, 1e-9);
}

// ---- an independent checker of the invariants (SPEC section 5 in 3D) ---------------------

namespace {

using V = std::array<double, 3>;

double vdot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Solves the 3x3 system [a b c] x = up by Cramer's rule; false if singular.
bool solve3(const V& a, const V& b, const V& c, V& x) {
    auto det3 = [](const V& p, const V& q, const V& r) {
        return p[0] * (q[1] * r[2] - q[2] * r[1]) - q[0] * (p[1] * r[2] - p[2] * r[1]) +
               r[0] * (p[1] * q[2] - p[2] * q[1]);
    };
    const double d = det3(a, b, c);
    if (std::abs(d) < 1e-12) return false;
    const V up{0, 0, 1};
    x = {det3(up, b, c) / d, det3(a, up, c) / d, det3(a, b, up) / d};
    return true;
}

/// Whether up = sum lambda_k n_k with lambda_k >= -tol for some subset of at
/// most three of the normals (non-negative forces hold the sphere).
bool held_by(const std::vector<V>& n, double tol) {
    const V up{0, 0, 1};
    const std::size_t m = n.size();
    for (std::size_t i = 0; i < m; ++i)
        if (std::abs(n[i][0]) < tol && std::abs(n[i][1]) < tol && n[i][2] > 0) return true;
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j) {
            // Least squares in the plane of n_i, n_j, then the residual.
            const double c = vdot(n[i], n[j]), det = 1 - c * c;
            if (det < 1e-12) continue;
            const double a = (n[i][2] - c * n[j][2]) / det, b = (n[j][2] - c * n[i][2]) / det;
            if (a < -tol || b < -tol) continue;
            double res = 0;
            for (int k = 0; k < 3; ++k) res += std::pow(up[k] - a * n[i][k] - b * n[j][k], 2);
            if (std::sqrt(res) < tol) return true;
        }
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j)
            for (std::size_t k = j + 1; k < m; ++k) {
                V x;
                if (solve3(n[i], n[j], n[k], x) && x[0] >= -tol && x[1] >= -tol && x[2] >= -tol) return true;
            }
    return false;
}

struct CheckResult {
    std::size_t outside = 0, overlaps = 0, unsupported = 0;
    std::size_t not_strict = 0;  // held, but not strictly by is_supported_3d (what validate will call)
    double worst_overlap = 0;
};

/// Brute force, O(n^2), sharing no code with the engine. Periodic: centres
/// in [0, L) x [0, W), no side walls, displacements by the minimum image.
CheckResult check_packing(const SpherePour& p, double L, double W, double neck, double rmax, bool periodic = false) {
    CheckResult out;
    const double tol = 1e-9 * rmax;
    const std::size_t n = p.x.size();
    auto rho = [&](std::size_t i) { return neck > 0 ? std::sqrt(p.r[i] * p.r[i] - neck * neck) : p.r[i]; };
    auto image = [&](double d, double period) { return periodic ? d - period * std::nearbyint(d / period) : d; };
    for (std::size_t i = 0; i < n; ++i) {
        const double r = p.r[i];
        if (periodic) {
            if (!(p.x[i] >= 0 && p.x[i] < L && p.y[i] >= 0 && p.y[i] < W) || p.z[i] < r - tol) ++out.outside;
        } else if (p.x[i] < r - tol || p.x[i] > L - r + tol || p.y[i] < r - tol || p.y[i] > W - r + tol ||
                   p.z[i] < r - tol) {
            ++out.outside;
        }
        std::vector<V> normals;
        if (!periodic) {
            if (p.x[i] - r <= tol) normals.push_back({1, 0, 0});
            if (L - r - p.x[i] <= tol) normals.push_back({-1, 0, 0});
            if (p.y[i] - r <= tol) normals.push_back({0, 1, 0});
            if (W - r - p.y[i] <= tol) normals.push_back({0, -1, 0});
        }
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i) continue;
            const V d{image(p.x[i] - p.x[j], L), image(p.y[i] - p.y[j], W), p.z[i] - p.z[j]};
            const double dd = std::sqrt(vdot(d, d));
            const double contact = rho(i) + rho(j);
            if (j > i && dd < contact - tol) {
                ++out.overlaps;
                out.worst_overlap = std::max(out.worst_overlap, contact - dd);
            }
            if (j < i && dd <= contact + tol) normals.push_back({d[0] / dd, d[1] / dd, d[2] / dd});
        }
        const bool floor = p.z[i] - r <= tol;
        if (!floor && !held_by(normals, 1e-9)) ++out.unsupported;
        if (!floor) {
            std::vector<pourpack::detail::Vec3> n3;
            for (const V& v : normals) n3.push_back({v[0], v[1], v[2]});
            if (!pourpack::detail::is_supported_3d(n3.data(), static_cast<int>(n3.size()), 0.5e-10)) ++out.not_strict;
        }
    }
    return out;
}

SpherePour pour(double L, double W, std::uint64_t count, RadiusDistribution radii, std::uint64_t seed,
                double neck = 0.0) {
    DepositionOptions o;
    o.box = box3(L, W);
    o.radii = std::move(radii);
    o.count = count;
    o.seed = seed;
    o.neck = neck;
    return pourpack::detail::pour_spheres(o);
}

void expect_valid(const SpherePour& p, double L, double W, double rmax, const char* what, std::uint64_t seed,
                  double neck = 0.0, bool periodic = false) {
    const CheckResult c = check_packing(p, L, W, neck, rmax, periodic);
    EXPECT_EQ(c.outside, 0u) << what << " seed " << seed;
    EXPECT_EQ(c.overlaps, 0u) << what << " seed " << seed << " worst " << c.worst_overlap;
    EXPECT_EQ(c.unsupported, 0u) << what << " seed " << seed;
    EXPECT_EQ(c.not_strict, 0u) << what << " seed " << seed;
    EXPECT_EQ(p.locked, 0u) << what << " seed " << seed;
}

}  // namespace

TEST(SphereEngineChecker, MonodisperseInATenByTenBase) {
    std::uint64_t balances = 0, events = 0, n = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const std::uint64_t count = 200 + 90 * seed;  // 290 ... 2000
        const SpherePour p = pour(10, 10, count, RadiusDistribution::mono(1.0), seed);
        ASSERT_EQ(p.x.size(), count);
        expect_valid(p, 10, 10, 1.0, "mono", seed);
        balances += p.balances;
        events += p.events;
        n += count;
    }
    std::printf("mono 10x10: %llu spheres, %.2f segments per sphere, %llu balances rolled off\n",
                static_cast<unsigned long long>(n), static_cast<double>(events) / static_cast<double>(n),
                static_cast<unsigned long long>(balances));
}

TEST(SphereEngineChecker, UniformRadiiOnHalfToOne) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const std::uint64_t count = 300 + 100 * seed;
        const SpherePour p = pour(10, 10, count, RadiusDistribution::uniform(0.5, 1.0), seed);
        expect_valid(p, 10, 10, 1.0, "uniform", seed);
    }
}

TEST(SphereEngineChecker, BidisperseTwoToOneSeventyPercentSmall) {
    std::uint64_t balances = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const std::uint64_t count = 300 + 100 * seed;
        const SpherePour p = pour(10, 10, count, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), seed);
        expect_valid(p, 10, 10, 1.0, "bidisperse", seed);
        balances += p.balances;
    }
    std::printf("bidisperse 2:1: %llu balances rolled off\n", static_cast<unsigned long long>(balances));
}

TEST(SphereEngineChecker, WideRadiusRatios) {
    // Ratios beyond 1 + sqrt 2, where a large sphere rolling on a small one
    // tucked against a large one meets the concave case of the circle.
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const SpherePour a = pour(10, 10, 1500, RadiusDistribution::uniform(0.2, 1.0), seed);
        expect_valid(a, 10, 10, 1.0, "uniform 0.2..1", seed);
        const SpherePour b = pour(10, 10, 1500, RadiusDistribution::mixture({0.25, 1.0}, {0.8, 0.2}), seed);
        expect_valid(b, 10, 10, 1.0, "4:1", seed);
    }
}

TEST(SphereEngineChecker, WithANeck) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const SpherePour p = pour(10, 10, 800, RadiusDistribution::uniform(0.5, 1.0), seed, 0.2);
        expect_valid(p, 10, 10, 1.0, "neck", seed, 0.2);
    }
}

TEST(SphereEngineChecker, BoxOnlySlightlyWiderThanTwoRadii) {
    for (double w : {2.0 + 1e-9, 2.001, 2.1, 2.5, 3.0, 3.9}) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const SpherePour p = pour(w, w, 120, RadiusDistribution::mono(1.0), seed);
            expect_valid(p, w, w, 1.0, "narrow", seed);
            for (std::size_t i = 1; i < p.z.size() && w < 2.5; ++i) EXPECT_GT(p.z[i], p.z[i - 1]) << w;
        }
    }
    // Narrow in one direction only: nearly planar.
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const SpherePour p = pour(12, 2.05, 400, RadiusDistribution::uniform(0.9, 1.0), seed);
        expect_valid(p, 12, 2.05, 1.0, "thin slab", seed);
    }
}

TEST(SphereEngineChecker, WithALid) {
    DepositionOptions o;
    o.box = box3(8, 8, 12);
    o.radii = RadiusDistribution::uniform(0.5, 1.0);
    o.max_failures = 200;
    const SpherePour p = pourpack::detail::pour_spheres(o);
    expect_valid(p, 8, 8, 1.0, "lid", 1);
    for (std::size_t i = 0; i < p.z.size(); ++i) EXPECT_LE(p.z[i] + p.r[i], 12.0);
    EXPECT_GT(p.x.size(), 100u);
}

TEST(SphereEngineChecker, BalanceOnTwoSupportsInAVerticalPlaneRollsOnTheirCircle) {
    // Regression: a small sphere rolling down a support's meridian meets,
    // just above that support's equator, a sphere nearly dead-centre under it
    // (|h| ~ 1e-4 .. 1e-5, normals in one vertical plane): an exact balance
    // on two positive forces. The free arc around the plane's normal is
    // widened by tol / |h|, the drawn direction missed the tangency of the
    // first support by more than 1e-7, and the sphere was left "locked" on
    // an unstable rest. It rolls on the circle of the two instead. These are
    // the runs of a sweep (200 seeds per distribution) that locked before.
    struct Case {
        double L, W;
        std::uint64_t count;
        RadiusDistribution radii;
        std::uint64_t seed;
    };
    const Case cases[] = {
        {10, 8, 1200, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 177},
        {10, 8, 1200, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 2},
        {10, 10, 2000, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 176},
        {10, 10, 2000, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 186},  // against a side wall
        {10, 10, 2000, RadiusDistribution::mixture({0.25, 1.0}, {0.8, 0.2}), 101},
        {10, 10, 2000, RadiusDistribution::mixture({0.25, 1.0}, {0.8, 0.2}), 168},
    };
    for (const Case& c : cases) {
        DepositionOptions o;
        o.box = Container{c.L, kOpen, c.W, 3};  // width, height (open), depth, dimension
        o.radii = c.radii;
        o.count = c.count;
        o.seed = c.seed;
        const SpherePour p = pourpack::detail::pour_spheres(o);
        ASSERT_EQ(p.x.size(), c.count);
        EXPECT_GT(p.balances, 0u) << c.seed;
        expect_valid(p, c.L, c.W, 1.0, "balance in a vertical plane", c.seed);
    }
}

// ---- the bulk of the monodisperse pile -------------------------------------------------

TEST(SphereEngineScience, BulkPackingFractionAndCoordination) {
    const double L = 20, W = 20, zone = 4;
    const SpherePour p = pour(L, W, 3000, RadiusDistribution::mono(1.0), 2024);
    expect_valid(p, L, W, 1.0, "bulk", 2024);
    const std::size_t n = p.x.size();
    // The top surface: the lowest of the highest sphere tops over 2 x 2 columns.
    double top = kOpen;
    for (int cx = 0; cx < 10; ++cx)
        for (int cy = 0; cy < 10; ++cy) {
            double h = 0;
            for (std::size_t i = 0; i < n; ++i)
                if (static_cast<int>(p.x[i] / 2) == cx && static_cast<int>(p.y[i] / 2) == cy)
                    h = std::max(h, p.z[i] + p.r[i]);
            top = std::min(top, h);
        }
    const double z0 = zone, z1 = top - zone;
    ASSERT_GT(z1 - z0, 20.0);
    // Cells of side 2 for the point and contact searches (flat lists).
    const int nx = 10, ny = 10, nz = static_cast<int>(top / 2) + 2;
    std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nx * ny * nz));
    auto cell_of = [&](double v, int n) { return std::clamp(static_cast<int>(v / 2), 0, n - 1); };
    for (std::size_t i = 0; i < n; ++i)
        cells[static_cast<std::size_t>((cell_of(p.z[i], nz) * ny + cell_of(p.y[i], ny)) * nx + cell_of(p.x[i], nx))]
            .push_back(i);
    auto near = [&](double x, double y, double z, auto&& f) {
        const int a = cell_of(x, nx), b = cell_of(y, ny), c = cell_of(z, nz);
        for (int k = std::max(0, c - 1); k <= std::min(nz - 1, c + 1); ++k)
            for (int j = std::max(0, b - 1); j <= std::min(ny - 1, b + 1); ++j)
                for (int i = std::max(0, a - 1); i <= std::min(nx - 1, a + 1); ++i)
                    for (std::size_t q : cells[static_cast<std::size_t>((k * ny + j) * nx + i)]) f(q);
    };
    // Packing fraction of the window by points on a lattice of spacing 1/8.
    const double h = 0.125;
    std::size_t in = 0, total = 0;
    for (double x = zone + h / 2; x < L - zone; x += h)
        for (double y = zone + h / 2; y < W - zone; y += h)
            for (double z = z0 + h / 2; z < z1; z += h) {
                ++total;
                bool inside = false;
                near(x, y, z, [&](std::size_t q) {
                    const double dx = x - p.x[q], dy = y - p.y[q], dz = z - p.z[q];
                    inside = inside || dx * dx + dy * dy + dz * dz < p.r[q] * p.r[q];
                });
                in += inside ? 1 : 0;
            }
    const double eta = static_cast<double>(in) / static_cast<double>(total);
    // Coordination of the spheres centred in the window (contacts within 1e-6 R).
    std::size_t counted = 0, contacts = 0;
    int lo = 100, hi = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (p.x[i] < zone || p.x[i] > L - zone || p.y[i] < zone || p.y[i] > W - zone || p.z[i] < z0 || p.z[i] > z1)
            continue;
        int zi = 0;
        near(p.x[i], p.y[i], p.z[i], [&](std::size_t q) {
            if (q == i) return;
            const double d = dist3(p.x[i], p.y[i], p.z[i], p.x[q], p.y[q], p.z[q]);
            zi += d <= p.r[i] + p.r[q] + 1e-6 ? 1 : 0;
        });
        ++counted;
        contacts += static_cast<std::size_t>(zi);
        lo = std::min(lo, zi);
        hi = std::max(hi, zi);
    }
    const double mean_z = static_cast<double>(contacts) / static_cast<double>(counted);
    std::printf("bulk of 3000 spheres R=1 in 20x20 (window 4..16 x 4..16 x %.2f..%.2f): eta %.4f, "
                "mean coordination %.3f over %zu spheres (range %d..%d), %llu balances\n",
                z0, z1, eta, mean_z, counted, lo, hi, static_cast<unsigned long long>(p.balances));
    RecordProperty("bulk_eta", std::to_string(eta));
    RecordProperty("bulk_coordination", std::to_string(mean_z));
    EXPECT_GT(eta, 0.54);
    EXPECT_LT(eta, 0.62);
    EXPECT_GT(mean_z, 5.7);
    EXPECT_LT(mean_z, 6.3);
}

// ---- periodic side boundaries (SPEC section 7) ----------------------------------------

TEST(SpherePeriodic, DropNextToTheSeamRollsOffASphereAcrossIt) {
    // L = W = 10. A floor sphere at x = L - 0.9; one dropped at x0 = 0.1 is
    // 1.0 away from it through the boundary (10 away directly): it lands on
    // it at height 1 + sqrt 3, rolls away from it (+x) and reaches the floor
    // where the image distance is 2R: x = L - 0.9 + 2 - L = 1.1.
    const double L = 10, W = 10;
    {
        Scene s(periodic3(L, W), 1);
        s.put(L - 0.9, 5, 1, 1);
        const SpherePlacement p = s.drop(1.0, 0.1, 5.0);
        EXPECT_NEAR(p.x, 1.1, 1e-12);
        EXPECT_NEAR(p.y, 5.0, 1e-12);
        EXPECT_DOUBLE_EQ(p.z, 1.0);
        EXPECT_EQ(p.events, 2u);  // the fall onto it, the roll down to the floor
        EXPECT_FALSE(p.locked);
        EXPECT_NEAR(p.x + L - (L - 0.9), 2.0, 1e-12);  // image distance 2R
    }
    {
        // The mirror image: support at x = 0.4, dropped at L - 0.6, rolls to -x.
        Scene s(periodic3(L, W), 1);
        s.put(0.4, 5, 1, 1);
        const SpherePlacement p = s.drop(1.0, L - 0.6, 5.0);
        EXPECT_NEAR(p.x, L - 1.6, 1e-12);
        EXPECT_NEAR(p.y, 5.0, 1e-12);
        EXPECT_DOUBLE_EQ(p.z, 1.0);
    }
    {
        // Along y, with W != L: support at y = W - 0.5, dropped at y0 = 0.3
        // (0.8 away through the seam), ends at y = W - 0.5 + 2 - W = 1.5.
        Scene s(periodic3(L, 7.5), 1);
        s.put(5, 7.5 - 0.5, 1, 1);
        const SpherePlacement p = s.drop(1.0, 5.0, 0.3);
        EXPECT_NEAR(p.x, 5.0, 1e-12);
        EXPECT_NEAR(p.y, 1.5, 1e-12);
        EXPECT_DOUBLE_EQ(p.z, 1.0);
    }
    {
        // The same scene with walls: the support is out of reach; the
        // dropped sphere (at x0 = 1.1, its lowest start) falls to the floor.
        Scene s(L, W, 1);
        s.put(L - 0.9, 5, 1, 1);
        const SpherePlacement p = s.drop(1.0, 1.1, 5.0);
        EXPECT_EQ(p.x, 1.1);
        EXPECT_EQ(p.events, 1u);
    }
}

TEST(SpherePeriodic, RestsInAPocketOfThreeAcrossTheCorner) {
    // The tetrahedral pocket of RestsOnThreeTouchingSpheresAtTheirCentroid,
    // centred on the corner (0, 0): its three spheres sit in three different
    // quarters of the base. Dropped near the corner (on both sides of the
    // seams) it rolls into the pocket and rests at (0, 0) mod (L, W).
    const double L = 9, W = 8, zp = 1.0 + 2.0 * std::sqrt(2.0 / 3.0);
    const double starts[][2] = {{0.05, W - 0.03}, {L - 0.2, 0.1}, {0.3, 0.2}, {L - 0.1, W - 0.25}};
    for (const auto& st : starts) {
        Scene s(periodic3(L, W), 1);
        s.put(L - 1, W - kS3 / 3, 1, 1);
        s.put(1, W - kS3 / 3, 1, 1);
        s.put(0, 2 * kS3 / 3, 1, 1);
        const SpherePlacement p = s.drop(1.0, st[0], st[1]);
        EXPECT_GE(p.x, 0.0);
        EXPECT_LT(p.x, L);
        EXPECT_GE(p.y, 0.0);
        EXPECT_LT(p.y, W);
        EXPECT_NEAR(std::min(p.x, L - p.x), 0.0, 1e-10) << st[0] << "," << st[1];
        EXPECT_NEAR(std::min(p.y, W - p.y), 0.0, 1e-10) << st[0] << "," << st[1];
        EXPECT_NEAR(p.z, zp, 1e-10);
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.balances, 0u);
    }
}

TEST(SpherePeriodic, RollsDownAGrooveThatStraddlesTheSeam) {
    // Two floor spheres touching through x = 0 (at L - 1 and 1): dropped on
    // the first, the sphere rolls into their groove (the plane x = 0) and
    // down it to the floor at y = 5 + sqrt 3.
    const double L = 10;
    Scene s(periodic3(L, L), 1);
    s.put(L - 1, 5, 1, 1);
    s.put(1, 5, 1, 1);
    const SpherePlacement p = s.drop(1.0, L - 0.7, 5.4);
    EXPECT_NEAR(std::min(p.x, L - p.x), 0.0, 1e-12);
    EXPECT_LT(p.x, L);
    EXPECT_NEAR(p.y, 5.0 + kS3, 1e-12);
    EXPECT_DOUBLE_EQ(p.z, 1.0);
    EXPECT_EQ(p.events, 3u);
    EXPECT_FALSE(p.locked);
}

TEST(SpherePeriodic, SceneAwayFromTheSeamsMatchesTheWalledBox) {
    // The 2:1 coincidence of TwoToOneCoincidenceRollsOffTheSmallSphereTop,
    // far from every seam and wall: the periodic box gives the same rest,
    // bit for bit, with the same coins; and shifted across the corner by
    // (-10, -10) it gives the same rest shifted (to rounding).
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
        Scene w(24, 20, 2), q(periodic3(24, 20), 2), t(periodic3(24, 20), 2);
        w.coins = q.coins = t.coins = SplitMix64(seed);
        for (Scene* s : {&w, &q}) {
            s->put(10, 8, 2, 2);
            s->put(10, 12, 2, 2);
            s->put(12, 10, 1, 1);
        }
        t.put(24, 18, 2, 2);
        t.put(0, 2, 2, 2);
        t.put(2, 0, 1, 1);
        const SpherePlacement a = w.drop(1.0, 10.3, 10.0), b = q.drop(1.0, 10.3, 10.0), c = t.drop(1.0, 0.3, 0.0);
        EXPECT_EQ(a.balances, 1u);
        EXPECT_EQ(b.balances, 1u);
        EXPECT_EQ(c.balances, 1u);
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.z, b.z);
        EXPECT_NEAR(c.x, a.x - 10.0, 1e-9);
        EXPECT_NEAR(c.y < 10 ? c.y : c.y - 20.0, a.y - 10.0, 1e-9);
        EXPECT_NEAR(c.z, a.z, 1e-9);
    }
}

TEST(SpherePeriodic, StartsAreUniformOnTheWholeBase) {
    DepositionOptions o;
    o.box = periodic3(10, 6);
    o.radii = RadiusDistribution::mono(1.0);
    o.seed = 7;
    int below_r = 0, beyond = 0;
    for (std::uint64_t k = 0; k < 2000; ++k) {
        const auto d = pourpack::detail::draw_sphere_attempt(o, k);
        ASSERT_GE(d.x0, 0.0);
        ASSERT_LT(d.x0, 10.0);
        ASSERT_GE(d.y0, 0.0);
        ASSERT_LT(d.y0, 6.0);
        below_r += d.x0 < 1.0 ? 1 : 0;
        beyond += d.y0 > 5.0 ? 1 : 0;
    }
    EXPECT_GT(below_r, 120);  // 10 % of the starts expected in [0, R)
    EXPECT_GT(beyond, 250);   // 1/6 in (W - R, W)
    // The walled box keeps its draws: x0 = R + (L - 2R) u, y0 = R + (W - 2R) u.
    o.box.periodic = false;
    for (std::uint64_t k = 0; k < 50; ++k) {
        const auto d = pourpack::detail::draw_sphere_attempt(o, k);
        SplitMix64 g(pourpack::derive_seed(o.seed, k));
        const double r = o.radii.sample(g.uniform());
        EXPECT_EQ(d.x0, r + (10.0 - 2.0 * r) * g.uniform());
        EXPECT_EQ(d.y0, r + (6.0 - 2.0 * r) * g.uniform());
    }
}

TEST(SpherePeriodic, NeedsABaseWiderThanFourRmax) {
    DepositionOptions o;
    o.box = periodic3(4.0, 10.0);
    o.radii = RadiusDistribution::mono(1.0);
    o.count = 10;
    EXPECT_THROW(pourpack::detail::pour_spheres(o), pourpack::InputError);
    o.box = periodic3(10.0, 3.9);
    EXPECT_THROW(pourpack::detail::pour_spheres(o), pourpack::InputError);
    o.box = periodic3(4.01, 4.01);
    EXPECT_EQ(pourpack::detail::pour_spheres(o).x.size(), 10u);
}

namespace {

SpherePour pour_periodic(double L, double W, std::uint64_t count, RadiusDistribution radii, std::uint64_t seed,
                         double neck = 0.0, double H = kOpen) {
    DepositionOptions o;
    o.box = periodic3(L, W, H);
    o.radii = std::move(radii);
    o.count = count;
    o.seed = seed;
    o.neck = neck;
    o.max_failures = 200;
    return pourpack::detail::pour_spheres(o);
}

/// Spheres whose minimum-image neighbourhood crosses a seam: their count
/// shows that the checker saw the wrap at work.
std::size_t across_seams(const SpherePour& p, double L, double W) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i)
        n += (p.x[i] < p.r[i] || p.x[i] > L - p.r[i] || p.y[i] < p.r[i] || p.y[i] > W - p.r[i]) ? 1 : 0;
    return n;
}

}  // namespace

TEST(SpherePeriodicChecker, InvariantsOverSeedsAndDistributions) {
    std::uint64_t balances = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const SpherePour a = pour_periodic(10, 10, 1500, RadiusDistribution::mono(1.0), seed);
        ASSERT_EQ(a.x.size(), 1500u);
        expect_valid(a, 10, 10, 1.0, "periodic mono", seed, 0.0, true);
        EXPECT_GT(across_seams(a, 10, 10), 200u);
        const SpherePour b = pour_periodic(10, 8, 1500, RadiusDistribution::uniform(0.5, 1.0), seed);
        expect_valid(b, 10, 8, 1.0, "periodic uniform", seed, 0.0, true);
        const SpherePour c = pour_periodic(9, 11, 1500, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), seed);
        expect_valid(c, 9, 11, 1.0, "periodic 2:1", seed, 0.0, true);
        const SpherePour d = pour_periodic(10, 10, 1200, RadiusDistribution::uniform(0.2, 1.0), seed);
        expect_valid(d, 10, 10, 1.0, "periodic 0.2..1", seed, 0.0, true);
        balances += a.balances + c.balances;
    }
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const SpherePour e = pour_periodic(10, 10, 800, RadiusDistribution::uniform(0.5, 1.0), seed, 0.2);
        expect_valid(e, 10, 10, 1.0, "periodic neck", seed, 0.2, true);
        const SpherePour f = pour_periodic(8, 8, 0, RadiusDistribution::uniform(0.5, 1.0), seed, 0.0, 12.0);
        expect_valid(f, 8, 8, 1.0, "periodic lid", seed, 0.0, true);
        EXPECT_GT(f.x.size(), 100u);
        for (std::size_t i = 0; i < f.z.size(); ++i) EXPECT_LE(f.z[i] + f.r[i], 12.0);
    }
    std::printf("periodic: %llu balances rolled off\n", static_cast<unsigned long long>(balances));
}

TEST(SpherePeriodicChecker, BasesBarelyWiderThanFourRmax) {
    // Two grid columns (or one) per axis: a scan's range covers a column
    // through two images, a sphere can meet one partner through both.
    for (double w : {4.0 + 1e-9, 4.01, 4.5, 5.0, 6.3}) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const SpherePour p = pour_periodic(w, w, 300, RadiusDistribution::mono(1.0), seed);
            expect_valid(p, w, w, 1.0, "periodic narrow", seed, 0.0, true);
            const SpherePour q = pour_periodic(w, 11.0, 300, RadiusDistribution::uniform(0.6, 1.0), seed);
            expect_valid(q, w, 11.0, 1.0, "periodic narrow x", seed, 0.0, true);
        }
    }
}

TEST(SpherePeriodicScience, NoWallEffect) {
    // Without walls the bulk fills the base up to its edges: the fraction
    // of sphere volume with centres within 2 R of x = 0 or x = L matches
    // the fraction of the base there (a walled box has a depleted layer).
    const double L = 20;
    auto edge_share = [&](const SpherePour& p) {
        double edge = 0, all = 0;
        for (std::size_t i = 0; i < p.x.size(); ++i) {
            if (p.z[i] < 4 || p.z[i] > 30) continue;
            all += 1;
            edge += (p.x[i] < 2 || p.x[i] > L - 2) ? 1 : 0;
        }
        return edge / all;
    };
    const double periodic = edge_share(pour_periodic(L, L, 4000, RadiusDistribution::mono(1.0), 5));
    const double walled = edge_share(pour(L, L, 4000, RadiusDistribution::mono(1.0), 5));
    std::printf("share of centres within 2R of x = 0, L: periodic %.4f, walled %.4f (base share 0.2)\n", periodic,
                walled);
    EXPECT_NEAR(periodic, 0.2, 0.02);
    EXPECT_LT(walled, 0.19);
}

// ---- non-periodic packings stay bit for bit what they were -------------------------------

namespace {

/// FNV-1a over the %.17g-printed x, y, z, r of every sphere, in order.
std::uint64_t packing_hash(const SpherePour& p) {
    std::uint64_t h = 1469598103934665603ull;
    char line[128];
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        const int n = std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", p.x[i], p.y[i], p.z[i], p.r[i]);
        for (int k = 0; k < n; ++k) h = (h ^ static_cast<unsigned char>(line[k])) * 1099511628211ull;
    }
    return h;
}

SpherePour checksum_case(int which, std::uint64_t seed) {
    DepositionOptions o;
    o.box = box3(10, 10);
    o.count = 2000;
    o.seed = seed;
    switch (which) {
        case 0: o.radii = RadiusDistribution::mono(1.0); break;
        case 1: o.radii = RadiusDistribution::uniform(0.5, 1.0); break;
        case 2: o.radii = RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}); break;
        case 3:
            o.box = box3(8, 8, 12);
            o.count = 0;
            o.max_failures = 200;
            o.radii = RadiusDistribution::uniform(0.5, 1.0);
            break;
        case 4:
            o.radii = RadiusDistribution::uniform(0.5, 1.0);
            o.neck = 0.2;
            break;
        case 5:  // many grid columns, unequal sides
            o.box = box3(60, 45);
            o.count = 8000;
            o.radii = RadiusDistribution::uniform(0.5, 1.0);
            break;
        default:  // the benchmark's base, at 10^5
            o.box = box3(400, 400);
            o.count = 100000;
            o.radii = RadiusDistribution::mono(1.0);
            break;
    }
    return pourpack::detail::pour_spheres(o);
}

}  // namespace

TEST(SphereEngineChecksums, NonPeriodicPackingsAreByteIdentical) {
    // Recorded with the engine before periodic boundaries and the speed work:
    // rows mono, uniform [0.5, 1], 2:1 70 % small, lid 8x8x12, neck 0.2; seeds 1..5.
    // Then 60x45 uniform (8000 spheres) and 400x400 mono (10^5 spheres), seeds 1, 2.
    const std::uint64_t expected[7][5] = {
        {0xf97b281965304e4aull, 0xf254c5a0e32dc905ull, 0xbb9b44e5e416f8adull, 0x4e2d1c9ce726a829ull, 0x85605ba4a3c4c371ull},
        {0xdc919140ffd76dbcull, 0x8ac4f312cee8b770ull, 0xde044c81691239b5ull, 0xb9f55730cfb54509ull, 0x9b1c62a41c9ab741ull},
        {0x44eac159c154a18aull, 0xa8fc9f9e2b8d6641ull, 0x176810243cdd8810ull, 0xd2e04c7398fa540full, 0x382906c5615bb2a3ull},
        {0xa45a4ad00e68c0b6ull, 0x1a7845318c943e20ull, 0xff6747d74b5e3942ull, 0xd04b73acedd41bc8ull, 0xed4575a1835842d9ull},
        {0x19b632a22090c756ull, 0xc6cff0f22297e942ull, 0x6ad9d38b7938d9a3ull, 0x63ca28ab7b54aa47ull, 0xb770058f7ef8ad75ull},
        {0xb0acbfe8d0884fe0ull, 0x9bc5b1b8bd527f74ull, 0, 0, 0},
        {0x975630c5f88b4d9bull, 0x1ea3de6d97744207ull, 0, 0, 0},
    };
    for (int which = 0; which < 7; ++which)
        for (std::uint64_t seed = 1; seed <= (which < 5 ? 5u : 2u); ++seed) {
            const SpherePour p = checksum_case(which, seed);
            const std::uint64_t h = packing_hash(p);
            std::printf("checksum case %d seed %llu: n %zu hash 0x%016llxull\n", which,
                        static_cast<unsigned long long>(seed), p.x.size(), static_cast<unsigned long long>(h));
            EXPECT_EQ(h, expected[which][seed - 1]) << "case " << which << " seed " << seed;
        }
}


TEST(SphereEngineChecksums, PeriodicAndPolydispersePackingsAreByteIdentical) {
    // Recorded with the engine before the grid scan was reworked (issue 11,
    // performance): FNV-1a of the %.17g-printed packing, as above
    // (pourpack_bench_sphere --hash prints the same figure).
    struct Case {
        double base;
        std::uint64_t count, seed;
        bool uniform, periodic;
        std::uint64_t hash;
    };
    const Case cases[] = {
        {400, 100000, 1, true, false, 0x4fb63cddba8f44e0ull},
        {400, 100000, 1, false, true, 0x0ad8f0de8cc4b053ull},
        {400, 100000, 1, true, true, 0x453664a588d3524dull},
        {37, 30000, 3, false, false, 0x3cc62884c49f7137ull},
        {23, 30000, 4, true, false, 0xdad744149ed9fb4aull},
        {29, 30000, 5, true, true, 0x4b3e83271e0964d2ull},
    };
    for (const Case& c : cases) {
        DepositionOptions o;
        o.box = c.periodic ? periodic3(c.base, c.base) : box3(c.base, c.base);
        o.count = c.count;
        o.seed = c.seed;
        o.radii = c.uniform ? RadiusDistribution::uniform(0.5, 1.0) : RadiusDistribution::mono(1.0);
        const SpherePour p = pourpack::detail::pour_spheres(o);
        EXPECT_EQ(packing_hash(p), c.hash) << "base " << c.base << " n " << c.count << " seed " << c.seed
                                           << (c.uniform ? " uniform" : " mono") << (c.periodic ? " periodic" : "");
    }
}
