// ReachableFloor (streaming/reachable_floor.hpp): hand cases with exact
// expectations (layers of touching discs and spheres, gaps, a cave, periodic
// seams), monotonicity, the rules applied by brute force on random balls,
// and the property that matters: poured with the real deposition, no
// particle placed after a checkpoint has its centre below the floor found at
// it, and the floor follows the pile. A timing run at the streaming size
// (REACH_TIMING=1) closes the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "pourpack/deposition.hpp"
#include "streaming/reachable_floor.hpp"

using pourpack::Container;
using pourpack::detail::ReachableFloor;

namespace {

const double kOpen = std::numeric_limits<double>::infinity();

Container box_of(int dim, double width, bool periodic, double depth = 0.0) {
    Container b;
    b.dimension = dim;
    b.width = width;
    b.depth = depth;
    b.height = kOpen;
    b.periodic = periodic;
    return b;
}

// Centres (c0, c1, c2: 3D only) and contact radii.
struct Balls {
    std::vector<double> c0, c1, c2, rho;
    void add(double x, double y, double r) { c0.push_back(x), c1.push_back(y), rho.push_back(r); }
    void add(double x, double y, double z, double r) { add(x, y, r), c2.push_back(z); }
    std::size_t size() const { return rho.size(); }
};

double floor_of(const Container& box, const Balls& b, double rho_min = 1.0, double voxel = 0.25) {
    ReachableFloor f(box, rho_min, voxel);
    return f.update(b.size(), b.c0.data(), b.c1.data(), b.c2.empty() ? nullptr : b.c2.data(), b.rho.data());
}

// Touching discs of radius 1 at x = x0, x0 + 2, ... below x_end, at height y.
Balls row_of_discs(double x0, double x_end, double y) {
    Balls b;
    for (double x = x0; x < x_end; x += 2.0) b.add(x, y, 1.0);
    return b;
}

const double kVoxels[] = {0.7, 0.25, 0.1};

TEST(ReachableFloor, EmptyBoxAndNothingBlocked) {
    for (double v : kVoxels) {
        EXPECT_EQ(floor_of(box_of(2, 20, false), Balls{}, 1.0, v), 0.0);
        EXPECT_EQ(floor_of(box_of(3, 12, true), Balls{}, 1.0, v), 0.0);
        Balls dust;  // balls too small to hold a whole voxel block nothing
        for (double x = 0.05; x < 20; x += 0.1) dust.add(x, 3.0, 0.001);
        EXPECT_EQ(floor_of(box_of(2, 20, false), dust, 0.001, v), 0.0) << v;
    }
}

TEST(ReachableFloor, LayerOfDiscs) {
    for (double v : kVoxels) {
        const double f = floor_of(box_of(2, 20, false), row_of_discs(1, 20, 1), 1.0, v);
        EXPECT_GT(f, 1.0) << v;                   // nothing passes below the centres
        EXPECT_LE(f, 1.0 + std::sqrt(3.0)) << v;  // a disc rests in a groove there
    }
}

TEST(ReachableFloor, GapInTheLayerFallsThrough) {
    for (double v : kVoxels) {
        Balls wide = row_of_discs(1, 8, 1);  // 1..7, then a gap of 2.5 (rho_min = 1), 11.5..17.5
        for (double x = 11.5; x < 19; x += 2) wide.add(x, 1, 1);
        EXPECT_EQ(floor_of(box_of(2, 20, false), wide, 1.0, v), 0.0) << v;
        Balls exact = row_of_discs(1, 8, 1);  // the disc at 9 missing: a gap of exactly 2 rho_min
        for (double x = 11; x < 20; x += 2) exact.add(x, 1, 1);
        EXPECT_EQ(floor_of(box_of(2, 20, false), exact, 1.0, v), 0.0) << v;
    }
}

TEST(ReachableFloor, ClosedCaveIsNotReachable) {
    for (double v : kVoxels) {
        const double f = floor_of(box_of(2, 20, false), row_of_discs(1, 20, 10), 1.0, v);
        EXPECT_GT(f, 10.0) << v;
        EXPECT_LE(f, 10.0 + std::sqrt(3.0)) << v;
    }
}

TEST(ReachableFloor, PeriodicSeam) {
    for (double v : kVoxels) {
        // Discs at 2.25 .. 16.25 in L = 18.5: a gap of 2.5 centred on the seam,
        // 1.25 on each side of it (walls there would close it).
        const Balls seam = row_of_discs(2.25, 17, 1);
        EXPECT_EQ(floor_of(box_of(2, 18.5, true), seam, 1.0, v), 0.0) << v;
        EXPECT_GT(floor_of(box_of(2, 18.5, false), seam, 1.0, v), 1.0) << v;
        // Touching across the seam: no gap.
        const double f = floor_of(box_of(2, 20, true), row_of_discs(1, 20, 1), 1.0, v);
        EXPECT_GT(f, 1.0) << v;
        EXPECT_LE(f, 1.0 + std::sqrt(3.0)) << v;
    }
}

// Touching spheres of radius 1 at (x0 + 2i, x0 + 2j, 1) covering an L x L base,
// but for the one at (skip_i, skip_j).
Balls square_layer(double x0, double L, int skip_i = -1, int skip_j = -1) {
    Balls b;
    int i = 0;
    for (double x = x0; x < L; x += 2, ++i) {
        int j = 0;
        for (double y = x0; y < L; y += 2, ++j)
            if (i != skip_i || j != skip_j) b.add(x, y, 1.0, 1.0);
    }
    return b;
}

TEST(ReachableFloor, LayerOfSpheres) {
    // The square hole between four spheres is sqrt(2) from their centres: a
    // voxel's half diagonal must stay below 2 - sqrt(2) to close it.
    for (double v : kVoxels) {
        for (bool periodic : {false, true}) {
            const double f = floor_of(box_of(3, 12, periodic), square_layer(1, 12), 1.0, v);
            EXPECT_GT(f, 1.0) << v << periodic;
            EXPECT_LE(f, 1.0 + std::sqrt(2.0)) << v << periodic;  // a sphere rests in a square hole
            EXPECT_EQ(floor_of(box_of(3, 12, periodic), square_layer(1, 12, 2, 3), 1.0, v), 0.0) << v << periodic;
        }
        // Centres on the seams (x, y = 0, 2, ..): the missing sphere at the
        // corner leaves a hole that only the wrap in both axes opens.
        EXPECT_GT(floor_of(box_of(3, 12, true), square_layer(0, 12), 1.0, v), 1.0) << v;
        EXPECT_EQ(floor_of(box_of(3, 12, true), square_layer(0, 12, 0, 0), 1.0, v), 0.0) << v;
        // A depth unlike the width: 12 x 8 covered, then one missing.
        Balls narrow;
        for (double x = 1; x < 12; x += 2)
            for (double y = 1; y < 8; y += 2) narrow.add(x, y, 1, 1);
        EXPECT_GT(floor_of(box_of(3, 12, false, 8), narrow, 1.0, v), 1.0) << v;
        narrow.c2[7] = 30;  // lifted out of the layer: the hole opens
        EXPECT_EQ(floor_of(box_of(3, 12, false, 8), narrow, 1.0, v), 0.0) << v;
    }
}

TEST(ReachableFloor, IncrementalUpdatesNeverLower) {
    // Layers of discs added one by one: each call sees more of them, the floor
    // rises to just above each new layer, and a superset never lowers it.
    const Container box = box_of(2, 20, false);
    ReachableFloor f(box, 1.0, 0.25);
    Balls all;
    double last = 0.0;
    for (int layer = 0; layer < 6; ++layer) {
        const Balls row = row_of_discs(1, 20, 1 + layer * 2.0);
        for (std::size_t i = 0; i < row.size(); ++i) all.add(row.c0[i], row.c1[i], 1.0);
        const double got = f.update(all.size(), all.c0.data(), all.c1.data(), nullptr, all.rho.data());
        EXPECT_GE(got, last);
        EXPECT_EQ(got, f.floor());
        EXPECT_GT(got, 1 + layer * 2.0);
        EXPECT_GE(got, floor_of(box, all) - 1e-12);  // the incremental floor never falls below the fresh one
        // A fresh floor of a subset is no higher.
        EXPECT_LE(floor_of(box, row), floor_of(box, all));
        last = got;
        // The same call again changes nothing.
        EXPECT_EQ(f.update(all.size(), all.c0.data(), all.c1.data(), nullptr, all.rho.data()), got);
    }
}

// The rules applied by brute force: every voxel against every ball image
// (blocked iff wholly inside one, or wholly in a wall slab), then a
// breadth-first fill through the 26 (8) neighbours; the floor of a fresh
// ReachableFloor must be the same, to the bit, on random boxes and balls.
double brute_force_floor(const Container& box, double rho_min, double voxel, const Balls& balls) {
    const bool d3 = box.dimension == 3;
    const double depth = d3 ? (box.depth > 0 ? box.depth : box.width) : 1.0;
    const int n0 = static_cast<int>(std::ceil(box.width / voxel));
    const int n1 = d3 ? static_cast<int>(std::ceil(depth / voxel)) : 1;
    const double h0 = box.width / n0, h1 = depth / n1, margin = 1e-6 * rho_min;
    const std::vector<double>& up = d3 ? balls.c2 : balls.c1;
    double top = 0.0;
    for (std::size_t i = 0; i < balls.size(); ++i) top = std::max(top, up[i] + balls.rho[i] + rho_min - margin);
    if (top == 0.0) return 0.0;
    const int layers = static_cast<int>(std::floor(top / voxel)) + 2;
    const int slab0 = box.periodic ? 0 : static_cast<int>(std::floor((rho_min - margin) / h0));
    const int slab1 = box.periodic || !d3 ? 0 : static_cast<int>(std::floor((rho_min - margin) / h1));
    const auto far = [](double c, int i, double h) { return std::max(std::abs(c - i * h), std::abs(c - (i + 1) * h)); };
    std::vector<int> state(static_cast<std::size_t>(layers) * n1 * n0);  // 0 free, 1 blocked, 2 reached
    const auto at = [&](int k, int b, int a) -> int& { return state[(static_cast<std::size_t>(k) * n1 + b) * n0 + a]; };
    for (int k = 0; k < layers; ++k)
        for (int b = 0; b < n1; ++b)
            for (int a = 0; a < n0; ++a) {
                bool blocked = a < slab0 || a >= n0 - slab0 || b < slab1 || b >= n1 - slab1;
                const int images = box.periodic ? 2 : 0;
                for (std::size_t i = 0; i < balls.size() && !blocked; ++i)
                    for (int s0 = -images; s0 <= images; ++s0)
                        for (int s1 = d3 ? -images : 0; s1 <= (d3 ? images : 0); ++s1) {
                            const double R = balls.rho[i] + rho_min - margin;
                            const double dx = far(balls.c0[i] + s0 * box.width, a, h0), dz = far(up[i], k, voxel);
                            const double dy = d3 ? far(balls.c1[i] + s1 * depth, b, h1) : 0.0;
                            blocked = blocked || dx * dx + dy * dy + dz * dz <= R * R;
                        }
                at(k, b, a) = blocked;
            }
    std::vector<std::array<int, 3>> queue;
    for (int b = 0; b < n1; ++b)
        for (int a = 0; a < n0; ++a)
            if (at(layers - 1, b, a) == 0) at(layers - 1, b, a) = 2, queue.push_back({layers - 1, b, a});
    int lowest = layers - 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const auto [k, b, a] = queue[q];
        lowest = std::min(lowest, k);
        for (int dk = -1; dk <= 1; ++dk)
            for (int db = -1; db <= 1; ++db)
                for (int da = -1; da <= 1; ++da) {
                    const int kk = k + dk, bb = (b + db + n1) % n1, aa = (a + da + n0) % n0;
                    const bool off = (!box.periodic && (a + da < 0 || a + da >= n0 || b + db < 0 || b + db >= n1)) ||
                                     (!d3 && db != 0);
                    if (kk < 0 || kk >= layers || off || at(kk, bb, aa) != 0) continue;
                    at(kk, bb, aa) = 2;
                    queue.push_back({kk, bb, aa});
                }
    }
    return lowest * voxel;
}

TEST(ReachableFloor, SameAsBruteForce) {
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int raised = 0;
    for (int t = 0; t < 400; ++t) {
        const int dim = 2 + t % 2;
        const double width = 1.5 + 8 * u(gen);
        const Container box = box_of(dim, width, (t / 2) % 2 == 1, dim == 3 && u(gen) < 0.7 ? 1.5 + 8 * u(gen) : 0);
        const double depth = box.depth > 0 ? box.depth : box.width;
        const double rho_min = 0.3 + 0.7 * u(gen), voxel = 0.15 + 0.6 * u(gen);
        Balls balls;
        for (int i = static_cast<int>(u(gen) * (dim == 3 ? 60 : 25)); i > 0; --i) {
            const double x = box.width * u(gen) * 0.9999, r = rho_min * (0.5 + 1.5 * u(gen));
            if (dim == 3) balls.add(x, depth * u(gen) * 0.9999, 3 * u(gen), r);
            else balls.add(x, 3 * u(gen), r);
        }
        const double want = brute_force_floor(box, rho_min, voxel, balls);
        EXPECT_EQ(floor_of(box, balls, rho_min, voxel), want) << "case " << t;
        raised += want > 0;
    }
    EXPECT_GT(raised, 100);  // the cases are not all trivial
}

// The property: pour, and at every checkpoint k the floor of particles
// [0, k) is below every later centre, and follows the pile.
struct Pour {
    const char* name;
    int dim;
    double width;
    bool periodic;
    double rmin, rmax;
    std::uint64_t count;
    double voxel;  // in units of rmin
};

class ReachableFloorPour : public ::testing::TestWithParam<Pour> {};

TEST_P(ReachableFloorPour, LaterCentresStayAboveTheFloor) {
    const Pour& c = GetParam();
    pourpack::DepositionOptions o;
    o.box = box_of(c.dim, c.width, c.periodic);
    o.box.depth = c.dim == 3 ? c.width : 0.0;
    o.radii = c.rmin == c.rmax ? pourpack::RadiusDistribution::mono(c.rmax)
                               : pourpack::RadiusDistribution::uniform(c.rmin, c.rmax);
    o.count = c.count;
    o.seed = 7;
    o.neck = 0.0;
    pourpack::Deposition dep(o);
    dep.compute();
    const pourpack::Packing& p = dep.packing();
    ASSERT_EQ(p.size(), c.count);
    const std::vector<double>& h = p.height();

    std::vector<double> later_min(p.size() + 1, kOpen);  // min height over [k, n)
    for (std::size_t k = p.size(); k-- > 0;) later_min[k] = std::min(later_min[k + 1], h[k]);

    ReachableFloor floor(p.box, o.radii.rmin(), c.voxel * o.radii.rmin());
    const std::size_t step = 1000;
    double highest = 0.0, slowest = 0.0;  // highest centre of [0, k); the slowest call (s)
    double f = 0.0;
    for (std::size_t k = step; k <= p.size(); k += step) {
        for (std::size_t i = k - step; i < k; ++i) highest = std::max(highest, h[i]);
        const auto t0 = std::chrono::steady_clock::now();
        f = floor.update(k, p.x.data(), p.y.data(), c.dim == 3 ? p.z.data() : nullptr, p.r.data());
        slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ASSERT_GE(later_min[k], f) << "checkpoint " << k;
        if (k < p.size()) {
            EXPECT_LT(later_min[k] - f, 4 * c.rmax) << "checkpoint " << k;  // close to the truth
        }
    }
    std::printf("%s: floor %.2f, highest centre %.2f (%.1f Rmax below), slowest update %.1f ms\n", c.name, f,
                highest, (highest - f) / c.rmax, 1e3 * slowest);
    // The surface of a pile this narrow is rough: its lowest dip lies up to
    // ~18 Rmax below the highest centre (2D, measured).
    EXPECT_GT(f, highest - 15 * c.rmax);
}

INSTANTIATE_TEST_SUITE_P(
    Piles, ReachableFloorPour,
    ::testing::Values(Pour{"discs_walls", 2, 60, false, 1, 1, 20000, 0.25},
                      Pour{"discs_periodic", 2, 60, true, 1, 1, 20000, 0.25},
                      Pour{"discs_walls_coarse", 2, 60, false, 1, 1, 20000, 0.7},
                      Pour{"discs_poly_walls", 2, 60, false, 0.5, 1, 20000, 0.25},
                      Pour{"discs_poly_periodic", 2, 60, true, 0.5, 1, 20000, 0.25},
                      Pour{"spheres_walls", 3, 12, false, 1, 1, 8000, 0.25},
                      Pour{"spheres_periodic", 3, 12, true, 1, 1, 8000, 0.25},
                      Pour{"spheres_poly_periodic", 3, 12, true, 0.6, 1, 8000, 0.25}),
    [](const ::testing::TestParamInfo<Pour>& info) { return std::string(info.param.name); });

// A base too wide for a layer of voxels (a box 1e12 wide) is refused up
// front, never converted out of range: the stream then does not evict.
TEST(ReachableFloor, ABaseTooWideIsRefused) {
    pourpack::Container wide;
    wide.width = 1e12;
    wide.height = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(ReachableFloor::fits(wide, 0.7));
    EXPECT_THROW(ReachableFloor(wide, 1.0, 0.7), std::invalid_argument);
    pourpack::Container fine;
    fine.width = 2000.0;
    EXPECT_TRUE(ReachableFloor::fits(fine, 0.7));
}

}  // namespace
