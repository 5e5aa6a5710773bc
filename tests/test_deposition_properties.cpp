// Packings from the exact engine checked with the independent validator over
// many seeds, distributions and box shapes; and the paper's physical figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/validate.hpp"

using namespace pourpack;

namespace {

struct Case {
    std::string name;
    double width, height;
    RadiusDistribution radii;
    int seeds;
    std::uint64_t count = 0;
};

void expect_valid(const DepositionOptions& o, const std::string& what) {
    Deposition d(o);
    d.compute();
    const Packing& p = d.packing();
    ASSERT_GT(p.size(), 0u) << what;
    const double eps = 1e-6 * o.radii.rmin();
    const ContactGraph g = ContactGraph::build(p, eps);
    ValidationOptions vo;
    vo.eps = eps;
    vo.radii = &o.radii;
    const ValidationReport rep = validate(p, g, vo);
    for (const auto& c : rep.checks) {
        EXPECT_EQ(c.failures, 0u) << what << ": " << c.name << (c.examples.empty() ? "" : ": " + c.examples[0]);
    }
    EXPECT_EQ(d.stats().locked, 0u) << what;
    if (o.count) {
        EXPECT_EQ(p.size(), o.count) << what;
    }
}

}  // namespace

TEST(DepositionProperties, ValidOverManySeedsDistributionsAndBoxes) {
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Case> cases{
        {"mono 40x40 R=1", 40, 40, RadiusDistribution::mono(1.0), 50},
        {"uniform 40x30 R=0.5..1.5", 40, 30, RadiusDistribution::uniform(0.5, 1.5), 40},
        {"bidisperse 2:1 70% small", 40, 40, RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 40},
        {"lognormal median 1 sigma 0.3", 30, 30, RadiusDistribution::lognormal(1.0, 0.3, 0.5, 2.0), 30},
        {"narrow: three diameters", 6, 60, RadiusDistribution::mono(1.0), 10},
        {"narrow poly: two diameters", 4.2, 50, RadiusDistribution::uniform(0.6, 1.0), 10},
        {"R = L/2 exactly", 2, 40, RadiusDistribution::mono(1.0), 5},
        {"R just below L/2", 2.05, 40, RadiusDistribution::mono(1.0), 10},
        {"R near L/2, poly", 2.2, 40, RadiusDistribution::uniform(0.9, 1.1), 10},
        {"open top, count", 30, inf, RadiusDistribution::uniform(0.5, 1.0), 10, 2000},
    };
    for (const Case& c : cases) {
        for (int s = 1; s <= c.seeds; ++s) {
            DepositionOptions o;
            o.box = {c.width, c.height};
            o.radii = c.radii;
            o.seed = static_cast<std::uint64_t>(s);
            o.count = c.count;
            o.max_failures = 200;
            expect_valid(o, c.name + " seed " + std::to_string(s));
        }
    }
}

TEST(DepositionProperties, EveryDiscBringsTwoSupportsInTheBulk) {
    // In generic (polydisperse) position a disc rests on exactly two earlier
    // discs or walls, or on the floor: so the mean coordination of the bulk is 4.
    DepositionOptions o;
    o.box = {200, 200};
    o.radii = RadiusDistribution::uniform(1.5, 3.5);
    o.seed = 3;
    Deposition d(o);
    d.compute();
    const Packing& p = d.packing();
    const ContactGraph g = ContactGraph::build(p, 1e-6 * 1.5);
    std::vector<int> earlier(p.size(), 0);
    std::vector<bool> floor(p.size(), false);
    for (const Edge& e : g.edges()) {
        if (e.row < p.size()) ++earlier[e.row];  // col < row: placed before
        else if (e.row == g.wall_node(Wall::Floor)) floor[e.col] = true;
        else if (e.row != g.wall_node(Wall::Lid)) ++earlier[e.col];  // side walls
    }
    std::size_t two = 0, resting = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (floor[i]) continue;
        ++resting;
        if (earlier[i] == 2) ++two;
        EXPECT_GE(earlier[i], 2) << "disc " << i;
    }
    EXPECT_GT(static_cast<double>(two), 0.999 * static_cast<double>(resting));
    const auto f = g.coordination();
    const CoordinationStats in = coordination_stats(f, interior_mask(p, 4.0));
    EXPECT_NEAR(in.mean, 4.0, 0.03);
}

TEST(DepositionProperties, PaperMonodisperseCase) {
    // 512 x 512, R = 7: the paper reports 1358 discs, packing fraction 0.798,
    // interior coordination 3.96 with range 2..6.
    double eta = 0, fbar = 0;
    const int seeds = 4;
    for (int s = 1; s <= seeds; ++s) {
        DepositionOptions o;
        o.box = {512, 512};
        o.radii = RadiusDistribution::mono(7.0);
        o.seed = static_cast<std::uint64_t>(s);
        Deposition d(o);
        d.compute();
        const Packing& p = d.packing();
        EXPECT_GT(p.size(), 1300u);
        EXPECT_LT(p.size(), 1420u);
        const ContactGraph g = ContactGraph::build(p, 7e-6);
        const CoordinationStats in = coordination_stats(g.coordination(), interior_mask(p, 4.0));
        EXPECT_GE(in.min, 2u);
        EXPECT_LE(in.max, 6u);
        eta += p.packing_fraction() / seeds;
        fbar += in.mean / seeds;
    }
    EXPECT_NEAR(eta, 0.798, 0.015);
    // Two supports per disc make 4; exact tangencies in the crystalline
    // patches that equal discs form add a few contacts (measured 4.01..4.31).
    EXPECT_GE(fbar, 3.98);
    EXPECT_LE(fbar, 4.35);
}

TEST(DepositionProperties, PaperPolydisperseAndBidisperseCases) {
    for (int s = 1; s <= 2; ++s) {
        DepositionOptions o;
        o.box = {512, 512};
        o.seed = static_cast<std::uint64_t>(s);
        o.radii = RadiusDistribution::uniform(3.0, 7.0);
        Deposition u(o);
        u.compute();
        EXPECT_NEAR(u.packing().packing_fraction(), 0.80, 0.02);
        o.radii = RadiusDistribution::mixture({3.5, 7.0}, {0.7, 0.3});
        Deposition b(o);
        b.compute();
        const Packing& p = b.packing();
        EXPECT_NEAR(p.packing_fraction(), 0.80, 0.02);
        const ContactGraph g = ContactGraph::build(p, 3.5e-6);
        const CoordinationStats in = coordination_stats(g.coordination(), interior_mask(p, 4.0));
        EXPECT_NEAR(in.mean, 4.0, 0.08);
        EXPECT_GE(in.min, 2u);
        EXPECT_LE(in.max, 8u);
    }
}

TEST(DepositionProperties, SameSeedSameDiscsDifferentSeedDifferentDiscs) {
    DepositionOptions o;
    o.box = {100, 100};
    o.radii = RadiusDistribution::uniform(1, 3);
    Deposition a(o), b(o);
    a.compute();
    b.compute();
    EXPECT_EQ(a.packing().x, b.packing().x);
    EXPECT_EQ(a.packing().y, b.packing().y);
    EXPECT_EQ(a.packing().r, b.packing().r);
    o.seed = 2;
    Deposition c(o);
    c.compute();
    EXPECT_NE(a.packing().x, c.packing().x);
}

TEST(DepositionProperties, StopsAtTheRequestedCountAndAfterKDiscards) {
    DepositionOptions o;
    o.box = {100, 100};
    o.radii = RadiusDistribution::mono(2);
    o.count = 50;
    Deposition a(o);
    a.compute();
    EXPECT_EQ(a.packing().size(), 50u);
    EXPECT_EQ(a.stats().attempts, 50u);
    o.count = 0;
    o.max_failures = 7;
    Deposition b(o);
    b.compute();
    EXPECT_GE(b.stats().discards, 7u);
    EXPECT_EQ(b.stats().attempts, b.packing().size() + b.stats().discards);
    for (std::size_t i = 0; i < b.packing().size(); ++i) EXPECT_LE(b.packing().y[i] + 2, 100.0);
}

TEST(DepositionProperties, SetOverlapPackingsAreValidUnderTheirOwnRule) {
    for (double neck : {0.2, 0.45}) {
        for (std::uint64_t s = 1; s <= 5; ++s) {
            DepositionOptions o;
            o.box = {60, 60};
            o.radii = s % 2 ? RadiusDistribution::mono(1.0) : RadiusDistribution::uniform(0.6, 1.2);
            o.seed = s;
            o.neck = neck;
            Deposition d(o);
            d.compute();
            const Packing& p = d.packing();
            const ContactGraph g = ContactGraph::build(p, 1e-6, neck);
            ValidationOptions vo;
            vo.eps = 1e-6;
            vo.neck = neck;
            const ValidationReport with_neck = validate(p, g, vo);
            for (const auto& c : with_neck.checks)
                EXPECT_EQ(c.failures, 0u) << "neck " << neck << " seed " << s << ": " << c.name;
            // Judged as hard discs the same packing overlaps.
            vo.neck = 0.0;
            const ValidationReport hard = validate(p, g, vo);
            bool overlap_failed = false;
            for (const auto& c : hard.checks)
                if (c.name == "overlap") overlap_failed = c.failures > 0;
            EXPECT_TRUE(overlap_failed) << "neck " << neck << " seed " << s;
            // Overlaps raise the number of discs above the hard-disc packing's.
            DepositionOptions h = o;
            h.neck = 0.0;
            Deposition hd(h);
            hd.compute();
            EXPECT_GT(p.size(), hd.packing().size());
        }
    }
}

namespace {

/// SPEC section 5 checked by brute force over all pairs, written out here
/// without the library's validator or contact search: every disc inside the
/// box, no two overlapping, every disc on the floor or held up by two earlier
/// supports (discs or a side wall) whose contact normals have gravity in
/// their cone, and the graph exactly the pairs within r_i + r_j + eps and the
/// walls within eps.
void expect_valid_by_brute_force(const Packing& p, const ContactGraph& g, double eps, const std::string& what) {
    const std::size_t n = p.size();
    const double tol = 1e-9 * p.max_radius();
    const double L = p.box.width, H = p.box.height;
    std::vector<Edge> edges;
    std::size_t failures = 0;
    for (std::size_t i = 0; i < n && failures < 10; ++i) {
        const double x = p.x[i], y = p.y[i], r = p.r[i];
        if (x - r < -tol || x + r > L + tol || y - r < -tol || y + r > H + tol) {
            ADD_FAILURE() << what << ": disc " << i + 1 << " at (" << x << ", " << y << ") r " << r << " not inside";
            ++failures;
        }
        struct Normal {
            double x, y;
        };
        std::vector<Normal> below;  // normals of the earlier supports, pointing at disc i
        for (std::size_t j = 0; j < i; ++j) {
            const double d = std::hypot(x - p.x[j], y - p.y[j]);
            if (d < r + p.r[j] - tol) {
                ADD_FAILURE() << what << ": discs " << j + 1 << " and " << i + 1 << " overlap by " << r + p.r[j] - d;
                ++failures;
            }
            if (d <= r + p.r[j] + eps) {
                edges.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
                below.push_back({(x - p.x[j]) / d, (y - p.y[j]) / d});
            }
        }
        const auto node = [&](int k) { return static_cast<std::uint32_t>(n + static_cast<std::size_t>(k)); };
        const bool on_floor = y - r <= eps;
        if (on_floor) edges.push_back({node(0), static_cast<std::uint32_t>(i)});
        if (x - r <= eps) {
            edges.push_back({node(1), static_cast<std::uint32_t>(i)});
            below.push_back({1.0, 0.0});
        }
        if (L - x - r <= eps) {
            edges.push_back({node(2), static_cast<std::uint32_t>(i)});
            below.push_back({-1.0, 0.0});
        }
        if (p.box.has_lid() && H - y - r <= eps) edges.push_back({node(3), static_cast<std::uint32_t>(i)});
        if (on_floor) continue;
        // Up = (0, 1) is a non-negative combination of a support pushing
        // right-up (b) and one pushing left-up (a): a_x < 0 < b_x and
        // b_x a_y - a_x b_y > 0.
        bool held = false;
        for (const Normal& a : below)
            for (const Normal& b : below)
                held |= a.x < 0.0 && b.x > 0.0 && b.x * a.y - a.x * b.y > 0.0;
        if (!held) {
            ADD_FAILURE() << what << ": disc " << i + 1 << " at (" << x << ", " << y << ") r " << r
                          << " is not held up by " << below.size() << " earlier supports";
            ++failures;
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    EXPECT_EQ(g.edges(), edges) << what;
}

}  // namespace

// A radius ratio of 20 (0.5 and 10): small discs fall into the hollows
// between big ones, big ones roll over beds of small ones. Every invariant,
// by the library's validator and by brute force here.
TEST(DepositionProperties, RadiusRatioTwentyIsValid) {
    for (const double small_fraction : {0.9, 0.98}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const std::string what = "mixture 0.5:" + std::to_string(small_fraction) + ",10 seed " + std::to_string(seed);
            DepositionOptions o;
            o.box = {160, 160};
            o.radii = RadiusDistribution::mixture({0.5, 10.0}, {small_fraction, 1.0 - small_fraction});
            o.seed = seed;
            o.max_failures = 300;
            Deposition d(o);
            d.compute();
            const Packing& p = d.packing();
            std::size_t big = 0;
            for (const double r : p.r) big += r == 10.0;
            ASSERT_GT(big, 5u) << what;
            ASSERT_GT(p.size() - big, 500u) << what;
            EXPECT_EQ(d.stats().locked, 0u) << what;
            const double eps = 1e-6 * 0.5;
            const ContactGraph g = ContactGraph::build(p, eps);
            ValidationOptions vo;
            vo.eps = eps;
            vo.radii = &o.radii;
            const ValidationReport rep = validate(p, g, vo);
            EXPECT_EQ(rep.checks.size(), 5u) << what;
            for (const auto& c : rep.checks)
                EXPECT_EQ(c.failures, 0u) << what << ": " << c.name << (c.examples.empty() ? "" : ": " + c.examples[0]);
            expect_valid_by_brute_force(p, g, eps, what);
        }
    }
}
