// PackingAnalysis on hand-built packings whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"

using namespace pourpack;

namespace {

AnalysisResult analyse(const Packing& p, AnalysisOptions o = {}) {
    PackingAnalysis a(o);
    a.compute(p, ContactGraph::build(p, 1e-9));
    return a.result();
}

Packing square_lattice(int cols, int rows, double r) {
    Packing p;
    p.box = {2.0 * r * cols, 2.0 * r * rows};
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) p.push_back((2 * i + 1) * r, (2 * j + 1) * r, r);
    return p;
}

Packing hexagonal_patch(int cols, int rows, double r) {
    Packing p;
    p.box = {2.0 * r * cols + r, 1e3};
    const double dy = std::sqrt(3.0) * r;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) p.push_back((2 * i + 1 + (j % 2)) * r, r + j * dy, r);
    return p;
}

}  // namespace

TEST(PackingAnalysis, ThreeDiscsOnTheFloor) {
    Packing p;
    p.box = {20, 10};
    p.push_back(1, 1, 1);   // touches the left wall
    p.push_back(3, 1, 1);
    p.push_back(5, 1, 1);
    const AnalysisResult a = analyse(p);
    EXPECT_EQ(a.n, 3u);
    EXPECT_NEAR(a.packing_fraction, 3 * std::numbers::pi / 200, 1e-15);
    EXPECT_EQ(a.coordination_all.histogram, (std::map<std::uint32_t, std::size_t>{{1, 2}, {2, 1}}));
    EXPECT_NEAR(a.coordination_all.mean, 4.0 / 3.0, 1e-15);
    EXPECT_EQ(a.coordination_all.min, 1u);
    EXPECT_EQ(a.coordination_all.max, 2u);
    EXPECT_EQ(a.wall_contacts, (WallCounts{3, 1, 0, 0, 0, 0}));
    EXPECT_EQ(a.interior_n, 0u);  // all within 4 Rmax of the floor
    EXPECT_FALSE(a.polydisperse);
    EXPECT_TRUE(a.by_radius.empty());
}

TEST(PackingAnalysis, SquareLatticeHasFourNeighboursAndPiOverFour) {
    const Packing p = square_lattice(30, 30, 1.0);
    const AnalysisResult a = analyse(p);
    EXPECT_EQ(a.coordination.min, 4u);
    EXPECT_EQ(a.coordination.max, 4u);
    EXPECT_DOUBLE_EQ(a.coordination.std, 0.0);
    // Window edges at 4R from the walls and below the top row's top fall on
    // cell boundaries of the lattice, so the interior fraction is exactly pi/4.
    EXPECT_NEAR(a.packing_fraction_interior, std::numbers::pi / 4, 1e-12);
    EXPECT_NEAR(a.packing_fraction, std::numbers::pi / 4, 1e-12);
    EXPECT_EQ(a.interior_n, 26u * 26u);  // centres 5..55 of 1..59 in both directions
    EXPECT_EQ(a.wall_contacts, (WallCounts{30, 30, 30, 0, 0, 30}));
}

TEST(PackingAnalysis, HexagonalPatchHasSixNeighboursInside) {
    const Packing p = hexagonal_patch(30, 30, 1.0);
    const AnalysisResult a = analyse(p);
    ASSERT_GT(a.interior_n, 200u);
    EXPECT_EQ(a.coordination.histogram, (std::map<std::uint32_t, std::size_t>{{6, a.interior_n}}));
    EXPECT_DOUBLE_EQ(a.coordination.mean, 6.0);
    EXPECT_LT(a.coordination_all.min, 6u);  // edges of the patch
    // The interior window of a hexagonal packing: pi / (2 sqrt 3) = 0.9069, up
    // to the window's cut through the rows.
    EXPECT_NEAR(a.packing_fraction_interior, std::numbers::pi / (2 * std::sqrt(3.0)), 0.01);
}

TEST(PackingAnalysis, ProfilesAddUpToTheDiscAreaAndShowTheWallLayer) {
    const Packing p = square_lattice(20, 20, 1.0);
    AnalysisOptions o;
    o.profile_bin = 0.5;
    const AnalysisResult a = analyse(p, o);
    ASSERT_FALSE(a.profiles.empty());
    const double L = p.box.width, y_top = a.window[3];
    double area = 0.0;
    for (const ProfileBin& b : a.profiles) {
        const double band = std::max(0.0, L - 2 * b.d_lo) * std::max(0.0, y_top - b.d_lo) -
                            std::max(0.0, L - 2 * b.d_hi) * std::max(0.0, y_top - b.d_hi);
        area += b.packing_fraction * band;
    }
    double want = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        want += disc_rectangle_area(p.x[i], p.y[i], p.r[i], 0, L, 0, y_top);
    EXPECT_NEAR(area, want, 1e-9 * want);
    // The first band [0, R/2) against the walls holds only caps of height R/2,
    // one per 2R of wall: (pi/3 - sqrt(3)/4) / 1 (the corners aside).
    EXPECT_NEAR(a.profiles[0].packing_fraction, std::numbers::pi / 3 - std::sqrt(3.0) / 4, 0.01);
    // Centres lie at distance R, 3R, 5R ... from the nearest wall.
    EXPECT_EQ(a.profiles[0].count, 0u);
    EXPECT_EQ(a.profiles[1].count, 0u);
    EXPECT_EQ(a.profiles[3].count, 0u);
    // The wall layer: three disc neighbours each, two in the two floor corners.
    ASSERT_GT(a.profiles[2].count, 0u);
    EXPECT_GT(a.profiles[2].mean_coordination, 2.9);
    EXPECT_LT(a.profiles[2].mean_coordination, 3.0);
    EXPECT_DOUBLE_EQ(a.profiles[6].mean_coordination, 4.0);
}

TEST(PackingAnalysis, ByRadiusForAMixtureUsesItsRadii) {
    // A square lattice of big discs with a small disc in every hole.
    Packing p;
    const double R = 1.0, r = std::sqrt(2.0) - 1.0;
    p.box = {40, 40};
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i) p.push_back(1 + 2 * i, 1 + 2 * j, R);
    for (int j = 0; j < 19; ++j)
        for (int i = 0; i < 19; ++i) p.push_back(2 + 2 * i, 2 + 2 * j, r);
    const AnalysisResult a = analyse(p);
    ASSERT_TRUE(a.polydisperse);
    ASSERT_EQ(a.by_radius.size(), 2u);
    EXPECT_DOUBLE_EQ(a.by_radius[0].r_lo, r);
    EXPECT_DOUBLE_EQ(a.by_radius[1].r_lo, R);
    EXPECT_NEAR(a.by_radius[0].mean_coordination, 4.0, 1e-12);  // a small disc touches four big ones
    EXPECT_NEAR(a.by_radius[1].mean_coordination, 8.0, 1e-12);  // a big one: four big, four small
    EXPECT_EQ(a.by_radius[0].count + a.by_radius[1].count, a.interior_n);
}
