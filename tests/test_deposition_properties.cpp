// Packings from the exact engine checked with the independent validator over
// many seeds, distributions and box shapes; and the paper's physical figures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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
    int runs = 0;
    for (const Case& c : cases) {
        for (int s = 1; s <= c.seeds; ++s) {
            DepositionOptions o;
            o.box = {c.width, c.height};
            o.radii = c.radii;
            o.seed = static_cast<std::uint64_t>(s);
            o.count = c.count;
            o.max_failures = 200;
            expect_valid(o, c.name + " seed " + std::to_string(s));
            ++runs;
        }
    }
    EXPECT_GE(runs, 200);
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
