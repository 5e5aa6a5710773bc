// Rolling friction (--rolling-angle, issue 16): the rule "up within theta of
// the cone of the contact normals" by hand-computed normals in 2D and 3D, a
// disc and a sphere landing on one support at a known angle (rests above
// theta's, rolls off below it), the dead-centre landing, pours checked by the
// independent validator with and without the angle (and spheres by a search
// of the test's own), the known trend (Bratberg, Radjai and Hansen 2002:
// looser packings with fewer contacts as theta grows), continuity at
// theta = 0, and the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <vector>

#include <nlohmann/json.hpp>

#include "deposition/exact_engine.hpp"
#include "deposition/sphere_engine.hpp"
#include "geometry/sphere_support.hpp"
#include "geometry/support.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/validate.hpp"
#include "test_support.hpp"

using namespace pourpack;
using pourpack::testing::CliResult;
using pourpack::testing::run_cli;
using pourpack::testing::scratch;
using pourpack::testing::slurp;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kOpen = std::numeric_limits<double>::infinity();

// A disc of R = 1 dropped at x0 onto one disc of R = 1 lying on the floor
// at x = 10 of a box 20 wide, with rolling angle theta (degrees).
detail::Placement drop_on_one(double x0, double theta) {
    DepositionOptions o;
    o.rolling_angle = theta;
    detail::ExactEngine engine(Container{20.0, kOpen}, 1.0, o);
    engine.insert(10.0, 1.0, 1.0);
    SplitMix64 coins(5);
    return engine.drop(1.0, x0, coins);
}

struct Pour {
    Packing packing;
    ContactGraph graph;
    DepositionStats stats;
};

Pour pour(double theta, std::uint64_t seed, std::uint64_t count = 4000) {
    DepositionOptions o;
    o.box = Container{200.0, kOpen};
    o.radii = RadiusDistribution::uniform(0.5, 1.0);
    o.count = count;
    o.seed = seed;
    o.rolling_angle = theta;
    Deposition d(o);
    d.compute();
    Pour p{d.packing(), ContactGraph::build(d.packing(), 1e-6 * 0.5), d.stats()};
    return p;
}

std::size_t unstable(const Pour& p, double theta) {
    ValidationOptions vo;
    vo.eps = 1e-6 * 0.5;
    vo.rolling_angle = theta;
    const ValidationReport rep = validate(p.packing, p.graph, vo);
    std::size_t stable_failures = 0;
    for (const auto& c : rep.checks) {
        if (c.name == "stable") stable_failures = c.failures;
        else EXPECT_EQ(c.failures, 0u) << c.name << (c.examples.empty() ? "" : ": " + c.examples[0]);
    }
    return stable_failures;
}

}  // namespace

TEST(RollingFriction, TwoDimensionalRuleIsTheNearestNormal) {
    const detail::Normal at15{std::sin(15 * kDeg), std::cos(15 * kDeg)};
    const detail::Normal wall{-1.0, 0.0};
    const detail::Normal both[] = {wall, at15};
    EXPECT_TRUE(detail::within_rolling_angle(&at15, 1, std::cos(20 * kDeg)));
    EXPECT_FALSE(detail::within_rolling_angle(&at15, 1, std::cos(10 * kDeg)));
    // A horizontal wall normal never holds a disc below 90 degrees.
    EXPECT_FALSE(detail::within_rolling_angle(&wall, 1, std::cos(89 * kDeg)));
    EXPECT_TRUE(detail::within_rolling_angle(both, 2, std::cos(16 * kDeg)));
    // Normals of any positive length: the test is on the direction.
    const detail::Normal longer{3.0 * at15.x, 3.0 * at15.y};
    EXPECT_TRUE(detail::within_rolling_angle(&longer, 1, std::cos(16 * kDeg)));
    EXPECT_FALSE(detail::within_rolling_angle(&longer, 1, std::cos(14 * kDeg)));
}

TEST(RollingFriction, ThreeDimensionalRuleReachesIntoASector) {
    // The plane of e1 = x and e2 (15 degrees from up) is 15 degrees from up;
    // a and b are 40 degrees either side of e2, so the sector between them
    // holds up's projection (e2's direction): 15 degrees from the cone,
    // while a and b each lie acos(cos 40 cos 15) = 42.3 degrees from up.
    const double t = 15 * kDeg, h = 40 * kDeg;
    const detail::Vec3 e1{1.0, 0.0, 0.0}, e2{0.0, std::sin(t), std::cos(t)};
    const detail::Vec3 ab[] = {std::cos(h) * e2 + std::sin(h) * e1, std::cos(h) * e2 - std::sin(h) * e1};
    EXPECT_TRUE(detail::within_rolling_angle_3d(ab, 2, std::cos(15.001 * kDeg)));
    EXPECT_FALSE(detail::within_rolling_angle_3d(ab, 2, std::cos(14.999 * kDeg)));
    EXPECT_FALSE(detail::within_rolling_angle_3d(ab, 1, std::cos(42.0 * kDeg)));
    EXPECT_TRUE(detail::within_rolling_angle_3d(ab, 1, std::cos(42.5 * kDeg)));
    // Both 40 degrees on one side of e2: the nearest direction is the nearer
    // normal (an edge of the sector), at acos(cos 10 cos 15) = 17.9 degrees.
    const detail::Vec3 side[] = {std::cos(10 * kDeg) * e2 + std::sin(10 * kDeg) * e1,
                                 std::cos(50 * kDeg) * e2 + std::sin(50 * kDeg) * e1};
    EXPECT_FALSE(detail::within_rolling_angle_3d(side, 2, std::cos(17.5 * kDeg)));
    EXPECT_TRUE(detail::within_rolling_angle_3d(side, 2, std::cos(18.0 * kDeg)));
    // One normal 15 degrees from up.
    EXPECT_TRUE(detail::within_rolling_angle_3d(&e2, 1, std::cos(15.001 * kDeg)));
    EXPECT_FALSE(detail::within_rolling_angle_3d(&e2, 1, std::cos(14.999 * kDeg)));
}

TEST(RollingFriction, DiscOnOneSupportRestsBelowTheAngleAndRollsOffAboveIt) {
    // Dropped 2 sin 15 deg right of the support's centre, the disc meets it
    // with its normal 15 degrees from up.
    const double x0 = 10.0 + 2.0 * std::sin(15 * kDeg);
    const detail::Placement held = drop_on_one(x0, 20.0);
    EXPECT_FALSE(held.locked);
    EXPECT_NEAR(held.x, x0, 1e-12);
    EXPECT_NEAR(held.y, 1.0 + 2.0 * std::cos(15 * kDeg), 1e-12);
    // Below 15 degrees it rolls down the support to the floor, touching it.
    const detail::Placement rolled = drop_on_one(x0, 10.0);
    EXPECT_EQ(rolled.y, 1.0);
    EXPECT_NEAR(rolled.x, 12.0, 1e-9);
    // Without friction too.
    const detail::Placement frictionless = drop_on_one(x0, 0.0);
    EXPECT_EQ(frictionless.y, 1.0);
    EXPECT_NEAR(frictionless.x, 12.0, 1e-9);
}

TEST(RollingFriction, DeadCentreLandingStaysOnTopOnlyWithFriction) {
    // Frictionless, a disc exactly on top of another is an unstable balance
    // and rolls off to one side; any rolling angle holds it there.
    const detail::Placement off = drop_on_one(10.0, 0.0);
    EXPECT_EQ(off.y, 1.0);
    EXPECT_NEAR(std::abs(off.x - 10.0), 2.0, 1e-9);
    const detail::Placement on = drop_on_one(10.0, 0.5);
    EXPECT_EQ(on.x, 10.0);
    EXPECT_EQ(on.y, 3.0);
}

TEST(RollingFriction, PoursAreValidByTheirOwnRuleOnly) {
    for (const double theta : {5.0, 15.0, 30.0, 60.0})
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const Pour p = pour(theta, seed);
            EXPECT_EQ(p.stats.locked, 0u) << theta;
            EXPECT_EQ(unstable(p, theta), 0u) << "theta " << theta << " seed " << seed;
            // Frictionless validation finds discs held by friction alone.
            EXPECT_GT(unstable(p, 0.0), 0u) << "theta " << theta << " seed " << seed;
        }
}

TEST(RollingFriction, LooserWithFewerContactsAsTheAngleGrows) {
    // The means over three seeds of the packing fraction below the top
    // layer and of the interior coordination fall with theta (Bratberg et
    // al. 2002); at 60 degrees most discs rest on one support, so the mean
    // coordination nears that of a tree (2).
    double last_eta = 1.0, last_z = 7.0;
    for (const double theta : {0.0, 10.0, 20.0, 30.0, 60.0}) {
        double eta = 0.0, z = 0.0;
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const Pour p = pour(theta, seed);
            eta += p.packing.packing_fraction() / 3.0;
            z += coordination_stats(p.graph.coordination(), interior_mask(p.packing, 4.0)).mean / 3.0;
        }
        EXPECT_LT(eta, last_eta - 0.01) << theta;
        EXPECT_LT(z, last_z - 0.1) << theta;
        last_eta = eta, last_z = z;
        if (theta == 0.0) {
            EXPECT_NEAR(z, 4.0, 0.1);  // the frictionless pour's isostatic mean
        }
        if (theta == 60.0) {
            EXPECT_GT(z, 2.0);
            EXPECT_LT(z, 2.3);
        }
    }
}

TEST(RollingFriction, TinyAngleGivesTheFrictionlessPacking) {
    // No normal of these pours lies within 1e-7 degrees of up, so the rule
    // is today's: the same packing, bit for bit.
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Pour a = pour(0.0, seed), b = pour(1e-7, seed);
        EXPECT_EQ(a.packing.x, b.packing.x) << seed;
        EXPECT_EQ(a.packing.y, b.packing.y) << seed;
    }
}

namespace {

// A sphere of R = 1 dropped at (x0, 10) onto one sphere of R = 1 on the
// floor at (10, 10), in a 20 x 20 box, with rolling angle theta.
detail::SpherePlacement sphere_on_one(double x0, double theta) {
    DepositionOptions o;
    o.rolling_angle = theta;
    detail::SphereEngine engine(Container{20.0, kOpen, 20.0, 3}, 1.0, o);
    engine.insert(10.0, 10.0, 1.0, 1.0);
    SplitMix64 coins(5);
    return engine.drop(1.0, x0, 10.0, coins);
}

// The angle between up and the sector spanned by unit normals a and b, by a
// golden-section search over the sector's directions (independent of
// within_rolling_angle_3d's projection formula).
double angle_to_sector(const detail::Vec3& a, const detail::Vec3& b) {
    auto angle = [&](double s) {
        const detail::Vec3 d = detail::normalized((1.0 - s) * a + s * b);
        return std::acos(std::clamp(d.z, -1.0, 1.0));
    };
    double lo = 0.0, hi = 1.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 200; ++k) {
        const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
        if (angle(m1) < angle(m2)) hi = m2;
        else lo = m1;
    }
    return std::min({angle(0.0), angle(1.0), angle(0.5 * (lo + hi))});
}

}  // namespace

TEST(RollingFriction, SphereOnOneSupportRestsBelowTheAngleAndRollsOffAboveIt) {
    const double x0 = 10.0 + 2.0 * std::sin(15 * kDeg);
    const detail::SpherePlacement held = sphere_on_one(x0, 20.0);
    EXPECT_FALSE(held.locked);
    EXPECT_NEAR(held.x, x0, 1e-12);
    EXPECT_NEAR(held.y, 10.0, 1e-12);
    EXPECT_NEAR(held.z, 1.0 + 2.0 * std::cos(15 * kDeg), 1e-12);
    const detail::SpherePlacement rolled = sphere_on_one(x0, 10.0);
    EXPECT_NEAR(rolled.z, 1.0, 1e-12);
    EXPECT_NEAR(rolled.x, 12.0, 1e-9);
    // Dead centre: frictionless it is a balance rolled off; with friction a rest.
    const detail::SpherePlacement top = sphere_on_one(10.0, 1.0);
    EXPECT_EQ(top.z, 3.0);
    EXPECT_EQ(top.balances, 0u);
    EXPECT_NEAR(sphere_on_one(10.0, 0.0).z, 1.0, 1e-12);
}

TEST(RollingFriction, SpheresHeldOnlyByFrictionLieWithinTheAngleOfTheirCone) {
    // A pour with friction: every sphere off the floor that up's cone test
    // alone would not hold lies within the angle of its normals' cone, by a
    // search of its own over each pair's sector (not the library's formula).
    const double theta = 20.0;
    DepositionOptions o;
    o.box = Container{12.0, kOpen, 12.0, 3};
    o.radii = RadiusDistribution::mono(1.0);
    o.count = 600;
    o.seed = 3;
    o.rolling_angle = theta;
    const detail::SpherePour p = detail::pour_spheres(o);
    ASSERT_EQ(p.x.size(), 600u);
    EXPECT_EQ(p.locked, 0u);
    int by_friction = 0, on_two = 0;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        if (p.z[i] - 1.0 <= 1e-9) continue;
        std::vector<detail::Vec3> n;
        for (std::size_t j = 0; j < i; ++j) {
            const detail::Vec3 d{p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
            if (std::abs(detail::norm(d) - 2.0) <= 1e-9) n.push_back(detail::normalized(d));
        }
        if (p.x[i] - 1.0 <= 1e-9) n.push_back({1.0, 0.0, 0.0});
        if (11.0 - p.x[i] <= 1e-9) n.push_back({-1.0, 0.0, 0.0});
        if (p.y[i] - 1.0 <= 1e-9) n.push_back({0.0, 1.0, 0.0});
        if (11.0 - p.y[i] <= 1e-9) n.push_back({0.0, -1.0, 0.0});
        if (detail::is_supported_3d(n.data(), static_cast<int>(n.size()))) continue;
        ++by_friction;
        double best = 10.0;
        for (const detail::Vec3& a : n) best = std::min(best, std::acos(std::clamp(a.z, -1.0, 1.0)));
        for (std::size_t a = 0; a < n.size(); ++a)
            for (std::size_t b = a + 1; b < n.size(); ++b) best = std::min(best, angle_to_sector(n[a], n[b]));
        EXPECT_LE(best, theta * kDeg + 1e-9) << "sphere " << i;
        on_two += n.size() == 2 && best > 1e-6;  // up outside the sector of two
    }
    EXPECT_GT(by_friction, 100);
    EXPECT_GT(on_two, 50);
}

TEST(RollingFriction, SpherePoursAreValidByTheirOwnRuleAndLooserAsTheAngleGrows) {
    double last = 1.0;
    for (const double theta : {0.0, 10.0, 25.0, 45.0}) {
        DepositionOptions o;
        o.box = Container{16.0, kOpen, 16.0, 3};
        o.radii = RadiusDistribution::uniform(0.7, 1.0);
        o.count = 2500;
        o.seed = 11;
        o.rolling_angle = theta;
        Deposition d(o);
        d.compute();
        const ContactGraph g = ContactGraph::build(d.packing(), 1e-6 * 0.7);
        ValidationOptions vo;
        vo.eps = 1e-6 * 0.7;
        vo.rolling_angle = theta;
        for (const auto& c : validate(d.packing(), g, vo).checks)
            EXPECT_EQ(c.failures, 0u) << theta << " " << c.name << (c.examples.empty() ? "" : ": " + c.examples[0]);
        if (theta > 0.0) {
            vo.rolling_angle = 0.0;
            std::size_t unstable = 0;
            for (const auto& c : validate(d.packing(), g, vo).checks)
                if (c.name == "stable") unstable = c.failures;
            EXPECT_GT(unstable, 0u) << theta;
        }
        EXPECT_EQ(d.stats().locked, 0u) << theta;
        const double eta = d.packing().packing_fraction();
        EXPECT_LT(eta, last - 0.01) << theta;
        last = eta;
    }
}

TEST(RollingFriction, CommandLineRecordsValidatesAndTapsWithTheAngle) {
    const auto dir = scratch("rolling", "packing");
    const CliResult g =
        run_cli("rolling", "generate --width 100 --radius 0.5:1 --count 3000 --rolling-angle 25 --quiet --out " + dir.string());
    ASSERT_EQ(g.status, 0) << g.err;
    const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
    EXPECT_EQ(s["parameters"]["rolling_angle"], 25.0);
    const CliResult v = run_cli("rolling", "validate " + dir.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    // A tap re-pours by the packing's own rule, and says so.
    const auto tapped = scratch("rolling", "tapped");
    const CliResult t = run_cli("rolling", "tap " + dir.string() + " --taps 2 --amplitude 0.5 --quiet --out " + tapped.string());
    ASSERT_EQ(t.status, 0) << t.err;
    const auto ts = nlohmann::json::parse(slurp(tapped / "summary.json"));
    EXPECT_EQ(ts["parameters"]["rolling_angle"], 25.0);
    const CliResult tv = run_cli("rolling", "validate " + tapped.string());
    EXPECT_EQ(tv.status, 0) << tv.out << tv.err;
    // Without the angle in its summary the packing is not valid.
    auto bare = s;
    bare["parameters"].erase("rolling_angle");
    pourpack::testing::spit(dir / "summary.json", bare.dump());
    const CliResult bv = run_cli("rolling", "validate " + dir.string());
    EXPECT_NE(bv.status, 0);
    EXPECT_NE(bv.out.find("stable"), std::string::npos) << bv.out;
}

TEST(RollingFriction, BadAnglesAreRefused) {
    const auto out = scratch("rolling", "bad");
    pourpack::testing::expect_bad_cli_cases(
        "rolling", "generate --width 40 --count 10", "--out " + out.string(),
        {{"--rolling-angle 90", "90"},
         {"--rolling-angle -1", "-1"},
         {"--rolling-angle abc", "abc"},
         {"--rolling-angle nan", "nan"},
         {"--rolling-angle 10 --method step", "step"},
         {"--rolling-angle 10 --method rsa --height 40", "rsa"}},
        out);
}
