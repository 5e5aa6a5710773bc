// The cylindrical container (issue 16, docs/containers.md): the root isolation
// of the quartic events, hand-computed rests against the curved wall (on one
// sphere at the lowest point of their curve, a valley no flat wall gives; off
// a support's equator down the wall to the floor), and an independent
// brute-force checker of the invariants over seeds, radii and cylinder sizes,
// narrow columns included.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "deposition/sphere_engine.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/polynomial_roots.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/validate.hpp"

using pourpack::Container;
using pourpack::DepositionOptions;
using pourpack::RadiusDistribution;
using pourpack::SplitMix64;
using pourpack::detail::first_entry;
using pourpack::detail::Polynomial;
using pourpack::detail::RootList;
using pourpack::detail::roots_in;
using pourpack::detail::SphereEngine;
using pourpack::detail::SpherePlacement;
using pourpack::detail::SpherePour;

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();

Container cylinder(double rc, double height = kOpen) {
    Container c{2.0 * rc, height, 2.0 * rc, 3};
    c.cylinder = true;
    c.cyl_radius = rc;
    return c;
}

Polynomial from_roots(std::initializer_list<double> roots, double scale = 1.0) {
    Polynomial p;
    p.c[0] = scale;
    for (double r : roots) {
        Polynomial q;
        q.deg = p.deg + 1;
        for (int k = 0; k <= p.deg; ++k) q.c[k + 1] += p.c[k], q.c[k] -= r * p.c[k];
        p = q;
    }
    return p;
}

}  // namespace

TEST(QuarticRoots, FourSimpleRootsCloseTogether) {
    // Roots 1e-3 apart: a bracket on a grid of step 0.01 would see none.
    const Polynomial p = from_roots({0.5, 0.501, 0.502, 0.503});
    RootList r;
    roots_in(p, 0.0, 10.0, r);
    ASSERT_EQ(r.count, 4);
    // (Clustered roots are ill-conditioned in the coefficients: ~1e-8.)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.t[k], 0.5 + 1e-3 * k, 1e-7);
}

TEST(QuarticRoots, DoubleRootIsACriticalPointNotACrossing) {
    // (t - 1)^2 (t - 3)(t + 5): crosses at 3 only; 1 is a tangency.
    const Polynomial p = from_roots({1.0, 1.0, 3.0, -5.0});
    RootList r, crit;
    roots_in(p, 0.0, 10.0, r, &crit);
    bool at3 = false;
    for (int k = 0; k < r.count; ++k) at3 = at3 || std::abs(r.t[k] - 3.0) < 1e-12;
    EXPECT_TRUE(at3);
    bool at1 = false;
    for (int k = 0; k < crit.count; ++k) at1 = at1 || std::abs(crit.t[k] - 1.0) < 1e-7;
    EXPECT_TRUE(at1);
}

TEST(QuarticRoots, FirstEntrySkipsAGrazeAndFindsTheDip) {
    // g = (t - 1)^2 (t - 2)(t - 3) + graze offset: positive, touching zero
    // at t = 1 from above (a graze), negative on (2, 3): the entry is at 2.
    const Polynomial p = from_roots({1.0, 1.0, 2.0, 3.0});
    auto g = [&](double t) { return p(t); };
    EXPECT_NEAR(first_entry(p, 10.0, 1e-10, g), 2.0, 1e-12);
    // Lifted by 1e-11 the tangency is no root; the dip on (2, 3) still is.
    // Shallow dips (depth below tol) are grazes: (t - 2)(t - 2.001) dips by
    // 2.5e-7, below a tolerance of 1e-6.
    const Polynomial shallow = from_roots({2.0, 2.001});
    auto gs = [&](double t) { return shallow(t); };
    EXPECT_TRUE(std::isinf(first_entry(shallow, 10.0, 1e-6, gs)));
    EXPECT_NEAR(first_entry(shallow, 10.0, 1e-8, gs), 2.0, 1e-9);
}

TEST(QuarticRoots, TouchingAtTheStartAndEnteringIsAnEntryAtZero) {
    const Polynomial p = from_roots({0.0, 4.0});  // t (t - 4): negative on (0, 4)
    auto g = [&](double t) { return p(t); };
    EXPECT_EQ(first_entry(p, 10.0, 1e-10, g), 0.0);
    const Polynomial leaving = from_roots({0.0, -4.0});  // t (t + 4): positive after 0
    auto gl = [&](double t) { return leaving(t); };
    EXPECT_TRUE(std::isinf(first_entry(leaving, 10.0, 1e-10, gl)));
}

TEST(CylinderWall, ArcQuarticVanishesWhereTheArcCrossesTheWall) {
    // A vertical circle of radius 2 about (3, 5, 1) in the plane y = 5,
    // starting at its top and going towards +x; the cylinder rw = 4 about
    // (5, 5): the arc reaches x = 1 + ... its crossing where |x - 5| = 4,
    // x = 1 is behind; x = 9 is beyond the circle (x <= 5): none ahead.
    using pourpack::detail::arc_wall_quartic;
    using pourpack::detail::Vec3;
    const Vec3 C{3, 5, 1}, e1{0, 0, 1}, e2{1, 0, 0};
    const Polynomial q = arc_wall_quartic(C, 2.0, e1, e2, 5.0, 5.0, 1.5);
    // rw = 1.5: the wall at x = 3.5 and 6.5; the arc x = 3 + 2 sin s reaches
    // 3.5 where sin s = 1/4 (t = tan(s/2)).
    RootList r;
    roots_in(q, 0.0, 1.0, r);
    ASSERT_GE(r.count, 1);
    EXPECT_NEAR(r.t[0], std::tan(0.5 * std::asin(0.25)), 1e-12);
}

namespace {

struct Scene {
    Container box;
    DepositionOptions options;
    SphereEngine engine;
    SplitMix64 coins{7};
    Scene(double rc, double rmax) : box(cylinder(rc)), options(), engine(box, rmax, options) {}
    SpherePlacement drop(double r, double x, double y) { return engine.drop(r, x, y, coins); }
    SpherePlacement place(double r, double x, double y) {
        const SpherePlacement p = drop(r, x, y);
        engine.insert(p.x, p.y, p.z, r);
        return p;
    }
};

}  // namespace

TEST(CylinderEngine, OnASphereOnTheAxisRestsAgainstTheWallWhereTheCurveIsLevel) {
    // Rc = 2.5, R = 1: rw = 1.5. The first sphere lands on the axis; the
    // second rolls off it towards +x into the wall and stays there: on the
    // axis the curve of the support and the wall is level (u = rw^2 = 2.25).
    Scene s(2.5, 1.0);
    const SpherePlacement a = s.place(1.0, 2.5, 2.5);
    EXPECT_DOUBLE_EQ(a.z, 1.0);
    const SpherePlacement b = s.drop(1.0, 2.8, 2.5);
    EXPECT_FALSE(b.locked);
    EXPECT_NEAR(b.x, 4.0, 1e-9);
    EXPECT_NEAR(b.y, 2.5, 1e-9);
    EXPECT_NEAR(b.z, 1.0 + std::sqrt(4.0 - 2.25), 1e-9);
}

TEST(CylinderEngine, RollsAlongTheWallDownToTheValleyOppositeItsSupport) {
    // The support 0.3 off the axis towards -x; the sphere lands on it off the
    // line of symmetry, meets the wall on the +x side, and follows the curve
    // to its lowest point, at +x on the far side of the axis: a rest on two
    // contacts, height 1 + sqrt(4 - 1.8^2).
    Scene s(2.5, 1.0);
    s.place(1.0, 2.2, 2.5);
    const SpherePlacement b = s.drop(1.0, 2.7, 2.8);
    EXPECT_FALSE(b.locked);
    EXPECT_NEAR(b.x, 4.0, 1e-8);
    EXPECT_NEAR(b.y, 2.5, 1e-8);
    EXPECT_NEAR(b.z, 1.0 + std::sqrt(4.0 - 1.8 * 1.8), 1e-8);
    EXPECT_GE(b.events, 3u);  // fall, meridian, the wall's curve
}

TEST(CylinderEngine, LeavesItsSupportAtTheEquatorAndFallsDownTheWall) {
    // Rc = 10, rw = 9; the support on the floor 7.5 from the axis (1.5 from
    // the circle rw). The sphere meets the wall, follows it away from the
    // support until the support's equator (|P_xy - c_xy| = 2 on the circle
    // rw: cos phi = 133.25 / 135) and falls to the floor, against the wall.
    Scene s(10.0, 1.0);
    s.place(1.0, 17.5, 10.0);
    const SpherePlacement b = s.drop(1.0, 18.0, 10.2);
    EXPECT_FALSE(b.locked);
    const double phi = std::acos(133.25 / 135.0);
    EXPECT_NEAR(b.z, 1.0, 1e-12);
    EXPECT_NEAR(b.x, 10.0 + 9.0 * std::cos(phi), 1e-8);
    EXPECT_NEAR(b.y, 10.0 + 9.0 * std::sin(phi), 1e-8);
}

namespace {

using V = std::array<double, 3>;
double vdot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Whether up = sum of the normals with non-negative weights, within tol,
/// over subsets of one, two or three (least squares and Cramer's rule; no
/// code shared with the engine).
bool held_by(const std::vector<V>& n, double tol) {
    const std::size_t m = n.size();
    for (const V& a : n)
        if (std::abs(a[0]) < tol && std::abs(a[1]) < tol && a[2] > 0) return true;
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j) {
            const double c = vdot(n[i], n[j]), det = 1 - c * c;
            if (det < 1e-12) continue;
            const double a = (n[i][2] - c * n[j][2]) / det, b = (n[j][2] - c * n[i][2]) / det;
            if (a < -tol || b < -tol) continue;
            double res = 0;
            for (int k = 0; k < 3; ++k) res += std::pow((k == 2 ? 1.0 : 0.0) - a * n[i][k] - b * n[j][k], 2);
            if (std::sqrt(res) < tol) return true;
        }
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j)
            for (std::size_t k = j + 1; k < m; ++k) {
                const V &a = n[i], &b = n[j], &c = n[k];
                const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                                   a[2] * (b[0] * c[1] - b[1] * c[0]);
                if (std::abs(det) < 1e-12) continue;
                // Cramer for x a + y b + z c = up (columns a, b, c).
                const double x = (b[0] * c[1] - b[1] * c[0]) / det;
                const double y = (c[0] * a[1] - c[1] * a[0]) / det;
                const double z = (a[0] * b[1] - a[1] * b[0]) / det;
                if (x >= -tol && y >= -tol && z >= -tol) return true;
            }
    return false;
}

struct CheckResult {
    std::size_t outside = 0, overlaps = 0, unsupported = 0, valleys = 0, on_wall = 0, blocked_along_wall = 0;
    double worst_overlap = 0;
};

/// Brute force, O(n^2). A sphere against the wall on one sphere is held when
/// a step along their curve either way climbs (sampled, not derived).
CheckResult check_packing(const SpherePour& p, double rc, double rmax) {
    CheckResult out;
    const double tol = 1e-9 * rmax;
    const std::size_t n = p.x.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double r = p.r[i];
        const double dx = p.x[i] - rc, dy = p.y[i] - rc, d = std::hypot(dx, dy);
        if (d > rc - r + tol || p.z[i] < r - tol) ++out.outside;
        std::vector<V> normals;
        std::vector<std::size_t> supports;
        const bool wall = rc - r - d <= tol;
        if (wall) normals.push_back({-dx / d, -dy / d, 0.0}), ++out.on_wall;
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i) continue;
            const V v{p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
            const double dd = std::sqrt(vdot(v, v));
            const double contact = p.r[i] + p.r[j];
            if (j > i && dd < contact - tol) {
                ++out.overlaps;
                out.worst_overlap = std::max(out.worst_overlap, contact - dd);
            }
            if (j < i && dd <= contact + tol) normals.push_back({v[0] / dd, v[1] / dd, v[2] / dd}), supports.push_back(j);
        }
        const bool floor = p.z[i] - r <= tol;
        if (floor) continue;
        bool held = held_by(normals, 1e-9);
        if (!held && wall) {
            // Along the wall, at the height of the sphere: blocked both ways
            // by a sphere it touches (a step of 1e-3 rad into it by more than
            // the tolerance) means the tangent is blocked at second order.
            const double rw = rc - r, phi = std::atan2(dy, dx);
            for (std::size_t j : supports) {
                auto overlap = [&](double f) {
                    const double x = rc + rw * std::cos(f) - p.x[j], y = rc + rw * std::sin(f) - p.y[j];
                    return r + p.r[j] - std::sqrt(x * x + y * y + (p.z[i] - p.z[j]) * (p.z[i] - p.z[j]));
                };
                if (overlap(phi + 1e-3) > 10 * tol && overlap(phi - 1e-3) > 10 * tol) {
                    std::vector<V> more = normals;
                    more.push_back({-std::sin(phi), std::cos(phi), 0.0});
                    more.push_back({std::sin(phi), -std::cos(phi), 0.0});
                    held = held_by(more, 1e-9);
                    if (held) ++out.blocked_along_wall;
                    break;
                }
            }
        }
        if (!held) {
            ++out.unsupported;
            continue;
        }
        if (!wall || supports.size() != 1) continue;
        // On one sphere against the wall: held only at a valley of their
        // curve |P - c| = D, |P_xy - a| = rc - r: a step either way climbs.
        const std::size_t j = supports[0];
        const double D = r + p.r[j], rw = rc - r, phi = std::atan2(dy, dx);
        auto height = [&](double f) {
            const double x = rc + rw * std::cos(f) - p.x[j], y = rc + rw * std::sin(f) - p.y[j];
            const double s2 = D * D - x * x - y * y;
            return s2 < 0 ? -kOpen : p.z[j] + std::sqrt(s2);
        };
        const double z0 = height(phi), h = 1e-4;
        if (height(phi + h) >= z0 - 1e-12 && height(phi - h) >= z0 - 1e-12) ++out.valleys;
        else ++out.unsupported;
    }
    return out;
}

SpherePour pour(double rc, std::uint64_t count, RadiusDistribution radii, std::uint64_t seed, double rolling = 0.0) {
    DepositionOptions o;
    o.box = cylinder(rc);
    o.radii = std::move(radii);
    o.count = count;
    o.seed = seed;
    o.rolling_angle = rolling;
    return pourpack::detail::pour_spheres(o);
}

}  // namespace

TEST(CylinderChecker, InvariantsOverSeedsRadiiAndCylinders) {
    struct Case {
        double rc;
        RadiusDistribution radii;
        std::uint64_t count;
    };
    const Case cases[] = {
        {1.05, RadiusDistribution::mono(1.0), 40},   // a column just wider than one sphere
        {1.9999, RadiusDistribution::mono(1.0), 120},  // two side by side, just not
        {2.0001, RadiusDistribution::mono(1.0), 120},  // two side by side, just
        {2.5, RadiusDistribution::mono(1.0), 200},   // narrow: valleys on one support
        {4.0, RadiusDistribution::mono(1.0), 500},
        {6.0, RadiusDistribution::uniform(0.5, 1.0), 1200},
        {10.0, RadiusDistribution::mono(1.0), 1500},
    };
    std::size_t valleys = 0, blocked = 0, wall = 0, spheres = 0;
    for (const Case& c : cases)
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const SpherePour p = pour(c.rc, c.count, c.radii, seed);
            ASSERT_EQ(p.x.size(), c.count) << "rc " << c.rc << " seed " << seed;
            const CheckResult k = check_packing(p, c.rc, c.radii.rmax());
            EXPECT_EQ(k.outside, 0u) << "rc " << c.rc << " seed " << seed;
            EXPECT_EQ(k.overlaps, 0u) << "rc " << c.rc << " seed " << seed << " worst " << k.worst_overlap;
            EXPECT_EQ(k.unsupported, 0u) << "rc " << c.rc << " seed " << seed;
            EXPECT_EQ(p.locked, 0u) << "rc " << c.rc << " seed " << seed;
            valleys += k.valleys;
            blocked += k.blocked_along_wall;
            wall += k.on_wall;
            spheres += c.count;
        }
    std::printf("cylinders: %zu spheres, %zu against the wall, %zu resting in a valley on one sphere, %zu held only "
                "with the wall's tangent blocked by a sphere across the axis\n",
                spheres, wall, valleys, blocked);
    EXPECT_GT(valleys, 0u);  // the narrow columns do give rests on two contacts
}
