// PackingAnalysis on hand-built packings whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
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

// ---- 3D ------------------------------------------------------------------------

namespace {

Packing cubic_lattice(int n, double r, bool periodic = false) {
    Packing p;
    p.box = Container{2.0 * r * n, 2.0 * r * n, 2.0 * r * n, 3, periodic};
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) p.push_back((2 * i + 1) * r, (2 * j + 1) * r, (2 * k + 1) * r, r);
    return p;
}

}  // namespace

TEST(SphereBoxVolume, ClosedFormCuts) {
    const double r = 1.3, v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double c[3] = {0.0, 0.0, 0.0};
    auto in = [&](double x0, double x1, double y0, double y1, double z0, double z1) {
        const double lo[3] = {x0, y0, z0}, hi[3] = {x1, y1, z1};
        return sphere_box_volume(c, r, lo, hi);
    };
    EXPECT_NEAR(in(-9, 9, -9, 9, -9, 9), v, 1e-15 * v);
    EXPECT_NEAR(in(0, 9, -9, 9, -9, 9), v / 2, 1e-13 * v);  // a face through the centre
    EXPECT_NEAR(in(0, 9, 0, 9, -9, 9), v / 4, 1e-13 * v);   // an edge
    EXPECT_NEAR(in(0, 9, 0, 9, 0, 9), v / 8, 1e-13 * v);    // a corner
    // A cap cut off by a side plane x = r - h: pi h^2 (3r - h) / 3, the same
    // as the closed form for the plane z = r - h.
    for (const double h : {0.01, 0.4, 1.0, 2.2}) {
        const double cap = std::numbers::pi * h * h * (3 * r - h) / 3;
        EXPECT_NEAR(in(r - h, 9, -9, 9, -9, 9), cap, 1e-12 * v) << h;
        EXPECT_NEAR(in(-9, 9, -9, 9, r - h, 9), cap, 1e-13 * v) << h;
        EXPECT_NEAR(in(-9, 9, r - h, 9, -9, 9), cap, 1e-12 * v) << h;
    }
    // Two side cuts and two height cuts: the eight octant boxes add up to the sphere.
    const double cut[3] = {0.3, -0.7, 0.55};
    double sum = 0.0;
    for (int m = 0; m < 8; ++m) {
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            const bool upper = (m >> a) & 1;
            lo[a] = upper ? cut[a] : -9.0;
            hi[a] = upper ? 9.0 : cut[a];
        }
        sum += sphere_box_volume(c, r, lo, hi);
    }
    EXPECT_NEAR(sum, v, 1e-12 * v);
    EXPECT_EQ(in(2, 3, -9, 9, -9, 9), 0.0);
}

TEST(SphereBoxVolume, LensVolume) {
    // Two unit spheres at distance d: pi (4 + d) (2 - d)^2 / 12.
    for (const double d : {0.5, 1.0, 1.9})
        EXPECT_NEAR(lens_volume(1, 1, d), std::numbers::pi * (4 + d) * (2 - d) * (2 - d) / 12, 1e-14);
    EXPECT_EQ(lens_volume(1, 2, 3.0), 0.0);
    EXPECT_NEAR(lens_volume(1, 3, 0.5), 4.0 / 3.0 * std::numbers::pi, 1e-14);  // the small one inside
}

TEST(PackingAnalysis3D, CubicLatticeHasSixNeighboursAndPiOverSix) {
    const Packing p = cubic_lattice(12, 1.0);
    const AnalysisResult a = analyse(p);
    EXPECT_EQ(a.dimension, 3);
    EXPECT_NEAR(a.packing_fraction, std::numbers::pi / 6, 1e-12);
    // Window planes at 4R from the walls and the top fall between cells.
    EXPECT_NEAR(a.packing_fraction_interior, std::numbers::pi / 6, 1e-12);
    EXPECT_EQ(a.coordination.min, 6u);
    EXPECT_EQ(a.coordination.max, 6u);
    EXPECT_EQ(a.interior_n, 8u * 8u * 8u);  // centres 5..19 of 1..23 along each axis
    EXPECT_EQ(a.wall_contacts, (WallCounts{144, 144, 144, 144, 144, 144}));
    EXPECT_NEAR(a.window[4], 4.0, 1e-12);
    EXPECT_NEAR(a.window[5], 20.0, 1e-12);
    // The bands weighted by their volumes add up to the region below the
    // window's top, which holds ten whole layers: pi/6 of it.
    ASSERT_FALSE(a.profiles.empty());
    auto region = [](double d) { return std::max(0.0, 24 - 2 * d) * std::max(0.0, 24 - 2 * d) * std::max(0.0, 20 - d); };
    double volume = 0.0;
    for (const ProfileBin& b : a.profiles) volume += b.packing_fraction * (region(b.d_lo) - region(b.d_hi));
    EXPECT_NEAR(volume / region(0), std::numbers::pi / 6, 1e-12);
}

TEST(PackingAnalysis3D, PeriodicLatticeHasNoSideWallsAndAWholeWindow) {
    Packing p = cubic_lattice(12, 1.0, true);
    const AnalysisResult a = analyse(p);
    EXPECT_TRUE(a.periodic);
    EXPECT_EQ(a.coordination.min, 6u);  // neighbours across the boundary count
    // Only the floor and the top layers miss a neighbour (the one beyond them).
    EXPECT_EQ(a.coordination_all.histogram, (std::map<std::uint32_t, std::size_t>{{5, 288}, {6, 1440}}));
    EXPECT_EQ(a.wall_contacts, (WallCounts{144, 0, 0, 0, 0, 144}));
    EXPECT_EQ(a.window[0], 0.0);
    EXPECT_EQ(a.window[1], 24.0);
    EXPECT_NEAR(a.packing_fraction_interior, std::numbers::pi / 6, 1e-12);
    EXPECT_EQ(a.interior_n, 12u * 12u * 8u);
    // Shift the lattice by half a cell across the x seam: the spheres cut by
    // it wrap around, and nothing changes.
    for (double& x : p.x) x = std::fmod(x + 1.0, 24.0);
    const AnalysisResult b = analyse(p);
    EXPECT_NEAR(b.packing_fraction_interior, std::numbers::pi / 6, 1e-12);
    EXPECT_EQ(b.coordination.min, 6u);
}
