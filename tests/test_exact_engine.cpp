// Scenario tests of the exact engine: each places a few discs by hand and
// checks where the next one comes to rest against a hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include "deposition/exact_engine.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::SplitMix64;
using pourpack::detail::ExactEngine;
using pourpack::detail::Placement;

namespace {

struct Scene {
    Container box;
    DepositionOptions options;
    ExactEngine engine;
    SplitMix64 coins{99};
    Scene(double L, double H, double rmax) : box{L, H}, engine(box, rmax, options) {}
    Placement drop(double r, double x0) { return engine.drop(r, x0, coins); }
    Placement place(double r, double x0) {
        const Placement p = drop(r, x0);
        engine.insert(p.x, p.y, r);
        return p;
    }
};

double dist(double x1, double y1, double x2, double y2) { return std::hypot(x1 - x2, y1 - y2); }

}  // namespace

TEST(ExactEngine, FirstDiscLandsOnTheFloorBelowItsStart) {
    Scene s(50, 50, 1);
    const Placement p = s.drop(1.0, 17.25);
    EXPECT_EQ(p.x, 17.25);
    EXPECT_EQ(p.y, 1.0);
    EXPECT_FALSE(p.locked);
}

TEST(ExactEngine, DeadCentreDropRollsToARandomSideOntoTheFloor) {
    int left = 0, right = 0;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
        Scene s(50, 50, 1);
        s.coins = SplitMix64(seed);
        s.place(1.0, 20.0);
        const Placement p = s.drop(1.0, 20.0);
        EXPECT_DOUBLE_EQ(p.y, 1.0);
        EXPECT_NEAR(std::abs(p.x - 20.0), 2.0, 1e-12);
        (p.x > 20.0 ? right : left)++;
    }
    EXPECT_GT(left, 5);
    EXPECT_GT(right, 5);
}

TEST(ExactEngine, RestsOnTwoDiscsWhenItsCentreIsBetweenThem) {
    Scene s(50, 50, 1);
    s.place(1.0, 10.0);
    s.place(1.0, 12.0);  // touching the first
    const Placement p = s.drop(1.0, 10.5);
    EXPECT_NEAR(p.x, 11.0, 1e-12);
    EXPECT_NEAR(p.y, 1.0 + std::sqrt(3.0), 1e-12);
}

TEST(ExactEngine, SymmetricDropLandsOnBothSupportsAtOnce) {
    Scene s(50, 50, 1);
    s.place(1.0, 10.0);
    s.place(1.0, 13.0);
    const Placement p = s.drop(1.0, 11.5);
    EXPECT_EQ(p.x, 11.5);
    EXPECT_NEAR(dist(p.x, p.y, 10.0, 1.0), 2.0, 1e-12);
    EXPECT_NEAR(dist(p.x, p.y, 13.0, 1.0), 2.0, 1e-12);
}

TEST(ExactEngine, MeetingASecondDiscOnTheSameSideKeepsRolling) {
    Scene s(50, 50, 1);
    s.place(1.0, 10.0);   // A on the floor
    s.place(0.3, 11.3);   // small C on the floor, right of A, not touching it
    const Placement p = s.drop(1.0, 10.2);
    // Rolls right over A, meets C left of its own centre, rolls on around C to the floor.
    EXPECT_DOUBLE_EQ(p.y, 1.0);
    EXPECT_NEAR(p.x, 11.3 + std::sqrt(1.3 * 1.3 - 0.7 * 0.7), 1e-12);
}

TEST(ExactEngine, RollsIntoASideWallAndRestsOnWallAndPivot) {
    Scene s(20, 50, 1);
    s.place(1.0, 18.5);  // gap to the right wall: 0.5
    const Placement p = s.drop(1.0, 18.6);
    EXPECT_EQ(p.x, 19.0);
    EXPECT_NEAR(dist(p.x, p.y, 18.5, 1.0), 2.0, 1e-12);
    const Placement q = s.drop(1.0, 1.4);  // nothing there: floor
    EXPECT_EQ(q.y, 1.0);
}

TEST(ExactEngine, SmallDiscDetachesAtThePivotHeightAndFallsStraightDown) {
    Scene s(50, 50, 2);
    s.place(2.0, 10.0);
    const Placement p = s.drop(0.5, 10.3);
    EXPECT_DOUBLE_EQ(p.x, 12.5);  // detached at (x_A + r_A + r, y_A)
    EXPECT_DOUBLE_EQ(p.y, 0.5);
}

TEST(ExactEngine, BigDiscRollingOffASmallOneLandsOnTheFloorBeforeDetaching) {
    Scene s(50, 50, 2);
    s.place(1.0, 10.0);
    const Placement p = s.drop(2.0, 10.1);
    EXPECT_DOUBLE_EQ(p.y, 2.0);
    EXPECT_NEAR(dist(p.x, p.y, 10.0, 1.0), 3.0, 1e-12);
    EXPECT_GT(p.x, 10.0);
}

TEST(ExactEngine, RadiusHalfTheWidthStacksInAColumn) {
    Scene s(2, 100, 1);
    for (int k = 0; k < 10; ++k) {
        const Placement p = s.place(1.0, 1.0);
        EXPECT_EQ(p.x, 1.0);
        EXPECT_NEAR(p.y, 1.0 + 2.0 * k, 1e-12);
        EXPECT_FALSE(p.locked);
    }
}

TEST(ExactEngine, WithANeckDiscsTouchAtTheContactRadii) {
    Container box{50, 50};
    DepositionOptions o;
    o.neck = 0.6;
    ExactEngine e(box, 1.0, o);
    SplitMix64 coins(3);
    const Placement a = e.drop(1.0, 20.0, coins);
    EXPECT_EQ(a.y, 1.0);  // the floor still meets the full radius
    e.insert(a.x, a.y, 1.0);
    const Placement b = e.drop(1.0, 20.0, coins);  // dead centre: rolls off
    EXPECT_EQ(b.y, 1.0);
    EXPECT_NEAR(std::abs(b.x - 20.0), 2.0 * 0.8, 1e-12);  // rho = sqrt(1 - 0.36) = 0.8
    e.insert(b.x, b.y, 1.0);
    const Placement c = e.drop(1.0, (20.0 + b.x) / 2 + 0.01, coins);  // onto both
    EXPECT_NEAR(dist(c.x, c.y, 20.0, 1.0), 1.6, 1e-12);
    EXPECT_NEAR(dist(c.x, c.y, b.x, 1.0), 1.6, 1e-12);
}

TEST(ExactEngine, RollsIntoTheLeftWallAndRestsOnWallAndPivot) {
    Scene s(20, 50, 1);
    s.place(1.0, 1.5);  // gap to the left wall: 0.5
    const Placement p = s.drop(1.0, 1.4);  // left of the pivot's centre: rolls left
    EXPECT_EQ(p.x, 1.0);  // centre at x = R: touching the wall
    EXPECT_NEAR(p.y, 1.0 + std::sqrt(4.0 - 0.25), 1e-12);
    EXPECT_NEAR(dist(p.x, p.y, 1.5, 1.0), 2.0, 1e-12);
    EXPECT_FALSE(p.locked);
}

TEST(ExactEngine, SmallDiscRollingOffABigOneMeetsTheLeftWallBeforeItsPivotsHeight) {
    Scene s(20, 50, 2);
    s.place(2.0, 2.9);  // big disc, 0.9 from the left wall
    // Rolls left around (2.9, 2) at distance 2.5 and meets the wall (x = 0.5)
    // 2.4 left of the pivot: 0.7 above the pivot's height, before detaching.
    const Placement p = s.drop(0.5, 2.8);
    EXPECT_EQ(p.x, 0.5);
    EXPECT_NEAR(p.y, 2.0 + 0.7, 1e-12);
    EXPECT_NEAR(dist(p.x, p.y, 2.9, 2.0), 2.5, 1e-12);
}

TEST(ExactEngine, SmallDiscLeavingItsPivotAtTheWallFallsIntoTheCorner) {
    Scene s(20, 50, 2);
    s.place(2.0, 3.0);  // big disc, exactly 2r = 1 from the left wall
    // Rolls left and reaches the wall just where it leaves the pivot (at the
    // pivot's height, normal horizontal): no support there, so it falls along
    // the wall to the floor, into the corner.
    const Placement p = s.drop(0.5, 2.9);
    EXPECT_EQ(p.x, 0.5);
    EXPECT_EQ(p.y, 0.5);
}

// A big disc rolling down a small floor disc towards the left wall, placed
// so that its centre (radius R = 2 around the small disc's (xs, 0.5), at
// distance 2.5) reaches x = R and y = R together (xs = R + 2 sqrt(R r) = 4):
// it comes to rest in the corner on floor, wall and pivot at once. A little
// closer to the wall it meets the wall first; a little farther, the floor.
TEST(ExactEngine, BigDiscRollsIntoTheCornerOntoFloorAndWallTogether) {
    {
        Scene s(20, 50, 2);
        s.place(0.5, 4.0);
        const Placement p = s.drop(2.0, 3.9);
        EXPECT_NEAR(p.x, 2.0, 1e-12);
        EXPECT_NEAR(p.y, 2.0, 1e-12);
        EXPECT_NEAR(dist(p.x, p.y, 4.0, 0.5), 2.5, 1e-12);
    }
    {
        Scene s(20, 50, 2);
        s.place(0.5, 3.9);
        const Placement p = s.drop(2.0, 3.8);
        EXPECT_EQ(p.x, 2.0);  // on the wall, above the floor
        EXPECT_NEAR(p.y, 0.5 + std::sqrt(2.5 * 2.5 - 1.9 * 1.9), 1e-12);
        EXPECT_GT(p.y, 2.0);
    }
    {
        Scene s(20, 50, 2);
        s.place(0.5, 4.1);
        const Placement p = s.drop(2.0, 4.0);
        EXPECT_EQ(p.y, 2.0);  // on the floor, short of the wall
        EXPECT_NEAR(p.x, 4.1 - 2.0, 1e-12);
    }
}

// A box just over 2R wide: each disc lands on the one below, rolls to the
// side of its drop and stops against that wall, so the column zig-zags
// between x = R and x = L - R; the rest heights follow from the horizontal
// offsets alone.
TEST(ExactEngine, ABoxJustOverTwoRadiiWideMakesAZigZagColumn) {
    const double R = 1.0, L = 2.1;
    Scene s(L, 100, R);
    const Placement a = s.place(R, 1.02);
    EXPECT_EQ(a.x, 1.02);
    EXPECT_EQ(a.y, R);
    const Placement b = s.place(R, 1.08);  // right of a's centre: to the right wall
    EXPECT_EQ(b.x, L - R);
    EXPECT_NEAR(b.y, a.y + std::sqrt(4.0 - 0.08 * 0.08), 1e-12);
    const Placement c = s.place(R, 1.0);  // left of b's centre: to the left wall
    EXPECT_EQ(c.x, R);
    EXPECT_NEAR(c.y, b.y + std::sqrt(4.0 - 0.1 * 0.1), 1e-12);
    // Dropped already touching the right wall, right of c's centre: it can
    // roll no farther and rests on c and the wall where it lands.
    const Placement d = s.place(R, L - R);
    EXPECT_EQ(d.x, L - R);
    EXPECT_NEAR(d.y, c.y + std::sqrt(4.0 - 0.1 * 0.1), 1e-12);
    for (const Placement* p : {&a, &b, &c, &d}) EXPECT_FALSE(p->locked);
}

// ---- Periodic side boundaries (SPEC section 7) ------------------------------

#include <filesystem>
#include <nlohmann/json.hpp>

#include "geometry/support.hpp"
#include "pourpack/deposition.hpp"
#include "test_support.hpp"

namespace {

// A scene whose box is periodic (Scene builds its engine from `box`, so the
// flag must be set before the engine is made).
struct Periodic {
    Container box;
    DepositionOptions options;
    ExactEngine engine;
    SplitMix64 coins{99};
    static Container make(double L, double H) {
        Container b{L, H};
        b.periodic = true;
        return b;
    }
    Periodic(double L, double H, double rmax) : box(make(L, H)), engine(box, rmax, options) {}
    Placement drop(double r, double x0) { return engine.drop(r, x0, coins); }
    Placement place(double r, double x0) {
        const Placement p = drop(r, x0);
        engine.insert(p.x, p.y, r);
        return p;
    }
    double image_dist(const Placement& p, double x, double y) const {
        return std::hypot(box.min_image(0, p.x - x), p.y - y);
    }
};

}  // namespace

// Dropped at 0.2 beside a floor disc at L - 0.8 (its image at -0.8): it meets
// that image 1.0 to its left at height 1 + sqrt(3), rolls right (+x) down to
// the pivot's height, where equal discs reach the floor: rest at x = 1.2, at
// image distance exactly 2 from the floor disc. Walled, or without wrapping,
// it would fall straight to the floor at 0.2, overlapping the image.
TEST(ExactEnginePeriodic, DiscTouchesAFloorDiscThroughTheSeamAndRollsAway) {
    const double L = 20.0;
    Periodic s(L, 50, 1);
    s.place(1.0, L - 0.8);
    const Placement p = s.drop(1.0, 0.2);
    EXPECT_EQ(p.y, 1.0);
    EXPECT_NEAR(p.x, 1.2, 1e-12);
    EXPECT_NEAR(s.image_dist(p, L - 0.8, 1.0), 2.0, 1e-12);
    EXPECT_GT(p.events, 1u);  // fell, rolled, fell: not a plain fall
    // The mirror image: floor disc at 0.8 (image at L + 0.8), dropped at
    // L - 0.2: rolls left, ends at L - 1.2.
    Periodic t(L, 50, 1);
    t.place(1.0, 0.8);
    const Placement q = t.drop(1.0, L - 0.2);
    EXPECT_EQ(q.y, 1.0);
    EXPECT_NEAR(q.x, L - 1.2, 1e-12);
    EXPECT_NEAR(t.image_dist(q, 0.8, 1.0), 2.0, 1e-12);
}

// Floor discs at 1.5 and L - 1.5 (image distance 3 across the seam). Dropped at
// 0.1 it meets the disc at 1.5 first (1.4 away, against 1.6), rolls left
// around it, meets the other one's image at -1.5 and rests on both, centred on
// the seam: x = 0 (mod L), y = 1 + sqrt(4 - 1.5^2). The same from L - 0.1.
TEST(ExactEnginePeriodic, RestsOnTwoDiscsAcrossTheSeam) {
    const double L = 20.0;
    for (const double x0 : {0.1, L - 0.1}) {
        Periodic s(L, 50, 1);
        s.place(1.0, 1.5);
        s.place(1.0, L - 1.5);
        const Placement p = s.drop(1.0, x0);
        EXPECT_GE(p.x, 0.0);
        EXPECT_LT(p.x, L);
        EXPECT_NEAR(s.box.min_image(0, p.x), 0.0, 1e-12) << x0;
        EXPECT_NEAR(p.y, 1.0 + std::sqrt(1.75), 1e-12);
        EXPECT_NEAR(s.image_dist(p, 1.5, 1.0), 2.0, 1e-12);
        EXPECT_NEAR(s.image_dist(p, L - 1.5, 1.0), 2.0, 1e-12);
        EXPECT_FALSE(p.locked);
    }
}

// Ten touching floor discs at 0.5, 2.5, ..., 18.5 fill the period 20 exactly:
// the last and the first touch through the seam (18.5 and 20.5). Every pocket,
// the seam's (x = 19.5) included, holds a disc at 1 + sqrt(3); a disc dropped
// at 0 (left of the first disc's centre) rolls left over the seam into it.
TEST(ExactEnginePeriodic, ARowOfFloorDiscsFillsThePeriodAroundTheSeam) {
    const double L = 20.0;
    Periodic s(L, 50, 1);
    for (int k = 0; k < 10; ++k) {
        const Placement p = s.place(1.0, 0.5 + 2.0 * k);
        EXPECT_EQ(p.y, 1.0) << k;  // touching side by side: on the floor
        EXPECT_EQ(p.x, 0.5 + 2.0 * k);
    }
    const double h = 1.0 + std::sqrt(3.0);
    for (const double x0 : {19.5, 19.6, 19.4, 0.0, 0.3}) {
        const Placement p = s.drop(1.0, x0);
        EXPECT_NEAR(p.x, 19.5, 1e-12) << x0;
        EXPECT_NEAR(p.y, h, 1e-12) << x0;
    }
    for (int k = 0; k < 9; ++k) {  // and the inner pockets
        const Placement p = s.drop(1.0, 1.45 + 2.0 * k);
        EXPECT_NEAR(p.x, 1.5 + 2.0 * k, 1e-12);
        EXPECT_NEAR(p.y, h, 1e-12);
    }
    const Placement p = s.place(1.0, 19.5);  // the seam pocket, then a disc over it
    const Placement q = s.drop(1.0, 19.5 + 1e-3);
    EXPECT_NEAR(s.image_dist(q, p.x, p.y), 2.0, 1e-12);
    EXPECT_GT(q.y, p.y);
}

namespace {

// Invariants of a periodic packing, checked disc by disc in the order they
// were placed: centre in [0, L) x [r, H - r]; no overlap with any earlier disc
// (minimum image); at rest on the floor or on two earlier discs (SPEC 1, step
// 4: the stability rule of geometry/support.hpp on the minimum-image normals).
// Returns the number of discs that violate one.
std::size_t periodic_violations(const pourpack::Packing& pk, double tol) {
    const Container& box = pk.box;
    const double L = box.width;
    std::size_t bad = 0;
    std::vector<pourpack::detail::Normal> normals;
    for (std::size_t i = 0; i < pk.size(); ++i) {
        const double xi = pk.x[i], yi = pk.y[i], ri = pk.r[i];
        bool ok = xi >= 0.0 && xi < L && yi >= ri - tol && yi + ri <= box.height + tol;
        normals.clear();
        for (std::size_t j = 0; j < i; ++j) {
            const double dx = box.min_image(0, xi - pk.x[j]), dy = yi - pk.y[j];
            const double d = std::hypot(dx, dy), s = ri + pk.r[j];
            if (d < s - tol) ok = false;
            if (d <= s + tol) normals.push_back({dx / d, dy / d});
        }
        const bool on_floor = yi - ri <= tol;
        if (!on_floor && !pourpack::detail::is_supported(normals.data(), normals.size(), 1e-9)) ok = false;
        bad += !ok;
    }
    return bad;
}

}  // namespace

TEST(ExactEnginePeriodic, PackingsKeepEveryInvariantWithTheMinimumImage) {
    using pourpack::RadiusDistribution;
    struct Case {
        double L, H;
        RadiusDistribution radii;
    };
    const Case cases[] = {
        {40.0, 40.0, RadiusDistribution::mono(1.0)},
        {60.0, 50.0, RadiusDistribution::uniform(0.5, 2.0)},
        {50.0, 60.0, RadiusDistribution::mixture({0.7, 2.0}, {0.6, 0.4})},
        {8.5, 60.0, RadiusDistribution::uniform(1.0, 2.0)},  // narrow: 4.25 Rmax, two columns
    };
    for (const Case& c : cases) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            DepositionOptions o;
            o.box = Container{c.L, c.H};
            o.box.periodic = true;
            o.radii = c.radii;
            o.seed = seed;
            o.max_failures = 200;
            pourpack::Deposition dep(o);
            dep.compute();
            const pourpack::Packing& pk = dep.packing();
            ASSERT_GT(pk.size(), 20u);
            EXPECT_EQ(dep.stats().locked, 0u) << c.L << " seed " << seed;
            EXPECT_EQ(periodic_violations(pk, 1e-9 * c.radii.rmax()), 0u) << c.L << " seed " << seed;
            // Some disc sits astride the seam (its image is needed), so the
            // check above really exercised the wrap.
            std::size_t astride = 0;
            for (std::size_t i = 0; i < pk.size(); ++i)
                astride += pk.x[i] < pk.r[i] || pk.x[i] > c.L - pk.r[i];
            EXPECT_GT(astride, 0u);
        }
    }
}

// The checker catches a seam overlap (the test can fail): two discs at
// 0.5 and L - 0.5 on the floor are 1 apart through the seam.
TEST(ExactEnginePeriodic, TheInvariantCheckerSeesOverlapsThroughTheSeam) {
    pourpack::Packing pk;
    pk.box = Container{20.0, 20.0};
    pk.box.periodic = true;
    pk.push_back(0.5, 1.0, 1.0);
    pk.push_back(19.5, 1.0, 1.0);
    EXPECT_EQ(periodic_violations(pk, 1e-9), 1u);
    pk.box.periodic = false;
    EXPECT_EQ(periodic_violations(pk, 1e-9), 0u);
}

TEST(ExactEnginePeriodic, TheCliGeneratesAPeriodicPackingWithNoSideWallContacts) {
    namespace fs = std::filesystem;
    const fs::path dir = pourpack::testing::scratch("exact-engine", "periodic");
    const auto r = pourpack::testing::run_cli(
        "exact-engine", "generate --width 40 --height 40 --radius 1 --periodic --quiet --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto summary = nlohmann::json::parse(pourpack::testing::slurp(dir / "summary.json"));
    ASSERT_TRUE(summary.contains("wall_contacts"));
    const auto& walls = summary["wall_contacts"];
    EXPECT_EQ(walls.value("left", -1), 0);
    EXPECT_EQ(walls.value("right", -1), 0);
    EXPECT_GT(walls.value("floor", 0), 10);
}
