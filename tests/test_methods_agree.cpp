// The paper's stepped method (a reference, independent code) and the exact
// event-driven engine agree: the exact method is the dy -> 0 limit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pourpack/contacts.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/deposition.hpp"

using namespace pourpack;

namespace {

Packing pour(Method m, RadiusDistribution radii, std::uint64_t seed, double L, double H, std::uint64_t count,
             double dy = 0.0) {
    DepositionOptions o;
    o.box = {L, H};
    o.radii = radii;
    o.seed = seed;
    o.count = count;
    o.method = m;
    o.dy = dy;
    Deposition d(o);
    d.compute();
    return d.packing();
}

struct Figures {
    double eta;
    double fbar;
};

Figures figures(const Packing& p) {
    const ContactGraph g = ContactGraph::build(p, 1e-6 * p.min_radius());
    return {p.packing_fraction(), coordination_stats(g.coordination(), interior_mask(p, 4.0)).mean};
}

}  // namespace

TEST(MethodsAgree, FirstDiscsOfTheSameStreamLandAtTheSamePlaces) {
    const double dy = 0.002;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const RadiusDistribution radii = RadiusDistribution::uniform(3, 7);
        const Packing e = pour(Method::Exact, radii, seed, 512, 2000, 150);
        const Packing s = pour(Method::Step, radii, seed, 512, 2000, 150, dy);
        ASSERT_EQ(e.size(), s.size());
        std::size_t agree = 0, first_miss = e.size();
        for (std::size_t i = 0; i < e.size(); ++i) {
            ASSERT_EQ(e.r[i], s.r[i]);  // same stream, same radii
            const double d = std::hypot(e.x[i] - s.x[i], e.y[i] - s.y[i]);
            if (d <= 10 * dy) ++agree;
            else if (first_miss == e.size()) first_miss = i;
        }
        EXPECT_GE(first_miss, 30u) << "seed " << seed;
        EXPECT_GE(agree, e.size() * 9 / 10) << "seed " << seed;
    }
}

TEST(MethodsAgree, SamePackingFractionAndCoordinationStatistics) {
    // Paper box, three seeds each: the ensemble means agree within the
    // seed-to-seed scatter.
    for (const RadiusDistribution& radii : {RadiusDistribution::mono(7), RadiusDistribution::uniform(3, 7)}) {
        Figures e{0, 0}, s{0, 0};
        const int seeds = 3;
        for (int k = 1; k <= seeds; ++k) {
            const Figures fe = figures(pour(Method::Exact, radii, static_cast<std::uint64_t>(k), 512, 512, 0));
            const Figures fs = figures(pour(Method::Step, radii, static_cast<std::uint64_t>(k), 512, 512, 0, 0.03));
            e.eta += fe.eta / seeds;
            e.fbar += fe.fbar / seeds;
            s.eta += fs.eta / seeds;
            s.fbar += fs.fbar / seeds;
        }
        EXPECT_NEAR(e.eta, s.eta, 0.01) << radii.describe();
        EXPECT_NEAR(e.fbar, s.fbar, 0.12) << radii.describe();
    }
}

// Equal discs in a narrow box, 100 one after another: with the same stream
// of radii, drop points and coins, every disc comes to rest where the exact
// engine puts it, within 3 steps dy (the stepped method's promise) -- in fact
// within 1e-8 R, whatever dy, because the stepped method ends every segment
// by bisecting the step that first overlaps; a larger difference means the
// two took different decisions. The widths 4.7R and 4.9R are not multiples
// of the hexagonal rows' spacing: in a box exactly 5R wide the crystal that
// equal discs form touches both walls, a rolling disc meets a wall and a
// second disc at the same point (to 1e-7), the two engines break that tie
// differently, and the difference grows by orders of magnitude per layer:
// of seeds 1..20 at 5R, twelve agree to 1e-9 R and seven end 0.04 R to 3.9 R
// apart by disc 100 (both packings valid).
TEST(MethodsAgree, EqualDiscsInANarrowBoxAgreeDiscByDisc) {
    const double R = 1.0, dy = 0.01;
    for (const double width : {4.7 * R, 4.9 * R}) {
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            const RadiusDistribution radii = RadiusDistribution::mono(R);
            const Packing e = pour(Method::Exact, radii, seed, width, 1e6, 100);
            const Packing s = pour(Method::Step, radii, seed, width, 1e6, 100, dy);
            ASSERT_EQ(e.size(), 100u);
            ASSERT_EQ(s.size(), 100u);
            double worst = 0.0;
            std::size_t worst_disc = 0;
            for (std::size_t i = 0; i < e.size(); ++i) {
                const double d = std::hypot(e.x[i] - s.x[i], e.y[i] - s.y[i]);
                if (d > worst) {
                    worst = d;
                    worst_disc = i + 1;
                }
            }
            const std::string where = "width " + std::to_string(width) + " seed " + std::to_string(seed) + ": disc " +
                                      std::to_string(worst_disc) + " of 100 is " + std::to_string(worst) +
                                      " from the exact engine's";
            EXPECT_LE(worst, 3 * dy) << where;
            EXPECT_LE(worst, 1e-8 * R) << where;
            EXPECT_GT(e.y.back(), 40 * R) << "a column, not a layer";
        }
    }
}
