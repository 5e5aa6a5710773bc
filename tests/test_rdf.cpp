// The radial distribution function (rdf.hpp) on hand-counted lattices: the
// neighbour shells of a hexagonal, a square (walls and periodic) and a simple
// cubic lattice land in the bins of their distances with their exact counts
// (the integrated peak weights), nothing in between; an ideal-ish gas (RSA
// at packing fraction 0.1) has g -> 1; `analyze --rdf` writes rdf.csv byte
// for byte the same, and `plot --what rdf` draws it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "decoded_png.hpp"
#include "pourpack/error.hpp"
#include "pourpack/rdf.hpp"
#include "test_support.hpp"

using namespace pourpack;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("rdf", name); }
pourpack::testing::CliResult run(const std::string& args) { return pourpack::testing::run_cli("rdf", args); }

// A shell: its distance and the neighbours of every centre at it.
struct Shell {
    double d;
    std::uint64_t count;
};

// Checks that every (centre, neighbour) pair of rdf lies in the bin of one
// of the shells, with `count` pairs per centre, and that the integral of
// g rho dV over that bin gives the same count.
void expect_shells(const RadialDistribution& rdf, const std::vector<Shell>& shells, const char* what) {
    ASSERT_GT(rdf.centres(), 0u) << what;
    const double nc = static_cast<double>(rdf.centres());
    std::vector<std::uint64_t> expected(rdf.counts().size(), 0);
    for (const Shell& s : shells) {
        const auto k = static_cast<std::size_t>(s.d / rdf.bin());
        ASSERT_LT(k, expected.size()) << what << " d " << s.d;
        EXPECT_LE(std::abs(rdf.r()[k] - s.d), 0.5 * rdf.bin()) << what << " d " << s.d;
        expected[k] += s.count * rdf.centres();
    }
    const int dim = shells.size() > 4 ? 3 : 2;
    for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(rdf.counts()[k], expected[k]) << what << " bin " << k << " r " << rdf.r()[k];
        if (expected[k] == 0) {
            EXPECT_EQ(rdf.g()[k], 0.0) << what << " bin " << k;
            continue;
        }
        // The peak weight: g rho times the shell's measure, per centre.
        const double r0 = static_cast<double>(k) * rdf.bin(), r1 = r0 + rdf.bin();
        const double shell = dim == 3 ? 4.0 / 3.0 * std::numbers::pi * (r1 * r1 * r1 - r0 * r0 * r0)
                                      : std::numbers::pi * (r1 * r1 - r0 * r0);
        EXPECT_NEAR(rdf.g()[k] * rdf.density() * shell, static_cast<double>(expected[k]) / nc, 1e-9)
            << what << " bin " << k;
    }
}

// A triangular lattice of unit discs, spacing 2: nc columns, nr rows, odd
// rows shifted by 1; the box just holds it (lid at the top row's tops).
Packing hexagonal(int nc, int nr) {
    Packing p;
    const double h = std::sqrt(3.0);
    p.box = Container{2.0 * nc + 1.0, h * (nr - 1) + 2.0};
    for (int row = 0; row < nr; ++row)
        for (int col = 0; col < nc; ++col) p.push_back(1.0 + 2.0 * col + (row % 2), 1.0 + h * row, 1.0);
    return p;
}

Packing square(int n, bool periodic) {
    Packing p;
    p.box = Container{2.0 * n, 2.0 * n};
    p.box.periodic = periodic;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col) p.push_back(1.0 + 2.0 * col, 1.0 + 2.0 * row, 1.0);
    return p;
}

}  // namespace

TEST(Rdf, HexagonalLatticeHasSixNeighboursAt2R2Sqrt3RAnd4R) {
    const Packing p = hexagonal(30, 36);
    RdfOptions o;
    o.bin = 0.03;  // no shell on a bin edge: 2 / 0.03, 2 sqrt 3 / 0.03 and 4 / 0.03 are not whole
    RadialDistribution rdf(o);
    rdf.compute(p);
    EXPECT_EQ(rdf.r_max(), 5.0);  // 5 Rmax
    EXPECT_EQ(rdf.band(), 5.0);   // max(zone 4, r_max) Rmax
    // The centre window [5, 56] x [5, top - 5]: its centres and its density.
    std::size_t inside = 0;
    const double top = p.box.height;
    for (std::size_t i = 0; i < p.size(); ++i)
        inside += p.x[i] >= 5.0 && p.x[i] < p.box.width - 5.0 && p.y[i] >= 5.0 && p.y[i] < top - 5.0;
    EXPECT_EQ(rdf.centres(), inside);
    EXPECT_NEAR(rdf.density(), static_cast<double>(inside) / ((p.box.width - 10.0) * (top - 10.0)), 1e-15);
    expect_shells(rdf, {{2.0, 6}, {2.0 * std::sqrt(3.0), 6}, {4.0, 6}}, "hexagonal");
    // The first peak: g = 6 / (N rho 2 pi r dr) at the bin of 2R.
    const auto k = static_cast<std::size_t>(2.0 / 0.03);
    const double shell = std::numbers::pi * (std::pow((k + 1) * 0.03, 2) - std::pow(k * 0.03, 2));
    EXPECT_NEAR(rdf.g()[k], 6.0 / (rdf.density() * shell), 1e-9);
}

TEST(Rdf, SquareLatticeWithWallsAndPeriodicSides) {
    RdfOptions o;
    o.bin = 0.03;
    const std::vector<Shell> shells = {{2.0, 4}, {2.0 * std::sqrt(2.0), 4}, {4.0, 4}, {2.0 * std::sqrt(5.0), 8}};
    {
        RadialDistribution rdf(o);
        rdf.compute(square(25, false));
        expect_shells(rdf, shells, "square, walls");
    }
    {
        // Periodic: the centres span the whole width, the shells wrap round.
        const Packing p = square(15, true);
        RadialDistribution rdf(o);
        rdf.compute(p);
        std::size_t rows = 0;
        for (int row = 0; row < 15; ++row) rows += 1.0 + 2.0 * row >= 5.0 && 1.0 + 2.0 * row < 30.0 - 5.0;
        EXPECT_EQ(rdf.centres(), 15 * rows);
        expect_shells(rdf, shells, "square, periodic");
        // r_max above half the period is refused.
        RdfOptions far;
        far.r_max = 15.5;
        RadialDistribution wide(far);
        EXPECT_THROW(wide.compute(p), InputError);
    }
}

TEST(Rdf, SimpleCubicLatticeIn3D) {
    Packing p;
    const int n = 16;
    p.box = Container{2.0 * n, 2.0 * n, 2.0 * n, 3};
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            for (int c = 0; c < n; ++c) p.push_back(1.0 + 2.0 * a, 1.0 + 2.0 * b, 1.0 + 2.0 * c, 1.0);
    RdfOptions o;
    o.bin = 0.03;
    RadialDistribution rdf(o);
    rdf.compute(p);
    // Windows [5, 27) on each axis: centres 5, 7, ..., 25 (11 per axis).
    EXPECT_EQ(rdf.centres(), 11u * 11u * 11u);
    expect_shells(rdf,
                  {{2.0, 6}, {2.0 * std::sqrt(2.0), 12}, {2.0 * std::sqrt(3.0), 8}, {4.0, 6}, {2.0 * std::sqrt(5.0), 24},
                   {2.0 * std::sqrt(6.0), 24}},
                  "simple cubic");
}

TEST(Rdf, DefaultsAndBadOptions) {
    const Packing p = hexagonal(20, 24);
    RadialDistribution rdf;
    rdf.compute(p);
    EXPECT_EQ(rdf.bin(), 6.0 / 121.0);  // about Rmin / 20
    EXPECT_EQ(rdf.r().size(), 101u);     // ceil(5 / (6 / 121))
    EXPECT_DOUBLE_EQ(rdf.r().front(), 3.0 / 121.0);  // bin centres
    // The contact shells lie inside bins: the default splits no peak.
    expect_shells(rdf, {{2.0, 6}, {2.0 * std::sqrt(3.0), 6}, {4.0, 6}}, "hexagonal, default bins");
    EXPECT_EQ(rdf.g().size(), rdf.r().size());
    for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        RdfOptions o;
        o.r_max = bad;
        EXPECT_THROW(RadialDistribution{o}, InputError);
        o = {};
        o.bin = bad;
        EXPECT_THROW(RadialDistribution{o}, InputError);
        o = {};
        o.zone = bad;
        EXPECT_THROW(RadialDistribution{o}, InputError);
    }
    RdfOptions tiny;
    tiny.bin = 1e-9;
    RadialDistribution many(tiny);
    EXPECT_THROW(many.compute(p), InputError);  // 5e9 bins
    EXPECT_THROW(RadialDistribution{}.compute(Packing{}), InputError);
    // The same input gives the same text, bit for bit.
    RadialDistribution again;
    again.compute(p);
    EXPECT_EQ(rdf_csv_text(rdf), rdf_csv_text(again));
}

TEST(Rdf, ALooseRandomPackingHasGOneAtLargeDistances) {
    // RSA at packing fraction 0.1: hard particles without gravity, nearly an
    // ideal gas beyond a few radii (the hard-disc g at 0.1 is within 1 % of 1
    // beyond 3 R). g = 0 below 2R: no overlaps.
    // The centre window ends below the lowest column top (the top surface of
    // analyze), so the 3D box is tall enough for no 2 x 2 column to be empty.
    for (const char* make : {"--width 400 --height 400", "--dim 3 --width 40 --height 200"}) {
        const fs::path dir = scratch("rsa");
        ASSERT_EQ(run(std::string("generate ") + make +
                      " --radius 1 --method rsa --target-fraction 0.1 --seed 1 --quiet --out " + dir.string())
                      .status,
                  0);
        const auto a = run("analyze " + dir.string() + " --rdf");
        ASSERT_EQ(a.status, 0) << a.err;
        std::vector<double> r, g;
        read_rdf_csv((dir / "rdf.csv").string(), r, g);
        ASSERT_EQ(r.size(), 101u);
        double far = 0.0;
        int count = 0;
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (r[k] < 2.0) {
                EXPECT_EQ(g[k], 0.0) << make << " r " << r[k];
            }
            if (r[k] > 3.0) far += g[k], ++count;
        }
        EXPECT_NEAR(far / count, 1.0, 0.03) << make;
        // The contact value of a hard-particle gas is above 1.
        double near = 0.0;
        for (std::size_t k = 0; k < r.size(); ++k)
            if (r[k] > 2.0 && r[k] < 2.3) near += g[k] / 6.0;
        EXPECT_GT(near, 1.02) << make;
    }
}

TEST(RdfCli, AnalyzeWritesTheSameRdfCsvAndPlotDrawsIt) {
    const fs::path dir = scratch("pile");
    ASSERT_EQ(run("generate --width 120 --height 120 --radius 1 --seed 2 --quiet --out " + dir.string()).status, 0);
    ASSERT_EQ(run("analyze " + dir.string() + " --rdf").status, 0);
    const std::string first = pourpack::testing::slurp(dir / "rdf.csv");
    ASSERT_EQ(run("analyze " + dir.string() + " --rdf --json").status, 0);
    EXPECT_EQ(pourpack::testing::slurp(dir / "rdf.csv"), first);
    EXPECT_EQ(first.substr(0, 4), "r,g\n");
    // A poured pile of equal discs: the contact peak at 2R is the highest.
    std::vector<double> r, g;
    read_rdf_csv((dir / "rdf.csv").string(), r, g);
    std::size_t peak = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
        if (g[k] > g[peak]) peak = k;
    EXPECT_NEAR(r[peak], 2.0, 0.05);
    EXPECT_GT(g[peak], 5.0);
    // Options in length units; a bad one exits 2 naming it, writing nothing.
    const fs::path other = scratch("pile2");
    fs::copy(dir, other);
    fs::remove(other / "rdf.csv");
    fs::remove(other / "analysis.json");
    for (const char* bad : {"--rdf-max -1", "--rdf-max x", "--rdf-bin 0x", "--rdf-bin -0.1", "--rdf-max 1e9"}) {
        const auto res = run("analyze " + other.string() + " --rdf " + bad);
        EXPECT_EQ(res.status, 2) << bad << res.err;
        EXPECT_EQ(std::count(res.err.begin(), res.err.end(), '\n'), 1) << res.err;
        EXPECT_FALSE(fs::exists(other / "rdf.csv")) << bad;
        EXPECT_FALSE(fs::exists(other / "analysis.json")) << bad;
    }
    ASSERT_EQ(run("analyze " + other.string() + " --rdf --rdf-max 3 --rdf-bin 0.1").status, 0);
    read_rdf_csv((other / "rdf.csv").string(), r, g);
    EXPECT_EQ(r.size(), 30u);
    EXPECT_DOUBLE_EQ(r.back(), 2.95);

    // plot --what rdf: the curve's colour, and nothing drawn without rdf.csv.
    const fs::path png = scratch("rdf.png");
    const auto p = run("plot " + dir.string() + " --what rdf --out " + png.string());
    ASSERT_EQ(p.status, 0) << p.err;
    const pourpack::testing::DecodedPng img(pourpack::testing::slurp(png));
    ASSERT_TRUE(img.ok());
    std::size_t curve = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) curve += img.at(x, y) == 0xD1495B;
    EXPECT_GT(curve, 300u);
    fs::remove(other / "rdf.csv");
    const auto none = run("plot " + other.string() + " --what rdf --out " + scratch("none.png").string());
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find("rdf.csv"), std::string::npos) << none.err;
}
