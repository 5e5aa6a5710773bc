// ContactGraph::build against a brute-force O(n^2) pass over the same discs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
