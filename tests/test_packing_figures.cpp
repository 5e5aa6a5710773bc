// summary.json's figures without the whole packing (packing_figures.hpp):
// - StreamedFigures, fed as a streamed pour would (every particle arrives,
//   the deepest are finalised at checkpoints, finish() gets the rest), gives
//   packing_figures() of the whole packing exactly, in 2D and 3D, walled and
//   periodic, open and with a lid, mono, uniform and two-size radii, zone 4
//   and 1, while finalising most particles, and on wide bases more with the
//   candidate final layouts' bound than with the fine sub-cells' alone;
// - the shared top surface and interior test on hand-made packings.
#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <vector>

#include "pourpack/coordination.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/packing_figures.hpp"

using namespace pourpack;

namespace {

const double kOpen = std::numeric_limits<double>::infinity();

enum class Radii { Mono, Uniform, Mixture };

struct Case {
    const char* name;
    int dim;
    double width, depth, height;  // height: +inf for an open top
    bool periodic;
    Radii radii;
    std::uint64_t count;  // 0: fill the lidded box
    double zone;
    // The accumulator is told rmax * this: a loose bound leaves the
    // particles near a wall to finish() (its side list).
    double rmax_factor = 1.0;
};

DepositionOptions options_of(const Case& c) {
    DepositionOptions o;
    o.box = pourpack::Container{c.width, c.height, c.depth, c.dim, c.periodic};
    o.radii = c.radii == Radii::Mono      ? RadiusDistribution::mono(1.0)
              : c.radii == Radii::Uniform ? RadiusDistribution::uniform(0.5, 1.0)
                                          : RadiusDistribution::mixture({0.5, 1.0}, {0.6, 0.4});
    o.count = c.count;
    o.seed = 7;
    o.max_failures = 200;
    return o;
}

void expect_same(const CoordinationStats& a, const CoordinationStats& b, const char* what, const char* name) {
    EXPECT_EQ(a.count, b.count) << what << ' ' << name;
    EXPECT_EQ(a.mean, b.mean) << what << ' ' << name;
    EXPECT_EQ(a.min, b.min) << what << ' ' << name;
    EXPECT_EQ(a.max, b.max) << what << ' ' << name;
}

// A streamed pour's figures of packing p (graph g, coordinations f):
// every particle arrives, the deepest are finalised every 500 arrivals,
// finish() gets the rest.
struct StreamRun {
    PackingFigures figures;
    std::size_t done = 0, side_list = 0;
    double fraction = 0.0;
};

StreamRun stream(const Packing& p, const ContactGraph& g, const std::vector<std::uint32_t>& f, const Case& c,
           double rmin, double rmax, bool layouts) {
    StreamedFigures s(p.box, c.zone, rmin, c.rmax_factor * rmax);
    if (!layouts) s.disable_layout_bound();
    const std::size_t n = p.size();
    std::size_t done = 0;
    double centre[3];
    for (std::size_t i = 0; i < n; ++i) {
        p.centre(i, centre);
        s.arrive(centre, p.r[i]);
        if ((i + 1) % 500 != 0) continue;
        for (; done <= i; ++done) {
            p.centre(done, centre);
            if (!s.can_finalise(centre, p.r[done])) break;
            s.finalise(centre, p.r[done], f[done]);
        }
    }
    const double* z = c.dim == 3 ? p.z.data() + done : nullptr;
    StreamRun out;
    out.figures = s.finish(n - done, p.x.data() + done, p.y.data() + done, z, p.r.data() + done, f.data() + done,
                           g.edges().size(), g.wall_contacts());
    out.done = done;
    out.side_list = s.side_list();
    out.fraction = static_cast<double>(done) / static_cast<double>(n);
    EXPECT_EQ(s.finalised(), done);
    return out;
}

void expect_same(const PackingFigures& streamed, const PackingFigures& whole, const char* name) {
    EXPECT_EQ(streamed.n, whole.n) << name;
    EXPECT_EQ(streamed.top, whole.top) << name;
    EXPECT_EQ(streamed.packing_fraction, whole.packing_fraction) << name;
    EXPECT_EQ(streamed.contacts, whole.contacts) << name;
    EXPECT_EQ(streamed.walls, whole.walls) << name;
    expect_same(streamed.all, whole.all, "all", name);
    expect_same(streamed.interior, whole.interior, "interior", name);
    EXPECT_TRUE(streamed == whole) << name;
}

// A case poured, its contacts (the CLI's eps) and the whole packing's figures.
struct Poured {
    explicit Poured(const Case& c) : d(options_of(c)) {
        d.compute();
        g = ContactGraph::build(d.packing(), 1e-6 * d.options().radii.rmin());
        f = g.coordination();
        whole = packing_figures(d.packing(), g, c.zone);
    }
    /// The figures of this pour streamed (layouts: with the candidate-layout bound).
    StreamRun streamed(const Case& c, bool layouts) const {
        return stream(d.packing(), g, f, c, d.options().radii.rmin(), d.options().radii.rmax(), layouts);
    }
    std::size_t size() const { return d.packing().size(); }
    Deposition d;
    ContactGraph g;
    std::vector<std::uint32_t> f;
    PackingFigures whole;
};

class Streamed : public ::testing::TestWithParam<Case> {};

TEST_P(Streamed, GivesTheWholePackingsFigures) {
    const Case& c = GetParam();
    const Poured poured(c);
    const PackingFigures& whole = poured.whole;
    const StreamRun run = poured.streamed(c, true);
    expect_same(run.figures, whole, c.name);

    std::cout << c.name << ": n " << poured.size() << ", finalised " << run.done << " (" << 100.0 * run.fraction
              << "%), side list " << run.side_list << ", interior " << whole.interior.count << '\n';
    EXPECT_GT(run.fraction, 0.5) << c.name;
    if (c.rmax_factor > 1.0) {
        EXPECT_GT(run.side_list, 0u) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Packings, Streamed,
    ::testing::Values(Case{"discs_walls_mono_open_z4", 2, 50, 0, kOpen, false, Radii::Mono, 20000, 4},
                      Case{"discs_periodic_uniform_open_z4", 2, 47, 0, kOpen, true, Radii::Uniform, 20000, 4},
                      Case{"discs_walls_mixture_open_z1", 2, 60, 0, kOpen, false, Radii::Mixture, 20000, 1},
                      Case{"discs_walls_mixture_lid_z1", 2, 40, 0, 500, false, Radii::Mixture, 0, 1},
                      Case{"discs_periodic_mono_lid_z4", 2, 60, 0, 400, true, Radii::Mono, 0, 4},
                      Case{"spheres_walls_mono_open_z4", 3, 10, 10, kOpen, false, Radii::Mono, 8000, 4},
                      Case{"spheres_periodic_uniform_open_z1", 3, 10, 10, kOpen, true, Radii::Uniform, 8000, 1},
                      Case{"spheres_periodic_mixture_lid_z4", 3, 10, 10, 140, true, Radii::Mixture, 0, 4},
                      Case{"spheres_walls_uniform_lid_z1", 3, 12, 9, 120, false, Radii::Uniform, 0, 1},
                      Case{"discs_walls_uniform_open_z4_loose", 2, 40, 0, kOpen, false, Radii::Uniform, 20000, 4, 1.5},
                      Case{"spheres_walls_mixture_open_z1_loose", 3, 10, 10, kOpen, false, Radii::Mixture, 8000, 1, 2}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Wide bases: the candidate final layouts' bound (columns of side >= 2 Rmax,
// each soon holding a new particle) lags the surface less than the fine
// sub-cells' alone, so more is finalised, with the same figures.
class LayoutBound : public ::testing::TestWithParam<Case> {};

TEST_P(LayoutBound, FinalisesMoreWithTheSameFigures) {
    const Case& c = GetParam();
    const Poured poured(c);
    const StreamRun sub = poured.streamed(c, false), both = poured.streamed(c, true);
    expect_same(sub.figures, poured.whole, c.name);
    expect_same(both.figures, poured.whole, c.name);
    std::cout << c.name << ": n " << poured.size() << ", finalised with the sub-cells alone " << sub.done << " ("
              << 100.0 * sub.fraction << "%), with the layouts " << both.done << " (" << 100.0 * both.fraction
              << "%)\n";
    EXPECT_GT(both.done, sub.done) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    WideBases, LayoutBound,
    ::testing::Values(Case{"spheres_walls_mono_20x20_z4", 3, 20, 20, kOpen, false, Radii::Mono, 30000, 4},
                      Case{"spheres_periodic_mono_20x20_z1", 3, 20, 20, kOpen, true, Radii::Mono, 30000, 1},
                      Case{"discs_walls_mono_400_z4", 2, 400, 0, kOpen, false, Radii::Mono, 40000, 4},
                      Case{"discs_periodic_uniform_400_z4", 2, 400, 0, kOpen, true, Radii::Uniform, 40000, 4}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// Nothing finalised (too few particles for the checkpoints) and an empty
// packing: finish() alone gives the figures.
TEST(Streamed, WithoutFinalising) {
    Packing p;
    p.box.width = 10;
    p.box.height = kOpen;
    for (double x : {1.0, 3.0, 5.5}) p.push_back(x, 1.0, 1.0);
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    const std::vector<std::uint32_t> f = g.coordination();
    StreamedFigures s(p.box, 1.0, 1.0, 1.0);
    double c[3];
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.centre(i, c);
        s.arrive(c, p.r[i]);
        EXPECT_FALSE(s.can_finalise(c, p.r[i]));
    }
    EXPECT_TRUE(s.finish(p.size(), p.x.data(), p.y.data(), nullptr, p.r.data(), f.data(), g.edges().size(),
                         g.wall_contacts()) == packing_figures(p, g, 1.0));
    StreamedFigures empty(p.box, 4.0, 1.0, 1.0);
    EXPECT_TRUE(empty.finish(0, nullptr, nullptr, nullptr, nullptr, nullptr, 0, WallCounts{}) ==
                packing_figures(Packing{p.box, {}, {}, {}, {}}, ContactGraph{}, 4.0));
}

// A 10 x 10 square lattice of unit discs in a 20-wide box, its top disc at
// x = 9 taken away: columns of side 2, all 20 high but the dip's (18).
Packing lattice_with_dip() {
    Packing p;
    p.box.width = 20;
    p.box.height = kOpen;
    for (int row = 0; row < 10; ++row)
        for (int col = 0; col < 10; ++col)
            if (!(row == 9 && col == 4)) p.push_back(1.0 + 2.0 * col, 1.0 + 2.0 * row, 1.0);
    return p;
}

TEST(Surface, ColumnsOfAHandMadePacking) {
    const Packing p = lattice_with_dip();
    const TopSurface s = top_surface(p.box, p.max_radius(), p.size(), ParticleArrays::of(p));
    ASSERT_EQ(s.count[0], 10u);
    EXPECT_EQ(s.count[1], 1u);
    EXPECT_EQ(s.side[0], 2.0);
    for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(s.at(k, 0), k == 4 ? 18.0 : 20.0) << k;
    EXPECT_EQ(s.lowest(), 18.0);
    EXPECT_EQ(lowest_surface(p), 18.0);

    // The discs from the dip's bottom on hold every column's top: the same
    // surface, laid out for the whole packing.
    const std::size_t first_top = 84;
    const ParticleArrays top_row{p.size() - first_top, {p.x.data() + first_top, p.y.data() + first_top, nullptr},
                                 p.r.data() + first_top};
    EXPECT_EQ(top_surface(p.box, p.max_radius(), p.size(), top_row).height, s.height);
    // A layout of few particles: at most 4 n + 16 columns.
    EXPECT_EQ(top_surface(p.box, 0.25, 1, top_row).count[0], 20u);

    // Zone 2: not the outer columns or the floor row, at least 2 below the
    // surface within 2 of the centre: rows 3..17 but row 17 at x = 7, 9, 11.
    const std::vector<std::uint8_t> mask = interior_mask(p, 2.0);
    std::size_t interior = 0;
    InteriorTest test(p.box, 2.0, s);
    for (std::size_t i = 0; i < p.size(); ++i) {
        double c[3];
        p.centre(i, c);
        const bool expected = c[0] >= 3 && c[0] <= 17 && c[1] >= 3 && c[1] <= 17 &&
                              !(c[1] == 17 && c[0] >= 7 && c[0] <= 11);
        EXPECT_EQ(mask[i] != 0, expected) << c[0] << ' ' << c[1];
        EXPECT_EQ(test(c), expected) << c[0] << ' ' << c[1];
        interior += mask[i];
    }
    EXPECT_EQ(interior, 61u);
    EXPECT_TRUE(near_wall(p.box, 2.0, std::array<double, 2>{1.5, 9.0}.data()));
    EXPECT_FALSE(near_wall(p.box, 2.0, std::array<double, 2>{2.0, 9.0}.data()));
}

TEST(Surface, SpheresOverABase) {
    // 3D: a 6 x 4 base, unit spheres; columns of side 2 along x (3) and y (2).
    Packing p;
    p.box = Container{6.0, kOpen, 4.0, 3, false};
    p.push_back(1.0, 1.0, 1.0, 1.0);
    p.push_back(5.0, 3.0, 1.0, 1.0);
    p.push_back(5.0, 3.0, 3.0, 1.0);
    p.push_back(3.0, 1.0, 1.5, 1.0);
    const TopSurface s = top_surface(p.box, p.max_radius(), p.size(), ParticleArrays::of(p));
    ASSERT_EQ(s.count[0], 3u);
    ASSERT_EQ(s.count[1], 2u);
    EXPECT_EQ(s.height, (std::vector<double>{2.0, 2.5, 0.0, 0.0, 0.0, 4.0}));
    EXPECT_EQ(s.lowest(), 0.0);
}

}  // namespace
