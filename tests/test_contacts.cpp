// ContactGraph::build against a brute-force O(n^2) pass over the same discs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "geometry/neighbour_grid.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/random.hpp"
#include "test_support.hpp"

using namespace pourpack;

namespace {

std::vector<Edge> brute_force(const Packing& p, double eps) {
    std::vector<Edge> e;
    const auto n = static_cast<std::uint32_t>(p.size());
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = 0; j < i; ++j)
            if (std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]) <= p.r[i] + p.r[j] + eps) e.push_back({i, j});
    // The 2D wall nodes of SPEC section 2, written out: floor, left, right, lid.
    for (std::uint32_t i = 0; i < n; ++i) {
        if (p.y[i] - p.r[i] <= eps) e.push_back({n + 0, i});
        if (p.x[i] - p.r[i] <= eps) e.push_back({n + 1, i});
        if (p.box.width - p.x[i] - p.r[i] <= eps) e.push_back({n + 2, i});
        if (p.box.has_lid() && p.box.height - p.y[i] - p.r[i] <= eps) e.push_back({n + 3, i});
    }
    std::sort(e.begin(), e.end(), [](Edge a, Edge b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    return e;
}

Packing random_discs(std::uint64_t seed, std::size_t n, double L, double H, double rmin, double rmax) {
    Packing p;
    p.box = {L, H};
    SplitMix64 g(seed);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = rmin + (rmax - rmin) * g.uniform();
        p.push_back(r + (L - 2 * r) * g.uniform(), r + (H - 2 * r) * g.uniform(), r);
    }
    return p;
}

}  // namespace

TEST(ContactGraph, MatchesBruteForceOnRandomDiscs) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        // Dense random discs (overlapping freely) so that there are many pairs.
        const Packing p = random_discs(seed, 400, 60, 40, 0.5, 2.0);
        const double eps = 0.05 * static_cast<double>(seed % 4);
        const ContactGraph g = ContactGraph::build(p, eps);
        EXPECT_EQ(g.edges(), brute_force(p, eps)) << "seed " << seed;
        EXPECT_GT(g.edges().size(), 400u);
    }
}

TEST(ContactGraph, ExactTangenciesAndWallsWithinEps) {
    Packing p;
    p.box = {10, 10};
    p.push_back(1, 1, 1);        // floor + left wall
    p.push_back(3, 1, 1);        // touches disc 0 exactly, floor
    p.push_back(9, 9, 1);        // right wall + lid
    p.push_back(5, 5 + 1e-7, 1); // free
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    const std::vector<Edge> want{{1, 0}, {4, 0}, {4, 1}, {5, 0}, {6, 2}, {7, 2}};
    EXPECT_EQ(g.edges(), want);
    EXPECT_EQ(g.nodes(), 8u);
    EXPECT_EQ(g.coordination(), (std::vector<std::uint32_t>{1, 1, 0, 0}));
    EXPECT_EQ(g.wall_contacts(), (WallCounts{2, 1, 1, 0, 0, 1}));  // floor, left, right, (front, back), lid
    EXPECT_EQ(g.wall_node(Wall::Lid), 7u);
}

TEST(ContactGraph, OpenTopHasNoLidContacts) {
    Packing p;
    p.box = {10, std::numeric_limits<double>::infinity()};
    p.push_back(5, 1, 1);
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    EXPECT_EQ(g.edges(), (std::vector<Edge>{{1, 0}}));
}

TEST(ContactGraph, NarrowBoxWithOneColumnOfCells) {
    const Packing p = random_discs(7, 200, 4.5, 200, 1.0, 2.0);
    const ContactGraph g = ContactGraph::build(p, 0.01);
    EXPECT_EQ(g.edges(), brute_force(p, 0.01));
}

// The one constructor for edges from elsewhere refuses each kind of bad edge,
// naming it 1-based as in the files (3 discs: nodes 1..7, walls 4..7).
TEST(ContactGraph, ConstructorRefusesBadEdgesNamingThem) {
    using pourpack::testing::expect_input_error;
    expect_input_error([] { (void)ContactGraph(3, {{1, 0}, {0, 1}}); }, {"(1, 2)", "row must exceed the column"});
    expect_input_error([] { (void)ContactGraph(3, {{2, 2}}); }, {"(3, 3)", "row must exceed the column"});
    expect_input_error([] { (void)ContactGraph(3, {{7, 0}}); }, {"(8, 1)", "past the last node 7"});
    expect_input_error([] { (void)ContactGraph(3, {{6, 5}}); }, {"(7, 6)", "joins two walls"});
    expect_input_error([] { (void)ContactGraph(3, {{4, 3}}); }, {"(5, 4)", "joins two walls"});
    expect_input_error([] { (void)ContactGraph(3, {{2, 1}, {1, 0}, {2, 1}}); }, {"(3, 2)", "listed twice"});
    expect_input_error([] { (void)ContactGraph(3, {}, 4); }, {"dimension must be 2 or 3, got 4"});
    // 3D: six walls, nodes 4..9; (9, 3) is the lid over disc 3.
    expect_input_error([] { (void)ContactGraph(3, {{9, 2}}, 3); }, {"(10, 3)", "past the last node 9"});
    EXPECT_EQ(ContactGraph(3, {{8, 2}}, 3).wall_of_node(8), Wall::Lid);
    // Accepted edges come back sorted.
    const ContactGraph g(3, {{6, 2}, {2, 0}, {3, 1}, {1, 0}});
    EXPECT_EQ(g.edges(), (std::vector<Edge>{{1, 0}, {2, 0}, {3, 1}, {6, 2}}));
    EXPECT_EQ(g.wall_contacts(), (WallCounts{1, 0, 0, 0, 0, 1}));
}

namespace {

// A cell of more than 256 particles whose volume exceeds 4 times the room
// they could fill without overlapping is refused (the guard of
// docs/foreign-packings.md); below either bound the contacts are built.
Packing crowd(std::size_t n, double spread, double r) {
    Packing p;
    p.box = Container{100.0, 100.0};
    for (std::size_t i = 0; i < n; ++i)
        p.push_back(50.0 + spread * static_cast<double>(i % 17) / 17.0, 50.0 + spread * static_cast<double>(i / 17) / 17.0, r);
    return p;
}

TEST(ContactGraph, RefusesACrowdOfCoincidentOrMassivelyOverlappingParticles) {
    // 300 unit discs within 0.2 of a point: about 70 times their room.
    pourpack::testing::expect_input_error([] { ContactGraph::build(crowd(300, 0.2, 1.0), 1e-9); },
                                          {"contacts: 300 discs crowd at (50, 50)", "times the area", "limit 4",
                                           "more than 256 in a cell", "docs/foreign-packings.md"});
    // 300 coincident spheres.
    Packing s;
    s.box = Container{10.0, 10.0, 10.0, 3, false};
    for (int i = 0; i < 300; ++i) s.push_back(5.0, 5.0, 5.0, 1.0);
    pourpack::testing::expect_input_error([&] { ContactGraph::build(s, 1e-9); },
                                          {"contacts: 300 spheres crowd at (5, 5, 5)", "times the volume"});
    // 256 coincident discs are few enough to be built: every pair touches.
    const ContactGraph few = ContactGraph::build(crowd(256, 0.0, 1.0), 1e-9);
    EXPECT_EQ(few.edges().size(), 256u * 255u / 2u);
}

TEST(ContactGraph, ACellOfManySmallTouchingDiscsIsNoCrowd) {
    // 400 discs of radius 0.5 on a touching square lattice beside one disc of
    // radius 10 (cells of side 20): more than 256 in a cell, none overlapping.
    Packing p;
    p.box = Container{100.0, 100.0};
    p.push_back(80.0, 10.0, 10.0);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j) p.push_back(0.5 + i, 0.5 + j, 0.5);
    const ContactGraph g = ContactGraph::build(p, 1e-9);
    std::size_t disc_pairs = 0;
    for (const Edge& e : g.edges()) disc_pairs += e.row < g.discs();
    EXPECT_EQ(disc_pairs, 2u * 20u * 19u);  // the lattice's neighbours
}

// ---------------------------------------------------------- NeighbourGrid

using detail::NeighbourGrid;
using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

struct GridCase {
    int dim = 2;
    std::array<NeighbourGrid::Axis, 3> axes{};
    std::vector<double> c[3];
    std::size_t size() const { return c[0].size(); }
    void add(double x, double y, double z = 0.0) {
        c[0].push_back(x);
        c[1].push_back(y);
        c[2].push_back(z);
    }
};

// The squared distance written out on its own: std::remainder for the
// minimum image.
double plain_distance2(const GridCase& t, std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (int a = 0; a < t.dim; ++a) {
        double d = t.c[a][i] - t.c[a][j];
        const double L = t.axes[static_cast<std::size_t>(a)].period;
        if (L > 0.0) d = std::remainder(d, L);
        d2 += d * d;
    }
    return d2;
}

// The grid's pairs (i > j) within `cutoff` against every pair's; the cutoff
// is at most a cell side along every axis.
void expect_grid_finds_every_pair(const GridCase& t, double cutoff) {
    NeighbourGrid grid;
    grid.build(t.dim, t.size(), {t.c[0].data(), t.c[1].data(), t.c[2].data()}, t.axes);
    PairSet found, expected;
    for (std::size_t i = 0; i < t.size(); ++i) {
        std::vector<std::uint32_t> near;
        grid.for_each_near(i, [&](std::uint32_t j) { near.push_back(j); });
        std::sort(near.begin(), near.end());
        EXPECT_TRUE(std::adjacent_find(near.begin(), near.end()) == near.end()) << "particle " << i << " met twice";
        EXPECT_TRUE(std::binary_search(near.begin(), near.end(), static_cast<std::uint32_t>(i)));
        grid.for_each_earlier(i, [&](std::uint32_t j) {
            ASSERT_LT(j, i);
            if (grid.distance2(i, j) <= cutoff * cutoff) found.insert({static_cast<std::uint32_t>(i), j});
        });
        for (std::size_t j = 0; j < i; ++j) {
            const double d2 = grid.distance2(i, j);
            EXPECT_NEAR(d2, plain_distance2(t, i, j), 1e-9 * (1.0 + d2));
            if (d2 <= cutoff * cutoff) expected.insert({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
        }
    }
    EXPECT_EQ(found, expected);
    EXPECT_FALSE(expected.empty());
    std::size_t members = 0;
    for (std::size_t k = 0; k < grid.cell_count(); ++k) {
        for (const std::uint32_t i : grid.cell(k)) EXPECT_EQ(grid.cell_of(i), k);
        members += grid.cell(k).size();
    }
    EXPECT_EQ(members, t.size());
}

NeighbourGrid::Axis open_axis(double origin, double side, std::size_t cells) { return {origin, side, cells, 0.0}; }
NeighbourGrid::Axis wrapped_axis(double L, std::size_t cells) {
    return {0.0, L / static_cast<double>(cells), cells, L};
}

GridCase random_case(std::uint64_t seed, int dim, std::size_t n, const std::array<NeighbourGrid::Axis, 3>& axes) {
    GridCase t;
    t.dim = dim;
    t.axes = axes;
    SplitMix64 g(seed);
    for (std::size_t i = 0; i < n; ++i) {
        double v[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < dim; ++a) {
            const auto& ax = axes[static_cast<std::size_t>(a)];
            const double span = ax.side * static_cast<double>(ax.cells);
            // Open axes: some points before the first cell and past the last.
            v[a] = ax.period > 0.0 ? span * g.uniform() : ax.origin - 0.5 * ax.side + (span + ax.side) * g.uniform();
        }
        t.add(v[0], v[1], v[2]);
    }
    return t;
}

TEST(NeighbourGrid, FindsThePairsOfBruteForce2D) {
    // Open on both axes; the last axis as ContactGraph grows it (origin 0,
    // cells past the highest point clamp into the last).
    expect_grid_finds_every_pair(random_case(1, 2, 600, {open_axis(-2.0, 1.0, 12), open_axis(0.0, 1.0, 9), {}}), 1.0);
    // Periodic along x, cells larger than the cutoff.
    expect_grid_finds_every_pair(random_case(2, 2, 600, {wrapped_axis(10.0, 7), open_axis(0.0, 1.5, 6), {}}), 1.2);
    expect_grid_finds_every_pair(random_case(3, 2, 400, {wrapped_axis(10.0, 10), open_axis(0.0, 1.0, 10), {}}), 1.0);
}

TEST(NeighbourGrid, FindsThePairsOfBruteForce3D) {
    expect_grid_finds_every_pair(random_case(4, 3, 800, {open_axis(0.0, 1.0, 6), open_axis(1.0, 1.0, 5), open_axis(0.0, 1.0, 7)}),
                                 1.0);
    expect_grid_finds_every_pair(
        random_case(5, 3, 800, {wrapped_axis(6.0, 6), wrapped_axis(5.0, 4), open_axis(0.0, 1.25, 5)}), 1.0);
}

TEST(NeighbourGrid, PeriodicAxesOfOneTwoAndThreeCells) {
    for (const std::size_t m : {1u, 2u, 3u}) {
        SCOPED_TRACE("cells along the periodic axes: " + std::to_string(m));
        const double L = 3.0 * static_cast<double>(m);  // cells of side 3, exactly as wide as the box when m = 1
        const double cutoff = std::min(0.5 * L, 3.0);
        expect_grid_finds_every_pair(random_case(10 + m, 2, 200, {wrapped_axis(L, m), open_axis(0.0, 3.0, 4), {}}),
                                     cutoff);
        expect_grid_finds_every_pair(
            random_case(20 + m, 3, 200, {wrapped_axis(L, m), wrapped_axis(L, m), open_axis(0.0, 3.0, 3)}), cutoff);
    }
    // A box exactly one cell wide and open: every particle meets every other.
    expect_grid_finds_every_pair(random_case(30, 2, 100, {open_axis(0.0, 4.0, 1), open_axis(0.0, 4.0, 1), {}}), 4.0);
}

TEST(NeighbourGrid, PointsOnCellBoundaries) {
    // A lattice of spacing 1 on cells of side 1: every point on a cell
    // boundary, neighbours exactly a cutoff apart (found: distance <= cutoff).
    // An open axis also has points on its far edge (x = 5 of 5 cells: the
    // last cell's); a periodic axis has its centres in [0, L), x = 0 and
    // x = L - 1 neighbours across the boundary.
    for (const bool periodic : {false, true}) {
        SCOPED_TRACE(periodic ? "periodic x" : "open x");
        GridCase t;
        t.dim = 2;
        t.axes = {periodic ? wrapped_axis(5.0, 5) : open_axis(0.0, 1.0, 5), open_axis(0.0, 1.0, 4), {}};
        for (int i = 0; i < (periodic ? 5 : 6); ++i)
            for (int j = 0; j <= 4; ++j) t.add(i, j);
        expect_grid_finds_every_pair(t, 1.0);
        GridCase t3;
        t3.dim = 3;
        t3.axes = {periodic ? wrapped_axis(4.0, 4) : open_axis(0.0, 1.0, 4), periodic ? wrapped_axis(3.0, 3) : open_axis(0.0, 1.0, 3),
                   open_axis(0.0, 1.0, 3)};
        for (int i = 0; i < (periodic ? 4 : 5); ++i)
            for (int j = 0; j < (periodic ? 3 : 4); ++j)
                for (int k = 0; k <= 3; ++k) t3.add(i, j, k);
        expect_grid_finds_every_pair(t3, 1.0);
    }
}

TEST(NeighbourGrid, EmptyAndReused) {
    NeighbourGrid grid;
    const double none = 0.0;
    grid.build(2, 0, {&none, &none, &none}, {open_axis(0.0, 1.0, 3), open_axis(0.0, 1.0, 3), {}});
    EXPECT_EQ(grid.cell_count(), 9u);
    for (std::size_t k = 0; k < grid.cell_count(); ++k) EXPECT_TRUE(grid.cell(k).empty());
    const std::vector<double> x{0.5, 2.5}, y{0.5, 0.5};
    grid.build(2, 2, {x.data(), y.data(), nullptr}, {open_axis(0.0, 1.0, 3), open_axis(0.0, 1.0, 1), {}});
    EXPECT_EQ(grid.cell_count(), 3u);
    EXPECT_EQ(grid.cell(0).size(), 1u);
    EXPECT_EQ(grid.cell(2).size(), 1u);
    std::size_t met = 0;
    grid.for_each_near(0, [&](std::uint32_t) { ++met; });
    EXPECT_EQ(met, 1u);  // particle 1 is two cells away
}

}  // namespace
