// The stepped sphere engine (SPEC section 6, --method step in 3D): its cone
// projection, hand-computed resting places (floor, tetrahedral pocket, wall,
// corner, exact balances), and agreement with the exact sphere engine on
// where each new sphere lands, both fed the exact engine's packing so far.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "deposition/sphere_engine.hpp"
#include "deposition/sphere_stepped_engine.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::RadiusDistribution;
using pourpack::SplitMix64;
using pourpack::detail::draw_sphere_attempt;
using pourpack::detail::SphereDraw;
using pourpack::detail::SphereEngine;
using pourpack::detail::SpherePlacement;
using pourpack::detail::SphereSteppedEngine;
using pourpack::detail::step_cone_projection;
using pourpack::detail::StepConeProjection;

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();
constexpr double kTol = 1e-9;

Container box3(double L, double W) { return Container{L, kOpen, W, 3}; }

DepositionOptions mono_options(double r) {
    DepositionOptions o;
    o.radii = RadiusDistribution::mono(r);
    return o;
}

/// An 8 x 8 open box, unit spheres, step 0.01.
struct Scene {
    Container box = box3(8.0, 8.0);
    DepositionOptions options = mono_options(1.0);
    SphereSteppedEngine engine{box, 1.0, options};
    SplitMix64 coins{7};
    SpherePlacement drop(double x, double y) { return engine.drop(1.0, x, y, coins); }
    void put(double x, double y, double z) { engine.insert(x, y, z, 1.0); }
};

double dist3(const SpherePlacement& p, double x, double y, double z) {
    return std::sqrt((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z));
}

}  // namespace

// ---- the cone projection --------------------------------------------------------------

TEST(StepConeProjection, FreeFallMeridianCircleRest) {
    using N = std::array<double, 3>;
    // No contact, or one that gravity leaves: free fall.
    EXPECT_EQ(step_cone_projection(nullptr, 0).size, 0);
    const N side{1.0, 0.0, 0.0};
    const StepConeProjection wall = step_cone_projection(&side, 1);
    EXPECT_EQ(wall.size, 0);
    EXPECT_DOUBLE_EQ(wall.v[2], -1.0);
    // One tilted support: gravity minus its normal component (a meridian).
    const double c = std::cos(0.3), s = std::sin(0.3);
    const N tilted{s, 0.0, c};
    const StepConeProjection one = step_cone_projection(&tilted, 1);
    ASSERT_EQ(one.size, 1);
    EXPECT_NEAR(one.lambda[0], c, 1e-15);
    EXPECT_NEAR(one.v[0], c * s, 1e-15);
    EXPECT_NEAR(one.v[2], -1.0 + c * c, 1e-15);
    // A tetrahedral pocket: three normals 120 degrees apart hold it; two of
    // them leave the direction down their circle, with both forces positive.
    const double up = std::sqrt(2.0 / 3.0), out = std::sqrt(1.0 / 3.0);
    N pocket[3];
    for (int k = 0; k < 3; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 3.0;
        pocket[k] = {out * std::cos(a), out * std::sin(a), up};
    }
    const StepConeProjection three = step_cone_projection(pocket, 3);
    EXPECT_EQ(three.size, 3);
    EXPECT_LT(std::hypot(three.v[0], three.v[1], three.v[2]), 1e-12);
    for (double l : three.lambda) EXPECT_NEAR(l, 1.0 / (3.0 * up), 1e-12);
    const StepConeProjection two = step_cone_projection(pocket, 2);
    EXPECT_EQ(two.size, 2);
    EXPECT_GT(std::hypot(two.v[0], two.v[1], two.v[2]), 0.1);
    for (int k = 0; k < 2; ++k) {
        const auto& n = pocket[k];
        EXPECT_NEAR(n[0] * two.v[0] + n[1] * two.v[1] + n[2] * two.v[2], 0.0, 1e-12);
    }
    // A support and a wall it leans towards: both active (a circle).
    const N lean[2] = {{-0.25, 0.0, std::sqrt(1.0 - 0.0625)}, {1.0, 0.0, 0.0}};
    const StepConeProjection circle = step_cone_projection(lean, 2);
    EXPECT_EQ(circle.size, 2);
    EXPECT_LT(std::hypot(circle.v[0], circle.v[1], circle.v[2]), 1e-12);  // the circle's top: a balance
}

// ---- hand-computed resting places ------------------------------------------------------

TEST(SphereStepped, FallsToTheFloor) {
    Scene s;
    const SpherePlacement p = s.drop(3.3, 4.7);
    EXPECT_EQ(p.x, 3.3);
    EXPECT_EQ(p.y, 4.7);
    EXPECT_EQ(p.z, 1.0);
    EXPECT_FALSE(p.locked);
    EXPECT_EQ(s.engine.step(), 0.01);
}

TEST(SphereStepped, RestsInATetrahedralPocket) {
    // Three touching unit spheres on the floor; a fourth on them has its
    // centre 2 sqrt(2/3) above theirs, over their centroid.
    const double cx = 4.0, cy = 3.0 + 1.0 / std::sqrt(3.0);
    const double z = 1.0 + 2.0 * std::sqrt(2.0 / 3.0);
    // Dead centre, and from points inside the triangle that first roll on
    // one sphere, then on two.
    for (const auto& [x0, y0] : {std::pair{cx, cy}, {4.3, 3.2}, {3.8, 3.9}, {4.05, 4.4}, {3.2, 3.1}}) {
        Scene s;
        s.put(3.0, 3.0, 1.0);
        s.put(5.0, 3.0, 1.0);
        s.put(4.0, 3.0 + std::sqrt(3.0), 1.0);
        const SpherePlacement p = s.drop(x0, y0);
        EXPECT_LT(dist3(p, cx, cy, z), kTol) << x0 << ", " << y0 << ": " << p.x << " " << p.y << " " << p.z;
        EXPECT_FALSE(p.locked);
        EXPECT_EQ(p.balances, 0u);
    }
}

TEST(SphereStepped, RollsToTheWallAndDownItToTheFloor) {
    // Support at (1.5, 4, 1). The sphere meets the wall x = 0 (centre x = 1),
    // rolls down the circle x = 1, (y - 4)^2 + (z - 1)^2 = 4 - 0.25, and
    // reaches the floor exactly where it leaves the support (its equator).
    Scene s;
    s.put(1.5, 4.0, 1.0);
    const SpherePlacement p = s.drop(1.2, 4.3);
    EXPECT_LT(dist3(p, 1.0, 4.0 + std::sqrt(3.75), 1.0), kTol) << p.x << " " << p.y << " " << p.z;
    EXPECT_EQ(p.events, 3u);  // fall, meridian, circle (the floor is met as the support is left)
    // Mirror images at the other walls.
    Scene t;
    t.put(6.5, 4.0, 1.0);
    t.put(4.0, 1.5, 1.0);
    const SpherePlacement q = t.drop(6.8, 3.7);
    EXPECT_LT(dist3(q, 7.0, 4.0 - std::sqrt(3.75), 1.0), kTol) << q.x << " " << q.y << " " << q.z;
    const SpherePlacement f = t.drop(4.3, 1.2);
    EXPECT_LT(dist3(f, 4.0 + std::sqrt(3.75), 1.0, 1.0), kTol) << f.x << " " << f.y << " " << f.z;
}

TEST(SphereStepped, RestsInACornerOnASupport) {
    // Support at (1.5, 1.5, 1): the sphere rolls to the wall x = 0, along it
    // to the wall y = 0 and rests on the two walls and the support.
    Scene s;
    s.put(1.5, 1.5, 1.0);
    const SpherePlacement p = s.drop(1.2, 1.3);
    EXPECT_LT(dist3(p, 1.0, 1.0, 1.0 + std::sqrt(3.5)), kTol) << p.x << " " << p.y << " " << p.z;
    EXPECT_FALSE(p.locked);
    // The opposite corner.
    Scene t;
    t.put(6.5, 6.5, 1.0);
    const SpherePlacement q = t.drop(6.7, 6.9);
    EXPECT_LT(dist3(q, 7.0, 7.0, 1.0 + std::sqrt(3.5)), kTol) << q.x << " " << q.y << " " << q.z;
}

TEST(SphereStepped, RollsOffAnExactBalance) {
    // Dead centre on one floor sphere: it rolls off in a drawn direction,
    // detaches at the equator and lands on the floor beside the support
    // (distance 2 up to the step's overshoot past the equator, ~ds^2 / D).
    double first_angle = 0.0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        Scene s;
        s.coins = SplitMix64(seed);
        s.put(4.0, 4.0, 1.0);
        const SpherePlacement p = s.drop(4.0, 4.0);
        EXPECT_EQ(p.balances, 1u);
        EXPECT_NEAR(p.z, 1.0, 1e-12);
        EXPECT_NEAR(std::hypot(p.x - 4.0, p.y - 4.0), 2.0, 1e-4);
        const double angle = std::atan2(p.y - 4.0, p.x - 4.0);
        if (seed == 1u) first_angle = angle;
        else EXPECT_NE(angle, first_angle);  // the direction comes from the coins
    }
    // On top of a circle of a support and a wall: it rolls down either way,
    // to y = 4 +- sqrt(3.75), along the wall.
    Scene w;
    w.put(1.5, 4.0, 1.0);
    const SpherePlacement q = w.drop(1.2, 4.0);
    EXPECT_EQ(q.balances, 1u);
    EXPECT_NEAR(q.x, 1.0, kTol);
    EXPECT_NEAR(std::abs(q.y - 4.0), std::sqrt(3.75), kTol);
    EXPECT_NEAR(q.z, 1.0, kTol);
}

TEST(SphereStepped, DropDoesNotChangeTheEngineAndChecksItsOptions) {
    Scene s;
    s.put(4.0, 4.0, 1.0);
    const SpherePlacement a = s.drop(4.4, 4.1);
    const SpherePlacement b = s.drop(4.4, 4.1);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(s.engine.size(), 1u);

    DepositionOptions o = mono_options(1.0);
    o.dy = 0.003;
    EXPECT_EQ(SphereSteppedEngine(box3(8, 8), 1.0, o).step(), 0.003);
    EXPECT_THROW(SphereSteppedEngine(box3(8, 8), 0.0, o), std::invalid_argument);
    Container periodic = box3(8, 8);
    periodic.periodic = true;
    EXPECT_THROW(SphereSteppedEngine(periodic, 1.0, o), std::invalid_argument);
    o.neck = 0.1;
    EXPECT_THROW(SphereSteppedEngine(box3(8, 8), 1.0, o), std::invalid_argument);
}

// ---- against the exact engine -----------------------------------------------------------

// For each attempt k both engines drop the same sphere (draw_sphere_attempt)
// onto the same packing, the exact engine's so far; the landing points must
// agree within 10 steps. A drop where either engine rolled off an exact
// balance may disagree (the roll-off direction is drawn differently by
// design), but only a few may.
TEST(SphereStepped, AgreesWithTheExactEngine) {
    constexpr int kSpheres = 100;
    constexpr double kMaxSteps = 10.0;
    // Stepping errors are of second order (releases noticed late), so nearly
    // every drop agrees far better than the 10 steps allowed to the worst.
    constexpr double kCloseSteps = 0.05;
    struct Case {
        const char* name;
        RadiusDistribution radii;
    };
    const Case cases[] = {{"mono 1", RadiusDistribution::mono(1.0)},
                          {"uniform 0.5:1", RadiusDistribution::uniform(0.5, 1.0)}};
    double worst = 0.0;
    int drops = 0, balances = 0, excused = 0, close = 0;
    for (const Case& c : cases) {
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            DepositionOptions o;
            o.box = box3(8.0, 8.0);
            o.radii = c.radii;
            o.seed = seed;
            const double rmax = o.radii.rmax();
            SphereEngine exact(o.box, rmax, o);
            SphereSteppedEngine stepped(o.box, rmax, o);
            const double ds = stepped.step();
            double worst_here = 0.0;
            for (int k = 0; k < kSpheres; ++k) {
                const SphereDraw d = draw_sphere_attempt(o, static_cast<std::uint64_t>(k));
                SplitMix64 c1 = d.stream, c2 = d.stream;
                const SpherePlacement pe = exact.drop(d.radius, d.x0, d.y0, c1);
                const SpherePlacement ps = stepped.drop(d.radius, d.x0, d.y0, c2);
                ++drops;
                EXPECT_FALSE(ps.locked) << c.name << " seed " << seed << " sphere " << k;
                const double steps = dist3(ps, pe.x, pe.y, pe.z) / ds;
                const bool balanced = pe.balances > 0 || ps.balances > 0;
                balances += balanced ? 1 : 0;
                if (balanced && steps > kMaxSteps) {
                    ++excused;  // rolled off a balance in different directions: legitimate
                } else {
                    worst_here = std::max(worst_here, steps);
                    close += steps <= kCloseSteps ? 1 : 0;
                    EXPECT_LE(steps, kMaxSteps) << c.name << " seed " << seed << " sphere " << k << ": exact ("
                                                << pe.x << ", " << pe.y << ", " << pe.z << "), stepped (" << ps.x
                                                << ", " << ps.y << ", " << ps.z << ")";
                }
                exact.insert(pe.x, pe.y, pe.z, d.radius);
                stepped.insert(pe.x, pe.y, pe.z, d.radius);
            }
            std::printf("%-14s seed %llu: largest disagreement %.3g steps\n", c.name,
                        static_cast<unsigned long long>(seed), worst_here);
            worst = std::max(worst, worst_here);
        }
    }
    std::printf("%d drops, %d within %.2g steps, %d with an exact balance (%d of them disagreeing), largest "
                "disagreement %.3g steps\n",
                drops, close, kCloseSteps, balances, excused, worst);
    EXPECT_LE(excused, drops / 100);
    EXPECT_GE(close, drops * 95 / 100) << "drops agreeing within " << kCloseSteps << " steps";
}
