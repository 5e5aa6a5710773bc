// VoronoiTessellation (voronoi.hpp) on packings whose cells are known by hand,
// against brute-force cells (the box clipped by the power half-plane of every
// other particle, O(n^2)), on poured packings (the invariants), and the
// independent file checker of validate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <set>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/voronoi.hpp"
#include "test_support.hpp"

using namespace pourpack;

namespace {

VoronoiResult tessellate(const Packing& p, double eps = 1e-9, VoronoiOptions o = {}) {
    VoronoiTessellation t(o);
    t.compute(p, ContactGraph::build(p, eps));
    return t.result();
}

std::vector<std::uint32_t> neighbours_of(const VoronoiResult& r, std::size_t i) {
    return {r.neighbour_ids.begin() + static_cast<std::ptrdiff_t>(r.neighbour_offsets[i]),
            r.neighbour_ids.begin() + static_cast<std::ptrdiff_t>(r.neighbour_offsets[i + 1])};
}

// Cell i's vertices (2D) as (x, y) pairs.
std::vector<std::array<double, 2>> polygon(const VoronoiResult& r, std::size_t i) {
    std::vector<std::array<double, 2>> out;
    for (std::size_t f = r.cells.cell_faces[i]; f < r.cells.cell_faces[i + 1]; ++f) {
        const std::size_t v = r.cells.face_vertices[f];
        out.push_back({r.cells.vertices[2 * v], r.cells.vertices[2 * v + 1]});
    }
    return out;
}

void expect_invariants(const VoronoiResult& r, const std::string& what) {
    EXPECT_LT(r.tiling_error, 1e-9) << what;
    EXPECT_EQ(r.empty_cells, 0u) << what;
    EXPECT_EQ(r.centres_outside, 0u) << what;
    EXPECT_EQ(r.contact_pairs_shared, r.contact_pairs) << what;
    EXPECT_TRUE(r.exceptions.empty()) << what << ": " << (r.exceptions.empty() ? "" : r.exceptions[0].reason);
    // The neighbour relation is symmetric.
    for (std::size_t i = 0; i < r.n; ++i)
        for (std::uint32_t j : neighbours_of(r, i)) {
            const auto nj = neighbours_of(r, j);
            ASSERT_TRUE(std::binary_search(nj.begin(), nj.end(), static_cast<std::uint32_t>(i))) << what << " " << i << "-" << j;
        }
}

// Brute force: the box (periodic: the strip x_i +- L/2) clipped by every other
// particle's power half-plane (and its images at x +- L when periodic); the
// area and the neighbours across edges longer than 1e-9.
struct BruteCell {
    double area;
    std::set<std::uint32_t> neighbours;
};
BruteCell brute_cell(const Packing& p, std::size_t i, bool plain_voronoi) {
    struct V {
        double x, y;
        long label;
    };
    const double L = p.box.width, H = p.box.height;
    const bool per = p.box.periodic;
    std::vector<V> poly = {{per ? p.x[i] - L / 2 : 0, 0, -1},
                           {per ? p.x[i] + L / 2 : L, 0, -1},
                           {per ? p.x[i] + L / 2 : L, H, -1},
                           {per ? p.x[i] - L / 2 : 0, H, -1}};
    auto cut = [&](double qx, double qy, double wq, long label) {
        const double wi = plain_voronoi ? 0.0 : p.r[i] * p.r[i];
        // Keep |v - c_i|^2 - wi <= |v - q|^2 - wq.
        auto s = [&](const V& v) {
            return (std::pow(v.x - p.x[i], 2) + std::pow(v.y - p.y[i], 2) - wi) -
                   (std::pow(v.x - qx, 2) + std::pow(v.y - qy, 2) - wq);
        };
        std::vector<V> out;
        for (std::size_t k = 0; k < poly.size(); ++k) {
            const V& a = poly[k];
            const V& b = poly[(k + 1) % poly.size()];
            const double sa = s(a), sb = s(b);
            if (sa <= 0) out.push_back(a);
            if ((sa <= 0) != (sb <= 0)) {
                const double t = sa / (sa - sb);
                out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), sa <= 0 ? label : a.label});
            }
        }
        poly = out;
    };
    for (std::size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const double wj = plain_voronoi ? 0.0 : p.r[j] * p.r[j];
        cut(p.x[j], p.y[j], wj, static_cast<long>(j));
        if (per) {
            cut(p.x[j] + L, p.y[j], wj, static_cast<long>(j));
            cut(p.x[j] - L, p.y[j], wj, static_cast<long>(j));
        }
    }
    BruteCell c{0.0, {}};
    for (std::size_t k = 0; k < poly.size(); ++k) {
        const V& a = poly[k];
        const V& b = poly[(k + 1) % poly.size()];
        c.area += 0.5 * (a.x * b.y - a.y * b.x);
        if (a.label >= 0 && std::hypot(b.x - a.x, b.y - a.y) > 1e-9) c.neighbours.insert(static_cast<std::uint32_t>(a.label));
    }
    return c;
}

// Non-overlapping discs at random places (radii uniform on [rlo, rhi]).
Packing random_discs(std::size_t n, double L, double H, double rlo, double rhi, bool periodic, unsigned seed) {
    Packing p;
    p.box = {L, H};
    p.box.periodic = periodic;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    while (p.size() < n) {
        const double r = rlo + (rhi - rlo) * u(rng);
        const double x = periodic ? L * u(rng) : r + (L - 2 * r) * u(rng);
        const double y = r + (H - 2 * r) * u(rng);
        bool ok = true;
        for (std::size_t j = 0; j < p.size() && ok; ++j)
            ok = std::hypot(p.box.min_image(0, x - p.x[j]), y - p.y[j]) > r + p.r[j];
        if (ok) p.push_back(x, y, r);
    }
    return p;
}

}  // namespace

TEST(Voronoi2D, SquareLatticeGivesSquaresOfSide2R) {
    const double R = 1.5;
    Packing p;
    p.box = {8 * 2 * R, 8 * 2 * R};
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) p.push_back((2 * i + 1) * R, (2 * j + 1) * R, R);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "square");
    EXPECT_EQ(r.contact_pairs, 2u * 8 * 7);
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(r.measure[i], 4 * R * R, 1e-12) << i;
        EXPECT_NEAR(r.local_packing_fraction[i], std::numbers::pi / 4, 1e-12);
        const auto poly = polygon(r, i);
        ASSERT_EQ(poly.size(), 4u) << i;  // the four-cell vertices leave no degenerate edge
        for (const auto& v : poly) {
            EXPECT_NEAR(std::abs(v[0] - p.x[i]), R, 1e-12);
            EXPECT_NEAR(std::abs(v[1] - p.y[i]), R, 1e-12);
        }
        const int col = static_cast<int>(i % 8), row = static_cast<int>(i / 8);
        const unsigned expect = 4u - (col == 0 || col == 7) - (row == 0 || row == 7);
        EXPECT_EQ(r.neighbours[i], expect) << i;
        EXPECT_EQ(r.contacts_shared[i], r.contacts[i]);
    }
    // 4-cell vertices: the interior mean is 4, not Euler's 6.
    VoronoiOptions o;
    o.zone = 1.2;  // centres at least 1.8 from the walls and the lid: all but the outer ring
    const VoronoiResult inner = tessellate(p, 1e-9, o);
    EXPECT_EQ(inner.interior_n, 36u);
    EXPECT_DOUBLE_EQ(inner.neighbour_stats.mean, 4.0);
    EXPECT_DOUBLE_EQ(inner.neighbour_stats.std, 0.0);
}

TEST(Voronoi2D, HexagonalPatchGivesRegularHexagons) {
    // Periodic in x (12 R wide), 8 rows; the rows away from floor and lid
    // are regular hexagons of area 2 sqrt(3) R^2 and circumradius 2R/sqrt(3).
    const double R = 1.0, dy = std::sqrt(3.0) * R;
    const int cols = 6, rows = 8;
    Packing p;
    p.box = {2 * R * cols, 2 * R + (rows - 1) * dy};
    p.box.periodic = true;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) p.push_back(std::fmod((2 * i + 1 + (j % 2)) * R, p.box.width), R + j * dy, R);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "hexagonal");
    std::size_t hexagons = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const int row = static_cast<int>(i) / cols;
        if (row == 0 || row == rows - 1) continue;
        ++hexagons;
        EXPECT_NEAR(r.measure[i], 2 * std::sqrt(3.0) * R * R, 1e-12) << i;
        EXPECT_EQ(r.neighbours[i], 6u) << i;
        EXPECT_EQ(r.contacts[i], 6u) << i;
        EXPECT_EQ(r.contacts_shared[i], 6u) << i;
        const auto poly = polygon(r, i);
        ASSERT_EQ(poly.size(), 6u);
        for (const auto& v : poly) EXPECT_NEAR(std::hypot(v[0] - p.x[i], v[1] - p.y[i]), 2 * R / std::sqrt(3.0), 1e-12);
        EXPECT_NEAR(r.local_packing_fraction[i], std::numbers::pi / (2 * std::sqrt(3.0)), 1e-12);
    }
    EXPECT_EQ(hexagons, 36u);
}

TEST(Voronoi2D, TouchingDiscsOfRadii1And3ShareAnEdgeThroughTheTangencyPoint) {
    Packing p;
    p.box = {12, 10};
    p.push_back(4, 5, 1);
    p.push_back(8, 5, 3);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "two discs");
    // The radical axis: (x-4)^2 - 1 = (x-8)^2 - 9 at x = 5, the tangency
    // point; the plain bisector would be x = 6 (areas 60 and 60).
    EXPECT_NEAR(r.measure[0], 50.0, 1e-12);
    EXPECT_NEAR(r.measure[1], 70.0, 1e-12);
    EXPECT_EQ(r.contact_pairs, 1u);
    EXPECT_EQ(r.contact_pairs_shared, 1u);
    bool found = false;
    for (std::size_t f = r.cells.cell_faces[0]; f < r.cells.cell_faces[1]; ++f) {
        if (r.cells.face_neighbour[f] != 1) continue;
        found = true;
        EXPECT_NEAR(r.cells.face_extent[f], 10.0, 1e-12);
        const std::size_t v = r.cells.face_vertices[f];
        EXPECT_NEAR(r.cells.vertices[2 * v], 5.0, 1e-12);  // the edge x = 5 holds (5, 5)
    }
    EXPECT_TRUE(found);
}

TEST(Voronoi2D, EqualRadiiGiveThePlainVoronoiDiagram) {
    const Packing p = random_discs(150, 60, 50, 1.0, 1.0, false, 7);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "equal radii");
    for (std::size_t i = 0; i < p.size(); ++i) {
        const BruteCell b = brute_cell(p, i, /*plain_voronoi=*/true);
        EXPECT_NEAR(r.measure[i], b.area, 1e-9) << i;
        const auto nb = neighbours_of(r, i);
        EXPECT_EQ(std::set<std::uint32_t>(nb.begin(), nb.end()), b.neighbours) << i;
    }
}

TEST(Voronoi2D, PolydisperseMatchesBruteForceLaguerreCells) {
    for (const bool periodic : {false, true}) {
        const Packing p = random_discs(200, 70, 50, 0.3, 2.5, periodic, 11);
        const VoronoiResult r = tessellate(p);
        expect_invariants(r, periodic ? "periodic" : "walls");
        std::size_t differs_from_plain = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const BruteCell b = brute_cell(p, i, false);
            EXPECT_NEAR(r.measure[i], b.area, 1e-9) << i;
            const auto nb = neighbours_of(r, i);
            EXPECT_EQ(std::set<std::uint32_t>(nb.begin(), nb.end()), b.neighbours) << i;
            if (std::abs(brute_cell(p, i, true).area - b.area) > 1e-6) ++differs_from_plain;
        }
        EXPECT_GT(differs_from_plain, 100u);  // the weights matter
    }
}

TEST(Voronoi2D, PouredPackingsKeepTheInvariants) {
    for (const bool periodic : {false, true}) {
        DepositionOptions o;
        o.box = {160, 120};
        o.box.periodic = periodic;
        o.radii = RadiusDistribution::uniform(2.0, 5.0);
        o.seed = 3;
        Deposition d(o);
        d.compute();
        const Packing& p = d.packing();
        const VoronoiResult r = tessellate(p, 1e-6 * 2.0);
        expect_invariants(r, periodic ? "poured periodic" : "poured");
        EXPECT_GT(r.contact_pairs, p.size());
        // Euler: three cells at every vertex make the bulk mean 6.
        EXPECT_NEAR(r.neighbour_stats.mean, 6.0, 0.15);
        EXPECT_GT(r.interior_n, 100u);
        // Disjoint discs lie inside their own power cells (in disc i, the
        // power of i is <= 0, that of any other disc >= 0).
        for (double phi : r.local_packing_fraction) {
            EXPECT_GT(phi, 0.0);
            EXPECT_LE(phi, 1.0 + 1e-12);
        }
    }
}

TEST(Voronoi2D, OpenTopAndASingleRowAreTiled) {
    Packing row;
    row.box = {20, std::numeric_limits<double>::infinity()};
    for (int i = 0; i < 5; ++i) row.push_back(2 + 4 * i, 2, 2);  // collinear centres
    const VoronoiResult r = tessellate(row);
    expect_invariants(r, "row");
    EXPECT_DOUBLE_EQ(r.height, 4.0);  // the highest top
    for (std::size_t i = 0; i < row.size(); ++i) EXPECT_NEAR(r.measure[i], 16.0, 1e-12);
    Packing one;
    one.box = {10, 10};
    one.push_back(5, 5, 1);
    EXPECT_NEAR(tessellate(one).measure[0], 100.0, 1e-12);
}

TEST(Voronoi3D, SimpleCubicLatticeGivesCubes) {
    const double R = 1.0;
    Packing p;
    p.box = {10, 10, 10, 3};
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) p.push_back(1 + 2 * i, 1 + 2 * j, 1 + 2 * k, R);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "simple cubic");
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(r.measure[i], 8.0, 1e-9) << i;
        EXPECT_NEAR(r.local_packing_fraction[i], std::numbers::pi / 6, 1e-9);
        EXPECT_EQ(r.cells.cell_faces[i + 1] - r.cells.cell_faces[i], 6u);
        for (std::size_t f = r.cells.cell_faces[i]; f < r.cells.cell_faces[i + 1]; ++f)
            EXPECT_NEAR(r.cells.face_extent[f], 4.0, 1e-9);
    }
    EXPECT_EQ(r.neighbours[62], 6u);  // the middle sphere
}

TEST(Voronoi3D, FccLatticeGivesRhombicDodecahedra) {
    const double R = 1.0, a = 2 * std::sqrt(2.0) * R;  // cubic cell of fcc
    const int m = 3, layers = 6;
    Packing p;
    p.box = {m * a, (layers + 0.5) * a, m * a, 3};  // width, height, depth
    p.box.periodic = true;
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i)
                for (const auto& b : basis) p.push_back((i + b[0]) * a, (j + b[1]) * a, (k + b[2] + 0.5) * a, R);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "fcc");
    std::size_t bulk = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.z[i] < 1.6 * a || p.z[i] > (layers - 1.1) * a) continue;
        ++bulk;
        EXPECT_NEAR(r.measure[i], 4 * std::sqrt(2.0) * R * R * R, 1e-9) << i;
        EXPECT_EQ(r.neighbours[i], 12u) << i;
        EXPECT_EQ(r.contacts[i], 12u) << i;
        EXPECT_EQ(r.contacts_shared[i], 12u) << i;
        EXPECT_NEAR(r.local_packing_fraction[i], std::numbers::pi / (3 * std::sqrt(2.0)), 1e-9);
    }
    EXPECT_GT(bulk, 100u);
}

TEST(Voronoi3D, TouchingSpheresOfRadii1And3ShareAFaceAtTheTangencyPlane) {
    Packing p;
    p.box = {12, 10, 10, 3};
    p.push_back(4, 5, 5, 1);
    p.push_back(8, 5, 5, 3);
    const VoronoiResult r = tessellate(p);
    expect_invariants(r, "two spheres");
    EXPECT_NEAR(r.measure[0], 500.0, 1e-9);  // the plane x = 5
    EXPECT_NEAR(r.measure[1], 700.0, 1e-9);
}

TEST(Voronoi3D, PouredPackingsKeepTheInvariants) {
    for (const bool periodic : {false, true}) {
        DepositionOptions o;
        o.box = {10, 10, 10, 3};
        o.box.periodic = periodic;
        o.radii = RadiusDistribution::uniform(0.5, 1.0);
        o.seed = 5;
        Deposition d(o);
        d.compute();
        const Packing& p = d.packing();
        const VoronoiResult r = tessellate(p, 1e-6 * 0.5);
        expect_invariants(r, periodic ? "3D periodic" : "3D walls");
        EXPECT_GT(r.contact_pairs, 2 * p.size());
        for (double phi : r.local_packing_fraction) EXPECT_LE(phi, 1.0 + 1e-12);  // each sphere inside its cell
    }
}

TEST(VoronoiCheck, AcceptsTheWrittenFilesAndCatchesEveryCorruption) {
    pourpack::testing::TempDir dir("voronoi");
    for (const int dim : {2, 3}) {
        Packing p;
        if (dim == 2) {
            DepositionOptions o;  // a poured packing: its discs touch
            o.box = {50, 40};
            o.radii = RadiusDistribution::uniform(1.0, 2.5);
            o.seed = 4;
            Deposition d(o);
            d.compute();
            p = d.packing();
        } else {
            p.box = {6, 6, 6, 3};
            for (int k = 0; k < 3; ++k)
                for (int j = 0; j < 3; ++j)
                    for (int i = 0; i < 3; ++i) p.push_back(1 + 2 * i, 1 + 2 * j, 1 + 2 * k, 1.0);
        }
        const ContactGraph g = ContactGraph::build(p, 1e-6);
        VoronoiTessellation t;
        t.compute(p, g);
        const auto v = (dir.path() / "voronoi.csv").string(), c = (dir.path() / "cells.csv").string();
        write_voronoi_csv(v, t.result(), {});
        write_cells_csv(c, t.result(), {});
        const VoronoiCheck ok = check_voronoi_files(v, c, p, g);
        EXPECT_EQ(ok.failures, 0u) << dim << ": " << (ok.examples.empty() ? "" : ok.examples[0]);
        EXPECT_TRUE(ok.cells_checked);
        const std::string vtext = pourpack::testing::slurp(v), ctext = pourpack::testing::slurp(c);

        // A measure changed: the tiling and that cell's vertices disagree.
        std::string bad = vtext;
        const std::size_t row = bad.find('\n') + 1, comma = bad.find(',', row) + 1;
        bad.replace(comma, bad.find(',', comma) - comma, "1.5");
        pourpack::testing::spit(v, bad);
        EXPECT_GE(check_voronoi_files(v, c, p, g).failures, 2u) << dim;
        pourpack::testing::spit(v, vtext);

        // A contact's face relabelled as a wall: the pair shares no face.
        const auto it = std::find_if(g.edges().begin(), g.edges().end(), [&](const Edge& x) { return x.row < p.size(); });
        ASSERT_NE(it, g.edges().end());
        const Edge e = *it;
        const std::string needle = std::to_string(e.col + 1) + "," + std::to_string(e.row + 1) + ",";
        std::string cut;
        std::istringstream in(ctext);
        for (std::string line; std::getline(in, line);) {
            const auto first = line.find(',');
            const auto second = line.find(',', first + 1);
            const auto third = line.find(',', second + 1);
            if (line.compare(0, first + 1, std::to_string(e.col + 1) + ",") == 0 &&
                line.substr(second + 1, third - second - 1) == std::to_string(e.row + 1))
                line = line.substr(0, second + 1) + "floor" + line.substr(third);
            cut += line + "\n";
        }
        ASSERT_NE(cut, ctext) << needle;
        pourpack::testing::spit(c, cut);
        const VoronoiCheck broken = check_voronoi_files(v, c, p, g);
        EXPECT_GE(broken.failures, 1u) << dim;

        // A vertex moved outward: convexity, or the measure, fails.
        std::string moved = ctext;
        const std::size_t last = moved.rfind(',', moved.size() - 2) + 1;
        moved.replace(last, moved.size() - 1 - last, "0.25");
        pourpack::testing::spit(c, moved);
        EXPECT_GE(check_voronoi_files(v, c, p, g).failures, 1u) << dim;
        std::filesystem::remove(c);
        EXPECT_EQ(check_voronoi_files(v, c, p, g).failures, 0u) << dim;  // without cells.csv: the rows' counts
        EXPECT_FALSE(check_voronoi_files(v, c, p, g).cells_checked);
    }
}
