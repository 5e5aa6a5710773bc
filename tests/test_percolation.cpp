// Percolation on contact networks: the random orders, the Newman-Ziff sweep on
// graphs small enough to work out by hand, the known thresholds of lattices
// written as .mtx files (square site 0.5927, square bond 1/2, triangular site
// 1/2), the fractal dimension (91/48 at p_c, 2 for a full lattice), cluster
// sizes, conduction through one class of discs, and the command line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <barrier>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "percolation/random_order.hpp"
#include "percolation/union_find.hpp"
#include "test_support.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/percolation.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
namespace pd = pourpack::percolation_detail;

namespace {

constexpr double kSquareSite = 0.592746;  // Newman & Ziff 2000
// Node offsets of the walls past the discs (wall.hpp).
constexpr auto kFloor = static_cast<std::uint32_t>(wall_offset(Wall::Floor, 2));
constexpr auto kLeft = static_cast<std::uint32_t>(wall_offset(Wall::Left, 2));
constexpr auto kRight = static_cast<std::uint32_t>(wall_offset(Wall::Right, 2));
constexpr auto kLid = static_cast<std::uint32_t>(wall_offset(Wall::Lid, 2));

using pourpack::testing::slurp;

// A fresh, existing folder.
fs::path scratch(const std::string& name) {
    const fs::path d = pourpack::testing::scratch("perc", name);
    fs::create_directories(d);
    return d;
}

Edge edge(std::uint32_t a, std::uint32_t b) { return {std::max(a, b), std::min(a, b)}; }

/// A graph of n discs; walls(i, w) adds a contact of disc i with wall w.
struct Builder {
    std::uint32_t n;
    std::vector<Edge> e;
    Builder& disc(std::uint32_t a, std::uint32_t b) {
        e.push_back(edge(a, b));
        return *this;
    }
    Builder& wall(std::uint32_t i, std::uint32_t w) {
        e.push_back(edge(i, n + w));
        return *this;
    }
    ContactGraph graph() const { return ContactGraph(n, e); }
};

struct Lattice {
    ContactGraph graph;
    std::vector<double> x, y;
};

/// L x L sites, 4 neighbours (square) or 6 (triangular, as a square grid
/// with one diagonal, drawn sheared); the bottom row touches the floor, the
/// top row the lid, the first and last columns the side walls. Written to a
/// .mtx file and read back, as a user would hand it to pourpack.
Lattice lattice(int L, bool triangular) {
    const auto n = static_cast<std::uint32_t>(L * L);
    auto id = [L](int i, int j) { return static_cast<std::uint32_t>(j * L + i); };
    std::vector<Edge> e;
    Lattice lat;
    for (int j = 0; j < L; ++j)
        for (int i = 0; i < L; ++i) {
            lat.x.push_back(triangular ? i + 0.5 * j : i);
            lat.y.push_back(triangular ? j * std::sqrt(3.0) / 2.0 : j);
            if (i + 1 < L) e.push_back(edge(id(i, j), id(i + 1, j)));
            if (j + 1 < L) e.push_back(edge(id(i, j), id(i, j + 1)));
            if (triangular && i + 1 < L && j + 1 < L) e.push_back(edge(id(i, j), id(i + 1, j + 1)));
            if (j == 0) e.push_back(edge(id(i, j), n + kFloor));
            if (i == 0) e.push_back(edge(id(i, j), n + kLeft));
            if (i == L - 1) e.push_back(edge(id(i, j), n + kRight));
            if (j == L - 1) e.push_back(edge(id(i, j), n + kLid));
        }
    const fs::path file = scratch(std::string(triangular ? "tri" : "sq") + std::to_string(L)) / "lattice.mtx";
    io::write_contacts_mtx(file.string(), ContactGraph(n, std::move(e)));
    lat.graph = io::read_contacts_mtx(file.string());
    return lat;
}

PercolationOptions opts(std::size_t runs, PercolationMode mode = PercolationMode::Site,
                        std::vector<SpanDirection> dirs = {SpanDirection::Vertical}) {
    PercolationOptions o;
    o.runs = runs;
    o.mode = mode;
    o.directions = std::move(dirs);
    return o;
}

const std::vector<SpanDirection> kBoth{SpanDirection::Vertical, SpanDirection::Horizontal};

/// p where a rising curve crosses 1/2, by linear interpolation.
double crossing(const std::vector<double>& p, const std::vector<double>& r) {
    for (std::size_t i = 1; i < p.size(); ++i)
        if (r[i - 1] < 0.5 && r[i] >= 0.5) return p[i - 1] + (0.5 - r[i - 1]) * (p[i] - p[i - 1]) / (r[i] - r[i - 1]);
    return std::nan("");
}

}  // namespace

// ---------------------------------------------------------------- randomness

TEST(PercolationRandom, WideMultiplyIsExact) {
    std::uint64_t hi = 0, lo = 0;
    pd::mul_64x64(~0ULL, ~0ULL, hi, lo);  // (2^64 - 1)^2 = 2^128 - 2^65 + 1
    EXPECT_EQ(hi, ~0ULL - 1);
    EXPECT_EQ(lo, 1u);
    pd::mul_64x64(0x123456789ABCDEF0ULL, 0x10ULL, hi, lo);
    EXPECT_EQ(hi, 0x1u);
    EXPECT_EQ(lo, 0x23456789ABCDEF00ULL);
}

TEST(PercolationRandom, BoundedIsUnbiasedEvenForHugeBounds) {
    SplitMix64 rng(3);
    const int draws = 300000;
    std::array<int, 3> count{};
    for (int i = 0; i < draws; ++i) ++count[pd::bounded(rng, 3)];
    for (int c : count) EXPECT_NEAR(c, draws / 3.0, 5 * std::sqrt(draws * 2.0 / 9.0));
    // bound = 3 * 2^62: a plain modulo would put half of the draws below
    // 2^62 instead of a third.
    const std::uint64_t bound = 3ULL << 62;
    int low = 0;
    for (int i = 0; i < draws; ++i) {
        const std::uint64_t v = pd::bounded(rng, bound);
        ASSERT_LT(v, bound);
        low += v < (1ULL << 62);
    }
    EXPECT_NEAR(low, draws / 3.0, 5 * std::sqrt(draws * 2.0 / 9.0));
}

TEST(PercolationRandom, ShuffleGivesEveryPermutationEqually) {
    SplitMix64 rng(11);
    std::map<std::vector<int>, int> seen;
    const int shuffles = 240000;
    for (int s = 0; s < shuffles; ++s) {
        std::vector<int> v{0, 1, 2, 3};
        pd::shuffle(v, rng);
        ++seen[v];
    }
    ASSERT_EQ(seen.size(), 24u);
    double chi2 = 0.0;
    const double expected = shuffles / 24.0;
    for (const auto& [perm, c] : seen) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, 60.0);  // 23 dof: P(chi2 > 60) < 1e-4
}

TEST(PercolationRandom, OrdersArePortable) {
    // Worked out independently from SplitMix64 and Lemire's rule.
    SplitMix64 a(42);
    std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    pd::shuffle(v, a);
    EXPECT_EQ(v, (std::vector<int>{8, 3, 6, 5, 4, 0, 9, 2, 1, 7}));
    SplitMix64 b(7);
    std::vector<std::uint64_t> d;
    for (int i = 0; i < 5; ++i) d.push_back(pd::bounded(b, 1000));
    EXPECT_EQ(d, (std::vector<std::uint64_t>{389, 16, 900, 582, 452}));
}


// ---------------------------------------------------------------- small graphs

TEST(PercolationSmall, SiteChainSpansOnlyWhenFull) {
    // floor - 0 - 1 - 2 - lid: R(p) = p^3 exactly.
    const ContactGraph g = Builder{3, {}}.wall(0, kFloor).disc(0, 1).disc(1, 2).wall(2, kLid).graph();
    Percolation perc(opts(50));
    perc.compute(g);
    EXPECT_EQ(perc.elements(), 3u);
    const auto& t = perc.threshold();
    ASSERT_TRUE(t.defined);
    EXPECT_DOUBLE_EQ(t.mean, 1.0);
    EXPECT_DOUBLE_EQ(t.sd, 0.0);
    EXPECT_EQ(perc.microcanonical().spanning[0], (std::vector<double>{0, 0, 0, 1}));
    const auto& c = perc.curve();
    ASSERT_EQ(c.p.size(), 201u);
    for (std::size_t i = 0; i < c.p.size(); ++i) EXPECT_NEAR(c.spanning[0][i], std::pow(c.p[i], 3), 1e-12);
    EXPECT_TRUE(c.spanning[1].empty());
    EXPECT_DOUBLE_EQ(c.largest.back(), 1.0);
}

TEST(PercolationSmall, BondChainCountsWallContactsAsBonds) {
    const ContactGraph g = Builder{3, {}}.wall(0, kFloor).disc(0, 1).disc(1, 2).wall(2, kLid).graph();
    Percolation perc(opts(20, PercolationMode::Bond));
    perc.compute(g);
    EXPECT_EQ(perc.elements(), 4u);
    EXPECT_DOUBLE_EQ(perc.threshold().mean, 1.0);
    const auto& c = perc.curve();
    for (std::size_t i = 0; i < c.p.size(); ++i) EXPECT_NEAR(c.spanning[0][i], std::pow(c.p[i], 4), 1e-12);
    // All discs are present from the start: three clusters of one.
    EXPECT_NEAR(perc.microcanonical().largest[0], 1.0 / 3.0, 1e-15);
    EXPECT_DOUBLE_EQ(perc.microcanonical().mean_finite[0], 1.0);
}

TEST(PercolationSmall, TwoParallelPathsSpanAtTheFirstDisc) {
    const ContactGraph g = Builder{2, {}}.wall(0, kFloor).wall(0, kLid).wall(1, kFloor).wall(1, kLid).graph();
    Percolation perc(opts(30));
    perc.compute(g);
    EXPECT_DOUBLE_EQ(perc.threshold().mean, 0.5);
    const auto& c = perc.curve();
    for (std::size_t i = 0; i < c.p.size(); ++i)
        EXPECT_NEAR(c.spanning[0][i], 1.0 - std::pow(1.0 - c.p[i], 2), 1e-12);
}

TEST(PercolationSmall, SideWallsDoNotConduct) {
    // 0 touches floor and left, 1 touches left and lid: connected only
    // through the left wall, which is a terminal, not a conductor.
    Builder b{2, {}};
    b.wall(0, kFloor).wall(0, kLeft).wall(1, kLeft).wall(1, kLid);
    Percolation perc(opts(10, PercolationMode::Site, kBoth));
    perc.compute(b.graph());
    EXPECT_FALSE(perc.threshold(SpanDirection::Vertical).defined);
    EXPECT_TRUE(std::isnan(perc.threshold(SpanDirection::Vertical).mean));
    EXPECT_FALSE(perc.threshold(SpanDirection::Horizontal).defined);
    EXPECT_EQ(perc.curve().spanning[0].back(), 0.0);
    EXPECT_FALSE(conduction(b.graph(), {true, true}).spans[0]);
    // The disc-disc contact does connect them.
    b.disc(0, 1);
    Percolation perc3(opts(10));
    perc3.compute(b.graph());
    EXPECT_DOUBLE_EQ(perc3.threshold().mean, 1.0);
}

TEST(PercolationSmall, LargestAndFiniteClusterSizes) {
    // Two isolated discs.
    Percolation perc(opts(10));
    perc.compute(Builder{2, {}}.graph());
    EXPECT_EQ(perc.microcanonical().largest, (std::vector<double>{0.0, 0.5, 0.5}));
    EXPECT_EQ(perc.microcanonical().mean_finite, (std::vector<double>{0.0, 0.0, 1.0}));
    // A star: centre 0 with leaves 1, 2, 3. At k = 4 one cluster: S = 0.
    Percolation star(opts(10));
    star.compute(Builder{4, {}}.disc(0, 1).disc(0, 2).disc(0, 3).graph());
    EXPECT_DOUBLE_EQ(star.microcanonical().largest[4], 1.0);
    EXPECT_DOUBLE_EQ(star.microcanonical().mean_finite[4], 0.0);
    EXPECT_FALSE(star.threshold().defined);
}

TEST(PercolationSmall, SameSeedSameResultOtherSeedOther) {
    const Lattice lat = lattice(16, false);
    PercolationOptions o = opts(20);
    Percolation a(o), b(o);
    a.compute(lat.graph);
    b.compute(lat.graph);
    EXPECT_EQ(a.run_thresholds(SpanDirection::Vertical), b.run_thresholds(SpanDirection::Vertical));
    o.seed = 2;
    Percolation c(o);
    c.compute(lat.graph);
    EXPECT_NE(a.run_thresholds(SpanDirection::Vertical), c.run_thresholds(SpanDirection::Vertical));
}

TEST(PercolationSmall, BadOptionsAreInputErrors) {
    auto bad = [](auto change) {
        PercolationOptions o;
        change(o);
        EXPECT_THROW(Percolation{o}, InputError);
    };
    bad([](PercolationOptions& o) { o.runs = 0; });
    bad([](PercolationOptions& o) { o.points = 1; });
    bad([](PercolationOptions& o) { o.directions = {}; });
    bad([](PercolationOptions& o) { o.directions = {SpanDirection::Vertical, SpanDirection::Vertical}; });
    bad([](PercolationOptions& o) { o.cluster_sizes_at = 1.5; });
    bad([](PercolationOptions& o) { o.fractal_at = -0.1; });
    bad([](PercolationOptions& o) { o.fit_max = 2.0; });
    Percolation perc;
    const std::vector<double> x{1.0};
    EXPECT_THROW(perc.compute(Builder{2, {}}.graph(), x, x), InputError);
}

// ---------------------------------------------------------------- lattices

TEST(PercolationLattice, SquareSiteThresholdIs0_5927) {
    const Lattice lat = lattice(128, false);
    Percolation perc(opts(200, PercolationMode::Site, kBoth));
    perc.compute(lat.graph);
    for (SpanDirection d : kBoth) {
        const auto& t = perc.threshold(d);
        ASSERT_TRUE(t.defined);
        EXPECT_EQ(t.runs, 200u);
        // Per-run width ~ L^(-1/nu) = 128^(-3/4) = 0.026 (measured ~0.014);
        // over 200 runs the mean is good to ~0.002, plus an O(1/L) shift.
        EXPECT_NEAR(t.mean, kSquareSite, 0.01) << direction_name(d);
        EXPECT_GT(t.sd, 0.005);
        EXPECT_LT(t.sd, 0.03);
        EXPECT_NEAR(t.ci95, 1.972 * t.sd / std::sqrt(200.0), 1e-3);
        // The canonical R(p) crosses 1/2 there too.
        EXPECT_NEAR(crossing(perc.curve().p, perc.curve().spanning[static_cast<std::size_t>(d)]), kSquareSite, 0.01);
    }
    // Below p_c the largest cluster is a vanishing fraction; above, most.
    const auto& c = perc.curve();
    EXPECT_LT(c.largest[80], 0.02);   // p = 0.40
    EXPECT_GT(c.largest[160], 0.75);  // p = 0.80
    EXPECT_DOUBLE_EQ(c.largest.back(), 1.0);
    // S peaks near p_c.
    const auto peak = std::max_element(c.mean_finite.begin(), c.mean_finite.end()) - c.mean_finite.begin();
    EXPECT_NEAR(c.p[static_cast<std::size_t>(peak)], kSquareSite, 0.03);
}

TEST(PercolationLattice, SquareBondThresholdIsOneHalf) {
    const Lattice lat = lattice(128, false);
    Percolation perc(opts(200, PercolationMode::Bond, kBoth));
    perc.compute(lat.graph);
    EXPECT_EQ(perc.elements(), 2u * 128 * 127 + 4 * 128);
    for (SpanDirection d : kBoth) EXPECT_NEAR(perc.threshold(d).mean, 0.5, 0.01) << direction_name(d);
}

TEST(PercolationLattice, TriangularSiteThresholdIsOneHalf) {
    const Lattice lat = lattice(128, true);
    Percolation perc(opts(200, PercolationMode::Site, kBoth));
    perc.compute(lat.graph);
    for (SpanDirection d : kBoth) EXPECT_NEAR(perc.threshold(d).mean, 0.5, 0.01) << direction_name(d);
}

TEST(PercolationLattice, FractalDimensionAtThresholdIs91Over48) {
    const Lattice lat = lattice(256, false);
    Percolation perc(opts(20));
    perc.compute(lat.graph, lat.x, lat.y);
    const FractalDimension& f = perc.fractal();
    ASSERT_TRUE(f.defined);
    EXPECT_DOUBLE_EQ(f.p, perc.threshold().mean);
    EXPECT_DOUBLE_EQ(f.spacing, 1.0);
    EXPECT_GT(f.mean_mass, 5000.0);
    // Finite size pulls both below 91/48 = 1.896 (about 1.86 and 1.79 at L = 256).
    EXPECT_NEAR(f.mass_radius.exponent, 91.0 / 48.0, 0.15);
    EXPECT_NEAR(f.box_counting.exponent, 91.0 / 48.0, 0.15);
    EXPECT_LT(f.mass_radius.error, 0.05);
    EXPECT_LT(f.box_counting.error, 0.05);
    EXPECT_EQ(f.mass_radius.runs_fitted, 20u);
    EXPECT_NEAR(f.mass_radius.runs_mean, f.mass_radius.exponent, 0.1);
    EXPECT_GT(f.mass_radius.runs_ci95, 0.0);
    // Fit range 2 ... L/4 = 64, ratio 2^(1/4): 21 scales.
    EXPECT_EQ(f.mass_radius.scale.size(), 21u);
    EXPECT_NEAR(f.mass_radius.scale.front(), 2.0, 1e-12);
    EXPECT_NEAR(f.mass_radius.scale.back(), 64.0, 1e-9);
}

TEST(PercolationLattice, FullLatticeHasDimensionTwo) {
    const Lattice lat = lattice(128, false);
    PercolationOptions o = opts(3);
    o.fractal_at = 1.0;
    Percolation perc(o);
    perc.compute(lat.graph, lat.x, lat.y);
    const FractalDimension& f = perc.fractal();
    ASSERT_TRUE(f.defined);
    EXPECT_EQ(f.occupied, 128u * 128u);
    EXPECT_DOUBLE_EQ(f.mean_mass, 128.0 * 128.0);
    EXPECT_NEAR(f.mass_radius.exponent, 2.0, 0.05);
    EXPECT_NEAR(f.mass_radius_centre.exponent, 2.0, 0.05);
    EXPECT_NEAR(f.box_counting.exponent, 2.0, 0.05);
    // The one-cluster functions agree.
    EXPECT_NEAR(box_counting_dimension(lat.x, lat.y, -0.5, -0.5, 2.0, 32.0).exponent, 2.0, 0.05);
    EXPECT_NEAR(mass_radius_dimension(lat.x, lat.y, 2.0, 32.0).exponent, 2.0, 0.05);
    EXPECT_NEAR(sandbox_dimension(lat.x, lat.y, {-0.5, -0.5, 127.5, 127.5}, 2.0, 32.0).exponent, 2.0, 0.05);
    // Boxes of side 2^k on a 128 grid: exactly (128 / e)^2.
    const PowerLawFit exact = box_counting_dimension(lat.x, lat.y, -0.5, -0.5, 4.0, 4.0);
    ASSERT_EQ(exact.value.size(), 1u);
    EXPECT_EQ(exact.value[0], 32.0 * 32.0);
}

TEST(PercolationLattice, FractalOfALineIsOne) {
    std::vector<double> x, y;
    for (int i = 0; i < 1000; ++i) {
        x.push_back(i);
        y.push_back(0.0);
    }
    // The window is the region the points live in: balls must fit inside it.
    EXPECT_TRUE(std::isnan(sandbox_dimension(x, y, {-0.5, -0.5, 999.5, 0.5}, 2.0, 200.0).exponent));
    EXPECT_NEAR(sandbox_dimension(x, y, {-0.5, -500, 999.5, 500}, 2.0, 200.0).exponent, 1.0, 0.02);
    EXPECT_NEAR(mass_radius_dimension(x, y, 2.0, 200.0).exponent, 1.0, 0.02);
    EXPECT_NEAR(box_counting_dimension(x, y, -0.5, -0.5, 2.0, 200.0).exponent, 1.0, 0.02);
}

TEST(PercolationLattice, ClusterSizesAtChosenP) {
    const Lattice lat = lattice(128, false);
    PercolationOptions o = opts(20);
    o.cluster_sizes_at = 0.3;
    Percolation perc(o);
    perc.compute(lat.graph);
    const auto& ns = perc.cluster_sizes();
    ASSERT_TRUE(ns.defined);
    EXPECT_EQ(ns.occupied, static_cast<std::size_t>(std::llround(0.3 * 128 * 128)));
    // Every occupied site is in exactly one cluster: sum s n_s = k / n.
    double mass = 0.0;
    for (std::size_t i = 0; i < ns.size.size(); ++i) mass += static_cast<double>(ns.size[i]) * ns.n_s[i];
    EXPECT_NEAR(mass, static_cast<double>(ns.occupied) / (128.0 * 128.0), 1e-12);
    // Isolated sites: n_1 = p (1-p)^4 on the infinite lattice (edges add ~1 %).
    ASSERT_EQ(ns.size[0], 1u);
    EXPECT_NEAR(ns.n_s[0], 0.3 * std::pow(0.7, 4), 0.003);
    EXPECT_LT(ns.mean_largest, 200.0);
    // By default the sizes are taken at the mean threshold.
    Percolation at_pc(opts(20));
    at_pc.compute(lat.graph);
    EXPECT_DOUBLE_EQ(at_pc.cluster_sizes().p, at_pc.threshold().mean);
    EXPECT_FALSE(at_pc.fractal().defined);  // no positions
}

TEST(PercolationLattice, PackingSizedNetworkHasEveryFigure) {
    // 3025 discs with 6 contacts each (denser than a poured packing), 100
    // runs, both directions, cluster sizes and fractal dimension (its time
    // is in scripts/bench, not asserted here).
    const Lattice lat = lattice(55, true);
    Percolation perc(opts(100, PercolationMode::Site, kBoth));
    perc.compute(lat.graph, lat.x, lat.y);
    EXPECT_TRUE(perc.threshold(SpanDirection::Vertical).defined);
    EXPECT_TRUE(perc.threshold(SpanDirection::Horizontal).defined);
    EXPECT_TRUE(perc.cluster_sizes().defined);
    EXPECT_TRUE(perc.fractal().defined);
}

// ------------------------------------------------- runs over threads and processes

std::vector<std::uint64_t> bits(const std::vector<double>& v) {
    std::vector<std::uint64_t> b;
    for (double x : v) b.push_back(std::bit_cast<std::uint64_t>(x));
    return b;
}

std::vector<std::uint64_t> bits(std::initializer_list<double> v) { return bits(std::vector<double>(v)); }

/// Every figure of two computations, bit for bit.
void expect_same_bits(const Percolation& a, const Percolation& b) {
    for (const PercolationCurve* c : {&a.curve(), &a.microcanonical()}) {
        const PercolationCurve& d = c == &a.curve() ? b.curve() : b.microcanonical();
        EXPECT_EQ(bits(c->p), bits(d.p));
        EXPECT_EQ(bits(c->largest), bits(d.largest));
        EXPECT_EQ(bits(c->mean_finite), bits(d.mean_finite));
        for (std::size_t k = 0; k < kSpanDirections; ++k) EXPECT_EQ(bits(c->spanning[k]), bits(d.spanning[k]));
    }
    for (SpanDirection dir : a.options().directions) {
        const ThresholdEstimate &s = a.threshold(dir), &t = b.threshold(dir);
        EXPECT_EQ(bits({s.mean, s.sd, s.ci95, s.min, s.max}), bits({t.mean, t.sd, t.ci95, t.min, t.max}));
        EXPECT_EQ(bits(a.run_thresholds(dir)), bits(b.run_thresholds(dir)));
    }
    const ClusterSizeDistribution &m = a.cluster_sizes(), &n = b.cluster_sizes();
    EXPECT_EQ(m.size, n.size);
    EXPECT_EQ(m.count, n.count);
    EXPECT_EQ(bits(m.n_s), bits(n.n_s));
    EXPECT_EQ(bits({m.mean_largest, m.mean_clusters}), bits({n.mean_largest, n.mean_clusters}));
    const FractalDimension &f = a.fractal(), &g = b.fractal();
    EXPECT_EQ(f.defined, g.defined);
    for (const auto& [x, y] : {std::pair{&f.mass_radius, &g.mass_radius}, std::pair{&f.mass_radius_centre, &g.mass_radius_centre},
                               std::pair{&f.box_counting, &g.box_counting}}) {
        EXPECT_EQ(bits(x->value), bits(y->value));
        EXPECT_EQ(bits({x->exponent, x->error, x->runs_mean, x->runs_ci95}),
                  bits({y->exponent, y->error, y->runs_mean, y->runs_ci95}));
        EXPECT_EQ(x->runs_fitted, y->runs_fitted);
    }
    EXPECT_EQ(bits({f.mean_mass, f.p}), bits({g.mean_mass, g.p}));
}

/// K in-process "processes" (threads) computing their blocks of the runs and
/// exchanging their sums through an all-gather of their own.
std::vector<Percolation> over_processes(const Lattice& lat, const PercolationOptions& o, std::size_t K,
                                        unsigned threads) {
    std::vector<Percolation> perc(K, Percolation(o));
    std::vector<std::string> board(K);
    std::barrier sync(static_cast<std::ptrdiff_t>(K));
    std::vector<std::thread> pool;
    for (std::size_t p = 0; p < K; ++p)
        pool.emplace_back([&, p] {
            PercolationJob job;
            job.first = o.runs * p / K;
            job.last = o.runs * (p + 1) / K;
            job.threads = threads;
            job.all_gather = [&, p](const std::string& mine) {
                board[p] = mine;
                sync.arrive_and_wait();
                std::vector<std::string> all = board;
                sync.arrive_and_wait();  // everyone has read before the next round writes
                return all;
            };
            perc[p].compute(lat.graph, NetworkGeometry::plane(lat.x, lat.y), job);
        });
    for (auto& t : pool) t.join();
    return perc;
}

TEST(PercolationJobs, ThreadsAndProcessesGiveTheBitsOfOneSweep) {
    const Lattice lat = lattice(40, true);
    for (const PercolationMode mode : {PercolationMode::Site, PercolationMode::Bond}) {
        const PercolationOptions o = opts(13, mode, kBoth);
        Percolation one(o);
        one.compute(lat.graph, lat.x, lat.y);
        ASSERT_TRUE(one.fractal().defined);
        ASSERT_TRUE(one.cluster_sizes().defined);
        for (unsigned t : {2u, 3u, 16u}) {
            Percolation threaded(o);
            PercolationJob job;
            job.threads = t;
            threaded.compute(lat.graph, NetworkGeometry::plane(lat.x, lat.y), job);
            expect_same_bits(threaded, one);
        }
        // 20 processes for 13 runs: some have none.
        for (const std::size_t K : {std::size_t{2}, std::size_t{3}, std::size_t{20}})
            for (const Percolation& p : over_processes(lat, o, K, 2)) expect_same_bits(p, one);
    }
}

TEST(PercolationJobs, OnRunSeesEveryRunOnceAndItsFailureFailsEveryProcess) {
    const Lattice lat = lattice(12, false);
    const PercolationOptions o = opts(9);
    std::vector<int> seen(9, 0);
    Percolation perc(o);
    PercolationJob job;
    job.threads = 4;
    job.on_run = [&](std::size_t run) { ++seen[run]; };
    perc.compute(lat.graph, NetworkGeometry::plane(lat.x, lat.y), job);
    EXPECT_EQ(seen, std::vector<int>(9, 1));
    // One process alone: the hook's exception as it is.
    job.on_run = [](std::size_t run) {
        if (run == 5) throw std::runtime_error("run 6 broke");
    };
    EXPECT_THROW(perc.compute(lat.graph, NetworkGeometry::plane(lat.x, lat.y), job), std::runtime_error);
}

// What another process sends is checked: a failure, malformed bytes, sums of
// another network, runs missing: a one-line std::runtime_error, never a
// silently different table.
TEST(PercolationJobs, BadSumsFromAnotherProcessAreErrors) {
    const Lattice lat = lattice(10, false), other = lattice(11, false);
    const PercolationOptions o = opts(6);
    auto run_with = [&](const std::function<std::string(const std::string&, int)>& forge, std::size_t last) {
        Percolation p(o);
        PercolationJob job;
        job.first = 0;
        job.last = last;
        int round = 0;
        job.all_gather = [&](const std::string& mine) {
            return std::vector<std::string>{mine, forge(mine, round++)};
        };
        try {
            p.compute(lat.graph, NetworkGeometry::plane(lat.x, lat.y), job);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(run_with([](const std::string&, int) { return std::string("Eout of memory"); }, 3),
              "percolation: process 2 of 2 failed: out of memory");
    EXPECT_EQ(run_with([](const std::string&, int) { return std::string(); }, 3),
              "percolation: process 2 of 2 sent malformed sums");
    EXPECT_EQ(run_with([](const std::string& mine, int) { return mine.substr(0, mine.size() - 3); }, 3),
              "percolation: process 2 of 2 sent malformed sums");
    EXPECT_EQ(run_with([](const std::string& mine, int) { return mine + "x"; }, 3),
              "percolation: process 2 of 2 sent malformed sums");
    // A length that claims more than the bytes hold.
    EXPECT_EQ(run_with([](const std::string& mine, int) {
                  std::string m = mine;
                  m[9 + 7] = '\x7f';  // the high byte of the first list's length
                  return m;
              }, 3),
              "percolation: process 2 of 2 sent malformed sums");
    // Runs 4..6 of another network (more sites: other sums).
    std::string foreign;
    {
        Percolation p(o);
        PercolationJob job;
        job.first = 3;
        job.all_gather = [&](const std::string& mine) {
            if (foreign.empty()) foreign = mine;
            return std::vector<std::string>{mine};
        };
        try {
            p.compute(other.graph, NetworkGeometry::plane(other.x, other.y), job);
        } catch (const std::runtime_error&) {
        }
    }
    ASSERT_FALSE(foreign.empty());
    EXPECT_EQ(run_with([&](const std::string&, int) { return foreign; }, 3),
              "percolation: the processes' sums are of different networks");
    // The second process swept nothing: 3 of 6 runs.
    EXPECT_EQ(run_with([](const std::string& mine, int) { return mine; }, 0).find("percolation: the processes swept"),
              0u);
}

// ---------------------------------------------------------------- network shaping

TEST(PercolationNetwork, RadiusConditions) {
    const auto lt = RadiusCondition::parse("r<5");
    EXPECT_TRUE(lt(4.9));
    EXPECT_FALSE(lt(5.0));
    const auto le = RadiusCondition::parse(" r <= 5 ");
    EXPECT_TRUE(le(5.0));
    EXPECT_FALSE(le(5.0001));
    const auto gt = RadiusCondition::parse("r>3.5");
    EXPECT_FALSE(gt(3.5));
    EXPECT_TRUE(gt(3.6));
    const auto ge = RadiusCondition::parse("r>=3.5");
    EXPECT_TRUE(ge(3.5));
    const auto range = RadiusCondition::parse("3<=r<=5");
    EXPECT_TRUE(range(3.0));
    EXPECT_TRUE(range(5.0));
    EXPECT_FALSE(range(5.1));
    EXPECT_FALSE(range(2.9));
    const auto open = RadiusCondition::parse("3<r<5");
    EXPECT_FALSE(open(3.0));
    EXPECT_TRUE(open(4.0));
    EXPECT_EQ(RadiusCondition::parse("1e0<=r<+2").upper, 2.0);
    for (const char* bad : {"", "r", "r<", "r<<5", "r=5", "x<5", "5>r", "3<r>5", "r<5r", "r<abc", "5<=r<=3",
                            "4<r<4", "r<inf", "3>=r<=5"}) {
        try {
            RadiusCondition::parse(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
        }
    }
}

TEST(PercolationNetwork, SubgraphKeepsWallsAndRenumbers) {
    // 0 - 1 - 2, 0 on the floor, 2 on the lid; drop 1.
    const ContactGraph g = Builder{3, {}}.wall(0, kFloor).disc(0, 1).disc(1, 2).wall(2, kLid).graph();
    std::vector<std::uint32_t> ids;
    const ContactGraph sub = induced_subgraph(g, {true, false, true}, &ids);
    EXPECT_EQ(sub.discs(), 2u);
    EXPECT_EQ(ids, (std::vector<std::uint32_t>{0, 2}));
    EXPECT_EQ(sub.edges(), (std::vector<Edge>{{2 + kFloor, 0}, {2 + kLid, 1}}));
    EXPECT_THROW(induced_subgraph(g, {true}), InputError);
}

TEST(PercolationNetwork, ConductionThroughOneClass) {
    // Two columns from floor to lid: 0-1-2 (small, r = 3) and 3-4-5 (large,
    // r = 7, broken between 4 and 5); 2 and 5 touch.
    Builder b{6, {}};
    b.wall(0, kFloor).disc(0, 1).disc(1, 2).wall(2, kLid);
    b.wall(3, kFloor).disc(3, 4).wall(5, kLid).disc(2, 5);
    const std::vector<double> r{3, 3, 3, 7, 7, 7};
    const RadiusCondition small = RadiusCondition::parse("r<5");
    std::vector<bool> mask(6);
    for (int i = 0; i < 6; ++i) mask[i] = small(r[i]);
    const Conduction c = conduction(b.graph(), mask);
    EXPECT_EQ(c.conducting, 3u);
    EXPECT_DOUBLE_EQ(c.fraction, 0.5);
    EXPECT_TRUE(c.spans[0]);
    EXPECT_EQ(c.spanning_cluster[0], 3u);
    EXPECT_FALSE(c.spans[1]);
    EXPECT_EQ(c.clusters, 1u);
    const RadiusCondition large = RadiusCondition::parse("r>5");
    for (int i = 0; i < 6; ++i) mask[i] = large(r[i]);
    const Conduction d = conduction(b.graph(), mask);
    EXPECT_FALSE(d.spans[0]);
    EXPECT_EQ(d.spanning_cluster[0], 0u);
    EXPECT_EQ(d.clusters, 2u);
    EXPECT_EQ(d.largest_cluster, 2u);
}

TEST(PercolationNetwork, TopZoneTouchesTheLid) {
    Packing p;
    p.push_back(10, 5, 5);   // top 10
    p.push_back(20, 40, 5);  // top 45
    p.push_back(30, 33, 5);  // top 38
    p.push_back(40, 50, 5);  // top 55: the highest
    EXPECT_EQ(top_zone(p, 0.0, 5.0), (std::vector<bool>{false, false, false, false}));
    EXPECT_EQ(top_zone(p, 2.0, 5.0), (std::vector<bool>{false, true, false, true}));  // >= 45
    EXPECT_EQ(top_zone(p, 4.0, 5.0), (std::vector<bool>{false, true, true, true}));   // >= 35
    EXPECT_THROW(top_zone(p, -1.0, 5.0), InputError);
    const std::uint32_t lid = 4 + kLid;
    const ContactGraph g = Builder{4, {}}.wall(3, kLid).graph();
    const ContactGraph h = with_lid_contacts(g, top_zone(p, 2.0, 5.0));
    EXPECT_EQ(h.edges(), (std::vector<Edge>{{lid, 1}, {lid, 3}}));
}

// ---------------------------------------------------------------- 3D and periodic boxes

namespace {

const std::vector<SpanDirection> kAll3{SpanDirection::Vertical, SpanDirection::Horizontal, SpanDirection::Depth};

/// Spheres of radius 1 at the given centres in a 10 x 10 x 10 box (lid at
/// z = 10), periodic sides if asked; contacts from the geometry.
Packing spheres(const std::vector<std::array<double, 3>>& centres, bool periodic = false, double L = 10.0) {
    Packing p;
    p.box = Container{L, 10.0, L, 3};
    p.box.periodic = periodic;
    for (const auto& c : centres) p.push_back(c[0], c[1], c[2], 1.0);
    return p;
}

/// Site percolation over every direction of a hand-built packing: which
/// directions span when every sphere is present, and at what threshold.
struct Spans {
    std::array<bool, kSpanDirections> defined{};
    std::array<double, kSpanDirections> mean{};
    std::array<bool, kSpanDirections> conducts{};
};
Spans spans_of(const Packing& p, PercolationMode mode = PercolationMode::Site) {
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    EXPECT_EQ(g.dimension(), 3);
    Percolation perc(opts(20, mode, kAll3));
    perc.compute(g, NetworkGeometry::of(p));
    const Conduction c = conduction(g, std::vector<bool>(p.size(), true), NetworkGeometry::of(p));
    Spans s;
    for (SpanDirection d : kAll3) {
        const auto k = static_cast<std::size_t>(d);
        s.defined[k] = perc.threshold(d).defined;
        s.mean[k] = perc.threshold(d).mean;
        s.conducts[k] = c.spans[k];
        // Conduction (everything present) agrees with the fully occupied sweep.
        EXPECT_EQ(s.defined[k], s.conducts[k]) << direction_name(d);
    }
    return s;
}

constexpr auto kV = static_cast<std::size_t>(SpanDirection::Vertical);
constexpr auto kH = static_cast<std::size_t>(SpanDirection::Horizontal);
constexpr auto kD = static_cast<std::size_t>(SpanDirection::Depth);

}  // namespace

TEST(Percolation3D, DirectionNamesAndParsing) {
    EXPECT_STREQ(direction_name(SpanDirection::Depth), "depth");
    EXPECT_EQ(parse_direction("depth", 3), SpanDirection::Depth);
    EXPECT_FALSE(parse_direction("depth", 2).has_value());
    EXPECT_EQ(parse_direction("x", 2), SpanDirection::Horizontal);
    EXPECT_EQ(parse_direction("y", 2), SpanDirection::Vertical);
    EXPECT_EQ(parse_direction("y", 3), SpanDirection::Depth);
    EXPECT_EQ(parse_direction("z", 3), SpanDirection::Vertical);
    EXPECT_FALSE(parse_direction("z", 2).has_value());
    EXPECT_FALSE(parse_direction("up", 3).has_value());
    EXPECT_EQ(direction_axis(SpanDirection::Vertical, 3), 2);
    EXPECT_EQ(direction_axis(SpanDirection::Vertical, 2), 1);
    // The terminal bits are the Wall values, all six walls distinct.
    std::uint8_t all = 0;
    for (Wall w : walls_of(3)) {
        EXPECT_EQ(pd::wall_bit(w), 1u << static_cast<unsigned>(w));
        EXPECT_EQ(all & pd::wall_bit(w), 0);
        all |= pd::wall_bit(w);
    }
    EXPECT_EQ(all & (pd::kWrapXBit | pd::kWrapYBit), 0);
}

TEST(Percolation3D, VerticalColumnSpansOnlyVertically) {
    std::vector<std::array<double, 3>> c;
    for (int k = 0; k < 5; ++k) c.push_back({5.0, 5.0, 1.0 + 2.0 * k});  // z = 1..9: floor to lid
    const Spans s = spans_of(spheres(c));
    EXPECT_TRUE(s.defined[kV]);
    EXPECT_DOUBLE_EQ(s.mean[kV], 1.0);  // every sphere is needed
    EXPECT_FALSE(s.defined[kH]);
    EXPECT_FALSE(s.defined[kD]);
    // One sphere short of the lid: no spanning.
    c.pop_back();
    EXPECT_FALSE(spans_of(spheres(c)).defined[kV]);
}

TEST(Percolation3D, RowLeftToRightSpansHorizontally) {
    std::vector<std::array<double, 3>> c;
    for (int k = 0; k < 5; ++k) c.push_back({1.0 + 2.0 * k, 5.0, 5.0});
    const Spans s = spans_of(spheres(c));
    EXPECT_TRUE(s.defined[kH]);
    EXPECT_DOUBLE_EQ(s.mean[kH], 1.0);
    EXPECT_FALSE(s.defined[kV]);
    EXPECT_FALSE(s.defined[kD]);
    const Spans b = spans_of(spheres(c), PercolationMode::Bond);
    EXPECT_TRUE(b.defined[kH]);
    EXPECT_FALSE(b.defined[kD]);
}

TEST(Percolation3D, RowFrontToBackSpansInDepth) {
    std::vector<std::array<double, 3>> c;
    for (int k = 0; k < 5; ++k) c.push_back({5.0, 1.0 + 2.0 * k, 5.0});
    const Spans s = spans_of(spheres(c));
    EXPECT_TRUE(s.defined[kD]);
    EXPECT_DOUBLE_EQ(s.mean[kD], 1.0);
    EXPECT_FALSE(s.defined[kV]);
    EXPECT_FALSE(s.defined[kH]);
}

TEST(Percolation3D, DepthOfA2DNetworkIsAnInputError) {
    const ContactGraph g = Builder{3, {}}.wall(0, kFloor).disc(0, 1).disc(1, 2).wall(2, kLid).graph();
    Percolation perc(opts(5, PercolationMode::Site, {SpanDirection::Depth}));
    EXPECT_THROW(perc.compute(g), InputError);
    // Positions of the wrong dimension are named too.
    const Packing p = spheres({{5, 5, 1}, {5, 5, 3}, {5, 5, 5}});
    Percolation vert(opts(5));
    EXPECT_THROW(vert.compute(g, NetworkGeometry::of(p)), InputError);
}

TEST(PercolationPeriodic, RingAroundXWrapsAndOneShortDoesNot) {
    // Five spheres 2 apart along x in a periodic box of width 10: the last
    // (x = 8.5) touches the first (x = 0.5) through the boundary.
    std::vector<std::array<double, 3>> c;
    for (int k = 0; k < 5; ++k) c.push_back({0.5 + 2.0 * k, 5.0, 5.0});
    const Packing ring = spheres(c, true);
    const ContactGraph g = ContactGraph::build(ring, 1e-9);
    ASSERT_EQ(g.edges().size(), 5u);  // a closed ring, no wall contacts
    for (PercolationMode mode : {PercolationMode::Site, PercolationMode::Bond}) {
        const Spans s = spans_of(ring, mode);
        EXPECT_TRUE(s.defined[kH]) << mode_name(mode);
        EXPECT_DOUBLE_EQ(s.mean[kH], 1.0) << mode_name(mode);
        EXPECT_FALSE(s.defined[kD]) << mode_name(mode);
        EXPECT_FALSE(s.defined[kV]) << mode_name(mode);
    }
    Percolation perc(opts(3, PercolationMode::Site, kAll3));
    perc.compute(g, NetworkGeometry::of(ring));
    EXPECT_TRUE(perc.wraps(SpanDirection::Horizontal));
    EXPECT_TRUE(perc.wraps(SpanDirection::Depth));
    EXPECT_FALSE(perc.wraps(SpanDirection::Vertical));
    // Without positions the wrapping cannot be seen: nothing spans.
    Percolation blind(opts(3, PercolationMode::Site, {SpanDirection::Horizontal}));
    blind.compute(g);
    EXPECT_FALSE(blind.threshold().defined);
    // The same row missing one sphere is a chain, not a ring.
    for (std::size_t drop = 0; drop < c.size(); ++drop) {
        auto d = c;
        d.erase(d.begin() + static_cast<std::ptrdiff_t>(drop));
        const Spans s = spans_of(spheres(d, true));
        EXPECT_FALSE(s.defined[kH]) << "without sphere " << drop;
    }
    // The same ring along y wraps in depth only.
    std::vector<std::array<double, 3>> e;
    for (int k = 0; k < 5; ++k) e.push_back({5.0, 9.5 - 2.0 * k, 5.0});
    const Spans sy = spans_of(spheres(e, true));
    EXPECT_TRUE(sy.defined[kD]);
    EXPECT_FALSE(sy.defined[kH]);
}

TEST(PercolationPeriodic, ALoopAcrossTheBoundaryDoesNotWrap) {
    // Four spheres on a square of side 2 straddling x = 0 and y = 0: a
    // closed loop of contacts, two of them through the boundary, that does
    // not go around the box.
    const Packing p = spheres({{9.5, 9.5, 5}, {1.5, 9.5, 5}, {1.5, 1.5, 5}, {9.5, 1.5, 5}}, true);
    ASSERT_EQ(ContactGraph::build(p, 1e-9).edges().size(), 4u);
    for (PercolationMode mode : {PercolationMode::Site, PercolationMode::Bond}) {
        const Spans s = spans_of(p, mode);
        EXPECT_FALSE(s.defined[kH]) << mode_name(mode);
        EXPECT_FALSE(s.defined[kD]) << mode_name(mode);
    }
    // A ring that winds around x while stepping in y: wraps along x only.
    std::vector<std::array<double, 3>> c;
    const double dx = 10.0 / 6.0, dy = std::sqrt(4.0 - dx * dx);  // contacts of length 2 exactly
    for (int k = 0; k < 6; ++k) c.push_back({0.5 + k * dx, 5.0 + (k % 2) * dy, 5.0});
    const Spans w = spans_of(spheres(c, true));
    EXPECT_TRUE(w.defined[kH]);
    EXPECT_FALSE(w.defined[kD]);
}

TEST(PercolationPeriodic, TwoDimensionalRingWrapsHorizontally) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.box.periodic = true;
    for (int k = 0; k < 5; ++k) p.push_back(1.5 + 2.0 * k, 5.0, 1.0);
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    ASSERT_EQ(g.edges().size(), 5u);
    Percolation perc(opts(10, PercolationMode::Site, kBoth));
    perc.compute(g, NetworkGeometry::of(p));
    EXPECT_TRUE(perc.threshold(SpanDirection::Horizontal).defined);
    EXPECT_FALSE(perc.threshold(SpanDirection::Vertical).defined);
    EXPECT_TRUE(conduction(g, std::vector<bool>(5, true), NetworkGeometry::of(p)).spans[kH]);
    EXPECT_FALSE(conduction(g, {true, true, false, true, true}, NetworkGeometry::of(p)).spans[kH]);
}

namespace {

/// Brute force at occupation k of the run's order: breadth-first search over
/// the occupied spheres, with each cluster's unwrapped image shifts; returns
/// whether any cluster spans d, and the largest cluster's size.
struct Brute {
    bool spans = false;
    std::size_t largest = 0;
};
Brute brute_force(const Packing& p, const ContactGraph& g, const std::vector<std::uint32_t>& order, std::size_t k,
                  SpanDirection d) {
    const std::size_t n = p.size();
    std::vector<char> on(n, 0);
    for (std::size_t i = 0; i < k; ++i) on[order[i]] = 1;
    std::vector<std::vector<std::uint32_t>> adj(n);
    std::vector<std::uint8_t> walls(n, 0);
    for (const Edge& e : g.edges()) {
        if (e.row >= n) {
            walls[e.col] |= static_cast<std::uint8_t>(1u << static_cast<unsigned>(g.wall_of_node(e.row)));
            continue;
        }
        adj[e.row].push_back(e.col);
        adj[e.col].push_back(e.row);
    }
    const int axis = direction_axis(d, 3);
    const bool wrap = p.box.wraps(axis);
    const double L = p.box.extent(axis);
    const auto ends = direction_walls(d);
    const unsigned need = (1u << static_cast<unsigned>(ends[0])) | (1u << static_cast<unsigned>(ends[1]));
    std::vector<char> seen(n, 0);
    std::vector<double> u(n, 0.0);  // unwrapped coordinate along the axis
    Brute out;
    for (std::uint32_t s = 0; s < n; ++s) {
        if (!on[s] || seen[s]) continue;
        std::queue<std::uint32_t> q;
        q.push(s);
        seen[s] = 1;
        u[s] = p.coord(axis)[s];
        std::size_t size = 0;
        unsigned touched = 0;
        bool wraps = false;
        while (!q.empty()) {
            const std::uint32_t i = q.front();
            q.pop();
            ++size;
            touched |= walls[i];
            for (std::uint32_t j : adj[i]) {
                if (!on[j]) continue;
                const double step = p.box.min_image(axis, p.coord(axis)[j] - p.coord(axis)[i]);
                if (!seen[j]) {
                    seen[j] = 1;
                    u[j] = u[i] + step;
                    q.push(j);
                } else if (wrap && std::abs(u[j] - (u[i] + step)) > 0.5 * L) {
                    wraps = true;
                }
            }
        }
        out.largest = std::max(out.largest, size);
        if (wrap ? wraps : (touched & need) == need) out.spans = true;
    }
    return out;
}

Packing poured_spheres(bool periodic, std::uint64_t seed) {
    DepositionOptions o;
    o.box = Container{10.0, 60.0, 10.0, 3};  // width, height, depth, dimension
    o.box.periodic = periodic;
    o.radii = RadiusDistribution::mono(1.0);
    o.seed = seed;
    o.count = 400;
    Deposition dep(o);
    dep.compute();
    return dep.packing();
}

}  // namespace

TEST(Percolation3D, NewmanZiffThresholdOfAPouredPackingAgreesWithBruteForce) {
    for (const bool periodic : {false, true}) {
        const Packing p = poured_spheres(periodic, 5);
        ASSERT_EQ(p.size(), 400u);
        ASSERT_EQ(p.dimension(), 3);
        const ContactGraph g = ContactGraph::build(p, 1e-6);
        for (SpanDirection d : {SpanDirection::Horizontal, SpanDirection::Depth}) {
            PercolationOptions o = opts(1, PercolationMode::Site, {d});
            o.seed = 11;
            Percolation perc(o);
            perc.compute(g, NetworkGeometry::of(p));
            EXPECT_EQ(perc.wraps(d), periodic);
            const ThresholdEstimate& t = perc.threshold();
            ASSERT_TRUE(t.defined) << direction_name(d) << (periodic ? " periodic" : "");
            EXPECT_GT(t.mean, 0.0);
            EXPECT_LT(t.mean, 1.0);
            // The run's order, as the sweep draws it.
            std::vector<std::uint32_t> order(p.size());
            for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
            SplitMix64 rng(derive_seed(11, 0));
            pd::shuffle(order, rng);
            const auto k = static_cast<std::size_t>(std::llround(t.mean * static_cast<double>(p.size())));
            const Brute at = brute_force(p, g, order, k, d);
            const Brute before = brute_force(p, g, order, k - 1, d);
            EXPECT_TRUE(at.spans) << direction_name(d) << " k " << k;
            EXPECT_FALSE(before.spans) << direction_name(d) << " k " << k;
            EXPECT_DOUBLE_EQ(perc.microcanonical().largest[k] * static_cast<double>(p.size()),
                             static_cast<double>(at.largest));
        }
        // Vertically the poured top does not reach the lid; with the top
        // zone it does.
        Percolation vert(opts(5));
        const ContactGraph lid = with_lid_contacts(g, top_zone(p, 1.0, 1.0));
        vert.compute(lid, NetworkGeometry::of(p));
        EXPECT_TRUE(vert.threshold().defined);
    }
}

TEST(Percolation3D, FractalDimensionOfAFullCubicLatticeIsThree) {
    const int L = 32;
    auto id = [L](int i, int j, int k) { return static_cast<std::uint32_t>((k * L + j) * L + i); };
    const auto n = static_cast<std::uint32_t>(L * L * L);
    std::vector<Edge> e;
    std::vector<double> x, y, z;
    for (int k = 0; k < L; ++k)
        for (int j = 0; j < L; ++j)
            for (int i = 0; i < L; ++i) {
                x.push_back(i);
                y.push_back(j);
                z.push_back(k);
                if (i + 1 < L) e.push_back(edge(id(i, j, k), id(i + 1, j, k)));
                if (j + 1 < L) e.push_back(edge(id(i, j, k), id(i, j + 1, k)));
                if (k + 1 < L) e.push_back(edge(id(i, j, k), id(i, j, k + 1)));
                if (k == 0) e.push_back(edge(id(i, j, k), n + static_cast<std::uint32_t>(wall_offset(Wall::Floor, 3))));
            }
    const ContactGraph g(n, std::move(e), 3);
    NetworkGeometry geo;
    geo.dimension = 3;
    geo.x = x;
    geo.y = y;
    geo.z = z;
    PercolationOptions o = opts(2);
    o.fractal_at = 1.0;
    Percolation perc(o);
    perc.compute(g, geo);
    const FractalDimension& f = perc.fractal();
    ASSERT_TRUE(f.defined);
    EXPECT_DOUBLE_EQ(f.spacing, 1.0);
    EXPECT_DOUBLE_EQ(f.mean_mass, static_cast<double>(n));
    // Distances and boxes in 3D: in the plane the same points would give 2.
    EXPECT_NEAR(f.mass_radius.exponent, 3.0, 0.1);
    EXPECT_NEAR(f.mass_radius_centre.exponent, 3.0, 0.1);
    EXPECT_NEAR(f.box_counting.exponent, 3.0, 0.1);
}

// ---------------------------------------------------------------- command line

namespace {

struct Result {
    int status;
    std::string out;
    std::string err;
};

Result cli(const std::string& args) {
    const pourpack::testing::CliResult r = pourpack::testing::run_cli("perc", args);
    return {r.status, r.out, r.err};
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(PercolationCli, LatticeMtxFile) {
    const fs::path d = scratch("cli-lattice");
    const Lattice lat = lattice(64, false);
    io::write_contacts_mtx((d / "square.mtx").string(), lat.graph);
    const Result r = cli("percolate " + (d / "square.mtx").string() + " --runs 100 --seed 5 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["mode"], "site");
    EXPECT_EQ(j["runs"], 100);
    EXPECT_NEAR(j["threshold"]["mean"].get<double>(), kSquareSite, 0.015);
    EXPECT_GT(j["threshold"]["ci95"].get<double>(), 0.0);
    EXPECT_EQ(j["thresholds"]["vertical"], j["threshold"]);
    EXPECT_TRUE(j["fractal"].is_null());  // no positions
    EXPECT_FALSE(j["cluster_sizes"].is_null());
    EXPECT_EQ(nlohmann::json::parse(slurp(d / "percolation.json")), j);
    const std::string csv = slurp(d / "percolation.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "p,R_vertical,P_inf,S");
    EXPECT_EQ(lines(csv), 202u);

    // Bond, both directions, into another folder, with the human table.
    const Result b = cli("percolate " + (d / "square.mtx").string() + " --bond --direction both --runs 50 --points 11 --out " +
                         (d / "bond").string());
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_NE(b.out.find("horizontal"), std::string::npos) << b.out;
    const std::string csv2 = slurp(d / "bond" / "percolation.csv");
    EXPECT_EQ(csv2.substr(0, csv2.find('\n')), "p,R_vertical,R_horizontal,P_inf,S");
    EXPECT_EQ(lines(csv2), 12u);
    const auto jb = nlohmann::json::parse(slurp(d / "bond" / "percolation.json"));
    EXPECT_NEAR(jb["thresholds"]["horizontal"]["mean"].get<double>(), 0.5, 0.02);
}

TEST(PercolationCli, PouredPackingFolder) {
    const fs::path d = scratch("cli-poly");
    const Result g = cli("generate --width 256 --height 256 --radius 3:7 --seed 3 --quiet --out " + d.string());
    ASSERT_EQ(g.status, 0) << g.err;
    // The poured top does not touch the lid: no vertical spanning without a zone.
    const Result plain = cli("percolate " + d.string() + " --runs 20 --json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_FALSE(nlohmann::json::parse(plain.out)["threshold"]["defined"].get<bool>());

    const Result r =
        cli("percolate " + d.string() + " --runs 50 --direction both --top-zone 1 --conducting 'r<5' --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["top_zone"]["discs"].get<int>(), 0);
    const auto& c = j["conducting"];
    EXPECT_EQ(c["condition"], "r<5");
    EXPECT_NEAR(c["fraction"].get<double>(), 0.5, 0.1);  // R uniform on [3, 7]
    EXPECT_EQ(j["network"]["discs"], c["conducting"]);
    EXPECT_TRUE(c["vertical"]["spans"].is_boolean());

    const Result all = cli("percolate " + d.string() + " --runs 50 --direction both --top-zone 1 --json");
    ASSERT_EQ(all.status, 0) << all.err;
    const auto k = nlohmann::json::parse(all.out);
    for (const char* dir : {"vertical", "horizontal"}) {
        EXPECT_TRUE(k["thresholds"][dir]["defined"].get<bool>()) << dir;
        EXPECT_GT(k["thresholds"][dir]["mean"].get<double>(), 0.4) << dir;
        EXPECT_LT(k["thresholds"][dir]["mean"].get<double>(), 0.8) << dir;
    }
    EXPECT_FALSE(k["fractal"].is_null());
    EXPECT_GT(k["fractal"]["mass_radius"]["dimension"].get<double>(), 1.3);
    EXPECT_LT(k["fractal"]["mass_radius"]["dimension"].get<double>(), 2.1);
}

TEST(PercolationCli, AnNpyFolderGivesWhatItsCsvTwinGives) {
    const fs::path d = scratch("cli-npy");
    const std::string args = "generate --width 160 --height 120 --radius 3:6 --seed 7 --quiet --out ";
    ASSERT_EQ(cli(args + (d / "csv").string()).status, 0);
    ASSERT_EQ(cli(args + (d / "npy").string() + " --format npy").status, 0);
    ASSERT_FALSE(fs::exists(d / "npy" / "contacts.mtx"));
    nlohmann::json out[2];
    for (int k = 0; k < 2; ++k) {
        const fs::path dir = d / (k == 0 ? "csv" : "npy");
        const Result r = cli("percolate " + dir.string() + " --runs 20 --direction both --top-zone 1 --json");
        ASSERT_EQ(r.status, 0) << r.err;
        out[k] = nlohmann::json::parse(r.out);
        EXPECT_EQ(out[k]["input_kind"], "folder");
        for (const char* key : {"input", "timings"}) out[k].erase(key);
    }
    EXPECT_EQ(out[1], out[0]);
    EXPECT_TRUE(out[0]["thresholds"]["horizontal"]["defined"].get<bool>());
}

TEST(PercolationCli, BadInputIsExit2AndWritesNothing) {
    const fs::path d = scratch("cli-bad");
    const Lattice lat = lattice(8, false);
    const std::string mtx = (d / "l.mtx").string();
    io::write_contacts_mtx(mtx, lat.graph);
    const std::vector<std::pair<std::string, std::string>> cases{
        {mtx + " --top-zone 1", "--top-zone"},
        {mtx + " --conducting 'r<5'", "--conducting"},
        {mtx + " --top-zone -1", "-1"},
        {mtx + " --runs 0", "--runs"},
        {mtx + " --runs many", "many"},
        {mtx + " --at 1.5", "1.5"},
        {mtx + " --direction up", "up"},
        {mtx + " --points 1", "--points"},
        {mtx + " --site --bond", "bond"},
        {mtx + " --seed -3", "-3"},
        {(d / "missing").string(), "missing"},
        {d.string(), "summary.json"},  // a folder that is no complete run
    };
    for (const auto& [args, named] : cases) {
        const Result r = cli("percolate " + args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    }
    const Result r = cli("percolate " + mtx + " --conducting 'r<<5' --particles " + mtx);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("r<<5"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "percolation.csv"));
    EXPECT_FALSE(fs::exists(d / "percolation.json"));
}

TEST(PercolationCli, SphereFoldersAndPeriodicBoxes) {
    const fs::path d = scratch("cli-3d");
    ASSERT_EQ(cli("generate --dim 3 --width 12 --count 1500 --radius 1 --seed 2 --quiet --out " + (d / "walls").string())
                  .status,
              0);
    ASSERT_EQ(cli("generate --dim 3 --width 12 --count 1500 --radius 1 --seed 2 --periodic --quiet --out " +
                  (d / "periodic").string())
                  .status,
              0);
    for (const char* kind : {"walls", "periodic"}) {
        const bool periodic = std::string(kind) == "periodic";
        const Result r = cli("percolate " + (d / kind).string() + " --runs 20 --direction all --top-zone 1 --json");
        ASSERT_EQ(r.status, 0) << kind << ": " << r.err;
        const auto j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["dimension"], 3);
        EXPECT_EQ(j["periodic"], periodic);
        EXPECT_EQ(j["directions"], (nlohmann::json{"vertical", "horizontal", "depth"}));
        EXPECT_EQ(j["spanning"]["vertical"], "floor to lid");
        EXPECT_EQ(j["spanning"]["horizontal"], periodic ? "wraps around x" : "left to right");
        EXPECT_EQ(j["spanning"]["depth"], periodic ? "wraps around y" : "front to back");
        for (const char* dir : {"vertical", "horizontal", "depth"}) {
            EXPECT_TRUE(j["thresholds"][dir]["defined"].get<bool>()) << kind << " " << dir;
            EXPECT_GT(j["thresholds"][dir]["mean"].get<double>(), 0.1) << kind << " " << dir;
            EXPECT_LT(j["thresholds"][dir]["mean"].get<double>(), 0.9) << kind << " " << dir;
        }
        const std::string csv = slurp(d / kind / "percolation.csv");
        EXPECT_EQ(csv.substr(0, csv.find('\n')), "p,R_vertical,R_horizontal,R_depth,P_inf,S");
        // Axis names and a conducting class work too.
        const Result y = cli("percolate " + (d / kind).string() + " --runs 5 --direction y,x --conducting 'r<2'");
        ASSERT_EQ(y.status, 0) << y.err;
        EXPECT_NE(y.out.find("depth"), std::string::npos) << y.out;
        EXPECT_NE(y.out.find("yes, cluster of 1500"), std::string::npos) << y.out;
    }
    // 'depth' on a 2D folder is bad input, named.
    const fs::path flat = d / "flat";
    ASSERT_EQ(cli("generate --width 60 --height 60 --radius 3 --quiet --out " + flat.string()).status, 0);
    for (const char* dir : {"depth", "vertical,depth", "z"}) {
        const Result r = cli("percolate " + flat.string() + " --direction " + dir);
        EXPECT_EQ(r.status, 2) << dir;
        EXPECT_NE(r.err.find(std::string(dir).substr(std::string(dir).rfind(',') + 1)), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("3D"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(flat / "percolation.json"));
    }
    // 2D outputs keep their form: no dimension or spanning keys.
    const Result two = cli("percolate " + flat.string() + " --runs 5 --json");
    ASSERT_EQ(two.status, 0) << two.err;
    const auto j2 = nlohmann::json::parse(two.out);
    EXPECT_FALSE(j2.contains("dimension"));
    EXPECT_FALSE(j2.contains("spanning"));
    EXPECT_EQ(cli("percolate " + flat.string() + " --direction x,horizontal").status, 2);
}
