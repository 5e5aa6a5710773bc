// validate() on hand-built packings: each case breaks one invariant of SPEC
// section 5 and must fail exactly that check, while the others pass.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/validate.hpp"

using namespace pourpack;

namespace {

constexpr double kEps = 1e-6;
const double kSqrt3 = std::sqrt(3.0);

// The 2D wall nodes of SPEC section 2 (0-based): floor n, left n+1, right n+2, lid n+3.
std::uint32_t wall_node(std::size_t n, Wall w) {
    const int offset = w == Wall::Floor ? 0 : w == Wall::Left ? 1 : w == Wall::Right ? 2 : 3;
    return static_cast<std::uint32_t>(n + static_cast<std::size_t>(offset));
}

/// The contact matrix by brute force, written out here independently of the
/// library: all pairs within r_i + r_j + eps, all walls within eps.
ContactGraph brute_force_matrix(const Packing& p, double eps) {
    const std::size_t n = p.size();
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            const double d = std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]);
            if (d <= p.r[i] + p.r[j] + eps) edges.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
        }
        if (p.y[i] - p.r[i] <= eps) edges.push_back({wall_node(n, Wall::Floor), static_cast<std::uint32_t>(i)});
        if (p.x[i] - p.r[i] <= eps) edges.push_back({wall_node(n, Wall::Left), static_cast<std::uint32_t>(i)});
        if (p.box.width - p.x[i] - p.r[i] <= eps)
            edges.push_back({wall_node(n, Wall::Right), static_cast<std::uint32_t>(i)});
        if (p.box.has_lid() && p.box.height - p.y[i] - p.r[i] <= eps)
            edges.push_back({wall_node(n, Wall::Lid), static_cast<std::uint32_t>(i)});
    }
    return ContactGraph(n, std::move(edges));
}

const ValidationReport::Check* find_check(const ValidationReport& report, const std::string& name) {
    for (const auto& c : report.checks)
        if (c.name == name) return &c;
    return nullptr;
}

std::string describe(const ValidationReport& report) {
    std::string s;
    for (const auto& c : report.checks) {
        s += c.name + ": " + std::to_string(c.failures) + "\n";
        for (const auto& e : c.examples) s += "    " + e + "\n";
    }
    return s;
}

/// Every check in `names_present` exists; exactly those in `failing` fail.
void expect_failing(const ValidationReport& report, const std::set<std::string>& failing,
                    std::vector<std::string> present = {"inside", "overlap", "stable", "matrix"}) {
    for (const auto& name : present) EXPECT_NE(find_check(report, name), nullptr) << "no check " << name;
    for (const auto& name : failing) {
        const auto* c = find_check(report, name);
        ASSERT_NE(c, nullptr) << "no check " << name;
        EXPECT_GT(c->failures, 0u) << name << " should fail\n" << describe(report);
        EXPECT_FALSE(c->examples.empty()) << name;
        EXPECT_LE(c->examples.size(), 10u) << name;
    }
    for (const auto& c : report.checks)
        if (!failing.count(c.name)) {
            EXPECT_EQ(c.failures, 0u) << c.name << " should pass\n" << describe(report);
            EXPECT_TRUE(c.examples.empty()) << c.name;
        }
    EXPECT_EQ(report.ok(), failing.empty());
}

bool any_example_contains(const ValidationReport& report, const std::string& check, const std::string& needle) {
    const auto* c = find_check(report, check);
    if (c == nullptr) return false;
    return std::any_of(c->examples.begin(), c->examples.end(),
                       [&](const std::string& e) { return e.find(needle) != std::string::npos; });
}

ValidationReport run(const Packing& p, const ContactGraph& g, const RadiusDistribution* radii = nullptr) {
    ValidationOptions o;
    o.eps = kEps;
    o.radii = radii;
    return validate(p, g, o);
}

ValidationReport run(const Packing& p, const RadiusDistribution* radii = nullptr) {
    return run(p, brute_force_matrix(p, kEps), radii);
}

/// Two unit discs on the floor, touching; and a third resting on both.
Packing pyramid() {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(4.0, 1.0, 1.0);
    p.push_back(3.0, 1.0 + kSqrt3, 1.0);
    return p;
}

/// A hexagonal patch built row by row: even rows of k discs span the box
/// wall to wall, odd rows of k-1 sit in their hollows. Every disc above the
/// first row rests on two discs of the row below, or on one and a side wall.
/// The contacts are listed from the lattice structure, not from distances.
struct Lattice {
    Packing packing;
    std::vector<Edge> edges;
};

Lattice hex_lattice(std::size_t k, std::size_t rows, double r) {
    Lattice out;
    Packing& p = out.packing;
    p.box = Container{2.0 * r * static_cast<double>(k), std::numeric_limits<double>::infinity()};
    std::vector<std::size_t> row_start;
    for (std::size_t m = 0; m < rows; ++m) {
        row_start.push_back(p.size());
        const double y = r + static_cast<double>(m) * kSqrt3 * r;
        const std::size_t count = m % 2 == 0 ? k : k - 1;
        for (std::size_t c = 0; c < count; ++c) {
            const double x = (m % 2 == 0 ? r : 2.0 * r) + 2.0 * r * static_cast<double>(c);
            p.push_back(x, y, r);
        }
    }
    row_start.push_back(p.size());
    const std::size_t n = p.size();
    auto add = [&](std::size_t a, std::size_t b) {
        out.edges.push_back({static_cast<std::uint32_t>(std::max(a, b)), static_cast<std::uint32_t>(std::min(a, b))});
    };
    for (std::size_t m = 0; m < rows; ++m) {
        const std::size_t s = row_start[m], e = row_start[m + 1];
        for (std::size_t i = s; i + 1 < e; ++i) add(i, i + 1);
        if (m == 0)
            for (std::size_t i = s; i < e; ++i) add(i, wall_node(n, Wall::Floor));
        if (m % 2 == 0) {
            add(s, wall_node(n, Wall::Left));
            add(e - 1, wall_node(n, Wall::Right));
        } else {
            // Odd disc c touches discs c and c+1 of the even rows around it.
            for (std::size_t c = 0; c + s < e; ++c) {
                add(s + c, row_start[m - 1] + c);
                add(s + c, row_start[m - 1] + c + 1);
                if (m + 1 < rows) {
                    add(s + c, row_start[m + 1] + c);
                    add(s + c, row_start[m + 1] + c + 1);
                }
            }
        }
    }
    std::sort(out.edges.begin(), out.edges.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    return out;
}

}  // namespace

TEST(Validate, ReportsTheFourChecksWithoutDistribution) {
    const auto report = run(pyramid());
    ASSERT_EQ(report.checks.size(), 4u);
    EXPECT_EQ(report.checks[0].name, "inside");
    EXPECT_EQ(report.checks[1].name, "overlap");
    EXPECT_EQ(report.checks[2].name, "stable");
    EXPECT_EQ(report.checks[3].name, "matrix");
    EXPECT_EQ(find_check(report, "radii"), nullptr);
}

TEST(Validate, EmptyPackingIsValid) {
    Packing p;
    expect_failing(run(p, ContactGraph(0, {})), {});
}

TEST(Validate, DiscsOnTheFloorAreValid) {
    Packing p;
    p.box = Container{20.0, 5.0};
    p.push_back(1.0, 1.0, 1.0);   // touches the left wall
    p.push_back(5.0, 0.5, 0.5);
    p.push_back(8.0, 2.0, 2.0);
    p.push_back(18.5, 1.5, 1.5);  // touches the right wall
    const ContactGraph g = brute_force_matrix(p, kEps);
    // The matrix really has the wall contacts (the brute force is not empty).
    EXPECT_EQ(g.edges().size(), 6u);
    expect_failing(run(p, g), {});
}

TEST(Validate, DiscOnTwoEarlierDiscsIsValid) {
    const Packing p = pyramid();
    const ContactGraph g(3, {{1, 0}, {2, 0}, {2, 1}, {3, 0}, {3, 1}});
    expect_failing(run(p, g), {});
}

TEST(Validate, DiscOnTwoUnequalEarlierDiscsIsValid) {
    Packing p;
    p.box = Container{20.0, 20.0};
    p.push_back(3.0, 3.0, 3.0);
    p.push_back(8.0, 1.0, 1.0);
    // Resting on both: solve |c - c0| = 5, |c - c1| = 3.
    const double x0 = 3.0, y0 = 3.0, x1 = 8.0, y1 = 1.0, d0 = 5.0, d1 = 3.0;
    const double dx = x1 - x0, dy = y1 - y0, d = std::hypot(dx, dy);
    const double a = (d0 * d0 - d1 * d1 + d * d) / (2.0 * d);
    const double h = std::sqrt(d0 * d0 - a * a);
    const double mx = x0 + a * dx / d, my = y0 + a * dy / d;
    p.push_back(mx - h * dy / d, my + h * dx / d, 2.0);
    ASSERT_GT(p.y[2], 3.0);
    ASSERT_GT(p.x[2], 3.0);  // between its supports
    ASSERT_LT(p.x[2], 8.0);
    expect_failing(run(p), {});
}

TEST(Validate, SupportsPlacedAfterTheDiscFailStable) {
    Packing p;
    p.box = Container{10.0, 10.0};
    const Packing ok = pyramid();
    p.push_back(ok.x[2], ok.y[2], ok.r[2]);  // the top disc first
    p.push_back(ok.x[0], ok.y[0], ok.r[0]);
    p.push_back(ok.x[1], ok.y[1], ok.r[1]);
    const auto report = run(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "stable", "disc 1 ")) << describe(report);
}

TEST(Validate, FloatingDiscFailsStable) {
    Packing p = pyramid();
    p.push_back(8.0, 5.0, 1.0);
    const auto report = run(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "stable", "disc 4 ")) << describe(report);
}

TEST(Validate, DiscBalancedOnOneDiscFailsStable) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(5.0, 1.0, 1.0);
    p.push_back(5.0 + 2.0 * std::cos(1.0), 1.0 + 2.0 * std::sin(1.0), 1.0);  // leaning on it
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(2.0, 3.0, 1.0);  // exactly on top: unstable equilibrium
    const auto report = run(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 2u);
}

TEST(Validate, DiscOnTwoDiscsOnTheSameSideFailsStable) {
    // Disc 3 touches two earlier discs, but both are to its left.
    Packing p;
    p.box = Container{20.0, 20.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(2.0, 3.0, 1.0);  // exactly on top of disc 1: unstable itself
    p.push_back(2.0 + kSqrt3, 2.0, 1.0);
    const auto report = run(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 2u);
    EXPECT_TRUE(any_example_contains(report, "stable", "disc 3 ")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "stable", "earlier contacts: disc 1, disc 2")) << describe(report);
}

TEST(Validate, DiscWedgedBetweenALowerDiscAndASideWallIsValid) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 2.0, 2.0);                          // floor and left wall
    p.push_back(1.0, 2.0 + std::sqrt(8.0), 1.0);         // left wall and disc 1
    p.push_back(8.0, 2.0, 2.0);                          // floor and right wall
    p.push_back(9.0, 2.0 + std::sqrt(8.0), 1.0);         // right wall and disc 3
    const auto report = run(p);
    expect_failing(report, {});
    // The same discs away from the wall would roll off.
    Packing q = p;
    q.x[2] -= 2.0;
    q.x[3] -= 2.0;
    const auto rolled = run(q);
    expect_failing(rolled, {"stable"});
    EXPECT_EQ(find_check(rolled, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(rolled, "stable", "disc 4 ")) << describe(rolled);
}

TEST(Validate, OverlapFails) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(3.9, 1.0, 1.0);  // overlaps disc 1 by 0.1
    const auto report = run(p);
    expect_failing(report, {"overlap"});
    EXPECT_EQ(find_check(report, "overlap")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "overlap", "overlaps disc 1")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "overlap", "by 0.1")) << describe(report);
}

TEST(Validate, OverlapWithinToleranceIsAccepted) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(4.0 - 1e-11, 1.0, 1.0);  // below 1e-9 * Rmax
    expect_failing(run(p), {});
}

TEST(Validate, DiscOutsideTheBoxFailsInside) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(9.5, 1.0, 1.0);  // crosses the right wall by 0.5
    const auto report = run(p);
    expect_failing(report, {"inside"});
    EXPECT_EQ(find_check(report, "inside")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "inside", "right wall by 0.5")) << describe(report);
}

TEST(Validate, LidIsCheckedOnlyWhenTheBoxHasOne) {
    Packing p;
    p.box = Container{10.0, 10.0};
    p.push_back(2.0, 1.0, 1.0);
    p.push_back(4.0, 1.0, 1.0);
    p.push_back(3.0, 1.0 + kSqrt3, 1.0);
    p.box.height = 3.5;  // the top disc pokes above the lid
    const auto report = run(p);
    expect_failing(report, {"inside"});
    EXPECT_TRUE(any_example_contains(report, "inside", "lid")) << describe(report);
    p.box.height = std::numeric_limits<double>::infinity();
    expect_failing(run(p), {});
}

TEST(Validate, NonFiniteDiscFailsInside) {
    Packing p = pyramid();
    p.push_back(std::nan(""), 5.0, 1.0);
    const ContactGraph g(4, {{1, 0}, {2, 0}, {2, 1}, {4, 0}, {4, 1}});
    expect_failing(run(p, g), {"inside"});
}

TEST(Validate, MissingContactFailsMatrix) {
    const Packing p = pyramid();
    const ContactGraph g(3, {{1, 0}, {2, 0}, {3, 0}, {3, 1}});  // 3-2 left out
    const auto report = run(p, g);
    expect_failing(report, {"matrix"});
    EXPECT_EQ(find_check(report, "matrix")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact disc 3 - disc 2")) << describe(report);
    EXPECT_FALSE(any_example_contains(report, "matrix", "extra contact")) << describe(report);
}

TEST(Validate, MissingWallContactFailsMatrix) {
    const Packing p = pyramid();
    const ContactGraph g(3, {{1, 0}, {2, 0}, {2, 1}, {3, 0}});  // floor - disc 2 left out
    const auto report = run(p, g);
    expect_failing(report, {"matrix"});
    EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact floor wall - disc 2")) << describe(report);
}

TEST(Validate, ExtraContactFailsMatrix) {
    Packing p = pyramid();
    p.push_back(8.0, 1.0, 1.0);
    std::vector<Edge> edges = {{1, 0}, {2, 0}, {2, 1}, {4, 0}, {4, 1}, {4, 3}};
    edges.push_back({3, 1});  // disc 4 - disc 2: 2 apart from touching
    const auto report = run(p, ContactGraph(4, edges));
    expect_failing(report, {"matrix"});
    EXPECT_EQ(find_check(report, "matrix")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "matrix", "extra contact disc 4 - disc 2")) << describe(report);
    EXPECT_FALSE(any_example_contains(report, "matrix", "missing contact")) << describe(report);
}

TEST(Validate, MissingAndExtraAreReportedSeparately) {
    Packing p = pyramid();
    // A near miss: a gap of 10 * eps is not a contact.
    p.push_back(6.0 + 10.0 * kEps, 1.0, 1.0);
    // Matrix: 4-2 (a near miss) and left wall - 1 listed, 3-1 left out.
    const ContactGraph g(4, {{1, 0}, {2, 1}, {3, 1}, {4, 0}, {4, 1}, {4, 3}, {5, 0}});
    const auto report = run(p, g);
    expect_failing(report, {"matrix"});
    const auto* m = find_check(report, "matrix");
    EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact disc 3 - disc 1")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "matrix", "extra contact disc 4 - disc 2")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "matrix", "extra contact left wall - disc 1")) << describe(report);
    EXPECT_EQ(m->failures, 3u) << describe(report);
}

TEST(Validate, LidContactOnlyWithALid) {
    Packing p;
    p.box = Container{10.0, 2.0};
    p.push_back(5.0, 1.0, 1.0);  // floor and lid
    const ContactGraph with_lid(1, {{1, 0}, {4, 0}});
    expect_failing(run(p, with_lid), {});
    expect_failing(run(p, ContactGraph(1, {{1, 0}})), {"matrix"});
    p.box.height = std::numeric_limits<double>::infinity();
    expect_failing(run(p, with_lid), {"matrix"});
    expect_failing(run(p, ContactGraph(1, {{1, 0}})), {});
}

TEST(Validate, WrongMatrixSizeFailsMatrix) {
    const Packing p = pyramid();
    const auto report = run(p, ContactGraph(2, {{1, 0}}));
    expect_failing(report, {"matrix"});
    EXPECT_TRUE(any_example_contains(report, "matrix", "nodes")) << describe(report);
}

TEST(Validate, RadiusOutsideTheDistributionFailsRadii) {
    const Packing p = pyramid();
    const RadiusDistribution mono = RadiusDistribution::mono(1.0);
    expect_failing(run(p, &mono), {}, {"inside", "overlap", "stable", "matrix", "radii"});
    const RadiusDistribution other = RadiusDistribution::mono(1.5);
    const auto report = run(p, &other);
    expect_failing(report, {"radii"});
    EXPECT_EQ(find_check(report, "radii")->failures, 3u);
    const RadiusDistribution uniform = RadiusDistribution::uniform(0.5, 0.9);
    expect_failing(run(p, &uniform), {"radii"});
}

namespace {

/// Discs of the given radii side by side on the floor, none touching.
Packing row_on_floor(const std::vector<double>& radii) {
    Packing p;
    double x = 0.0;
    for (double r : radii) {
        x += r + 1.0;
        p.push_back(x, r, r);
        x += r;
    }
    p.box = Container{x + 1.0, std::numeric_limits<double>::infinity()};
    return p;
}

}  // namespace

TEST(Validate, UniformRadiiPassAndFailKolmogorovSmirnov) {
    const RadiusDistribution uniform = RadiusDistribution::uniform(3.0, 7.0);
    const std::size_t n = 400;
    std::vector<double> good, bad;
    for (std::size_t i = 0; i < n; ++i) {
        good.push_back(3.0 + 4.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n));
        bad.push_back(3.0 + 1.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n));  // all in [3, 4]
    }
    const std::vector<std::string> all = {"inside", "overlap", "stable", "matrix", "radii"};
    expect_failing(run(row_on_floor(good), &uniform), {}, all);
    const auto report = run(row_on_floor(bad), &uniform);
    expect_failing(report, {"radii"}, all);
    EXPECT_EQ(find_check(report, "radii")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "radii", "Kolmogorov")) << describe(report);
    // Below 50 discs the KS test is skipped; the range still counts.
    bad.resize(40);
    expect_failing(run(row_on_floor(bad), &uniform), {}, all);
    bad.push_back(7.5);
    expect_failing(run(row_on_floor(bad), &uniform), {"radii"}, all);
}

TEST(Validate, MixtureRadiiMustBeOneOfTheComponents) {
    const RadiusDistribution mix = RadiusDistribution::mixture({3.5, 7.0}, {0.7, 0.3});
    const std::vector<std::string> all = {"inside", "overlap", "stable", "matrix", "radii"};
    std::vector<double> radii;
    for (int i = 0; i < 60; ++i) radii.push_back(i % 3 == 0 ? 7.0 : 3.5);
    expect_failing(run(row_on_floor(radii), &mix), {}, all);
    radii[10] = 5.0;  // in range but no component
    const auto report = run(row_on_floor(radii), &mix);
    expect_failing(report, {"radii"}, all);
    EXPECT_EQ(find_check(report, "radii")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "radii", "disc 11 ")) << describe(report);
}

TEST(Validate, HexagonalLatticeIsValid) {
    const Lattice lat = hex_lattice(12, 9, 0.75);
    const ContactGraph g(lat.packing.size(), lat.edges);
    expect_failing(run(lat.packing, g), {});
    // The lattice's own edge list agrees with the brute force.
    EXPECT_EQ(brute_force_matrix(lat.packing, kEps).edges(), g.edges());
}

TEST(Validate, ExamplesAreCapped) {
    Lattice lat = hex_lattice(30, 6, 1.0);
    // Drop every contact: many missing ones, at most 10 examples.
    const auto report = run(lat.packing, ContactGraph(lat.packing.size(), {}));
    expect_failing(report, {"matrix"});
    EXPECT_EQ(find_check(report, "matrix")->failures, lat.edges.size());
    EXPECT_EQ(find_check(report, "matrix")->examples.size(), 10u);
    // Shift every disc of the top row down: they all overlap.
    for (std::size_t i = lat.packing.size() - 30; i < lat.packing.size(); ++i) lat.packing.y[i] -= 0.5;
    const auto overlapping = run(lat.packing, ContactGraph(lat.packing.size(), lat.edges));
    EXPECT_GE(find_check(overlapping, "overlap")->failures, 30u);
    EXPECT_EQ(find_check(overlapping, "overlap")->examples.size(), 10u);
}

// A large packing in a tall narrow column (the case a sweep along x alone
// would make quadratic: the test's time limit would catch that) is valid, and
// one disc moved into its neighbour deep inside it is found.
TEST(Validate, LargeTallPackingIsValidAndAnOverlapInsideIsFound) {
    Lattice lat = hex_lattice(40, 5000, 7.0);  // ~200k discs
    const ContactGraph g(lat.packing.size(), lat.edges);
    expect_failing(run(lat.packing, g), {});
    // Rows alternate 40 and 39 discs: disc i opens even row 2500, against the
    // left wall. Moved 0.5 right it overlaps its neighbour in the row (by 0.5)
    // and the first discs of the rows below and above (centres 7 right and
    // 7 sqrt 3 away: by 14 - sqrt(6.5^2 + 147) = 0.24).
    const std::size_t i = 2500 * 79 / 2;
    ASSERT_EQ(lat.packing.x[i], 7.0);
    lat.packing.x[i] += 0.5;
    const auto report = run(lat.packing, g);
    const auto* overlap = find_check(report, "overlap");
    ASSERT_NE(overlap, nullptr);
    EXPECT_EQ(overlap->failures, 3u) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "overlap", "disc " + std::to_string(i + 1) + " ")) << describe(report);
}

// ======================================================================
// Spheres (SPEC section 6) and periodic side boundaries (SPEC section 7).

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The 3D wall nodes of SPEC section 6 (0-based): floor n, left n+1, right n+2,
// front n+3, back n+4, lid n+5.
std::uint32_t node3(std::size_t n, int offset) { return static_cast<std::uint32_t>(n + static_cast<std::size_t>(offset)); }

double wrap_d(double d, double L, bool periodic) { return periodic ? d - L * std::round(d / L) : d; }

/// The 3D contact matrix by brute force, written out here independently of
/// the library: all pairs within r_i + r_j + eps (minimum image along x and y
/// when periodic), all walls within eps (no side walls when periodic).
ContactGraph brute_force_matrix_3d(const Packing& p, double eps) {
    const std::size_t n = p.size();
    const double L = p.box.width, W = p.box.depth;
    const bool per = p.box.periodic;
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < n; ++i) {
        const auto u = static_cast<std::uint32_t>(i);
        for (std::size_t j = 0; j < i; ++j) {
            const double dx = wrap_d(p.x[i] - p.x[j], L, per), dy = wrap_d(p.y[i] - p.y[j], W, per);
            const double d = std::sqrt(dx * dx + dy * dy + (p.z[i] - p.z[j]) * (p.z[i] - p.z[j]));
            if (d <= p.r[i] + p.r[j] + eps) edges.push_back({u, static_cast<std::uint32_t>(j)});
        }
        if (p.z[i] - p.r[i] <= eps) edges.push_back({node3(n, 0), u});
        if (!per) {
            if (p.x[i] - p.r[i] <= eps) edges.push_back({node3(n, 1), u});
            if (L - p.x[i] - p.r[i] <= eps) edges.push_back({node3(n, 2), u});
            if (p.y[i] - p.r[i] <= eps) edges.push_back({node3(n, 3), u});
            if (W - p.y[i] - p.r[i] <= eps) edges.push_back({node3(n, 4), u});
        }
        if (p.box.has_lid() && p.box.height - p.z[i] - p.r[i] <= eps) edges.push_back({node3(n, 5), u});
    }
    return ContactGraph(n, std::move(edges), 3);
}

ValidationReport run3(const Packing& p, const ContactGraph& g) {
    ValidationOptions o;
    o.eps = kEps;
    return validate(p, g, o);
}
ValidationReport run3(const Packing& p) { return run3(p, brute_force_matrix_3d(p, kEps)); }

Packing box3d(double L, double W, double H = kInf, bool periodic = false) {
    Packing p;
    p.box = Container{L, H, W, 3};
    p.box.periodic = periodic;
    return p;
}

/// Three unit spheres on the floor, pairwise touching (an equilateral
/// triangle of side 2 around (cx, cy)), and a fourth resting on all three.
/// Coordinates are wrapped into [0, L) x [0, W) when `wrap`.
Packing tetrahedron(Packing p, double cx, double cy, bool top_first = false, bool wrap = false) {
    const double s = 2.0 / std::sqrt(3.0);  // circumradius of the triangle
    auto w = [&](double v, double L) { return wrap ? v - L * std::floor(v / L) : v; };
    const double top_z = 1.0 + 2.0 * std::sqrt(2.0 / 3.0);
    if (top_first) p.push_back(w(cx, p.box.width), w(cy, p.box.depth), top_z, 1.0);
    for (int k = 0; k < 3; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 3.0;
        p.push_back(w(cx + s * std::cos(a), p.box.width), w(cy + s * std::sin(a), p.box.depth), 1.0, 1.0);
    }
    if (!top_first) p.push_back(w(cx, p.box.width), w(cy, p.box.depth), top_z, 1.0);
    return p;
}

DepositionOptions pour3(double L, double W, double H, std::uint64_t count, RadiusDistribution radii,
                        std::uint64_t seed) {
    DepositionOptions o;
    o.box = Container{L, H, W, 3};
    o.radii = std::move(radii);
    o.count = count;
    o.seed = seed;
    o.max_failures = 300;
    return o;
}

const std::vector<std::string> kAllChecks = {"inside", "overlap", "stable", "matrix", "radii"};

/// Runs the deposition and validates its packing with the matrix the files
/// would carry, the exact radii check included.
struct Poured {
    Packing packing;
    ContactGraph graph;
    ValidationReport report;
    double eps;
    std::uint64_t locked;  ///< placements the engine itself reports as degenerate
};

Poured pour_and_validate(const DepositionOptions& o) {
    Deposition dep(o);
    dep.compute();
    Poured out;
    out.packing = dep.packing();
    out.eps = 1e-6 * o.radii.rmin();
    out.graph = ContactGraph::build(out.packing, out.eps, o.neck);
    ValidationOptions v;
    v.eps = out.eps;
    v.neck = o.neck;
    v.radii = &dep.options().radii;
    v.draws_known = true;
    v.seed = o.seed;
    v.attempts = dep.stats().attempts;
    out.report = validate(out.packing, out.graph, v);
    out.locked = dep.stats().locked;
    return out;
}

/// A poured packing is valid, except that a placement the engine reports as
/// locked (it found no motion although the contacts do not hold the sphere:
/// an engine defect, counted in DepositionStats::locked) may fail "stable".
void expect_valid_pour(const Poured& r, const std::string& what) {
    for (const auto& name : kAllChecks) EXPECT_NE(find_check(r.report, name), nullptr) << name;
    if (r.locked == 0) {
        EXPECT_TRUE(r.report.ok()) << what << "\n" << describe(r.report);
        return;
    }
    for (const auto& c : r.report.checks) {
        if (c.name == "stable")
            EXPECT_LE(c.failures, r.locked) << what << "\n" << describe(r.report);
        else
            EXPECT_EQ(c.failures, 0u) << what << " " << c.name << "\n" << describe(r.report);
    }
}

}  // namespace

TEST(Validate3d, TetrahedronIsValidAndNamesSpheres) {
    const Packing p = tetrahedron(box3d(10.0, 8.0), 5.0, 4.0);
    const ContactGraph g = brute_force_matrix_3d(p, kEps);
    // 3 floor contacts, 3 base pairs, 3 top-base pairs.
    EXPECT_EQ(g.edges().size(), 9u);
    expect_failing(run3(p, g), {});
}

TEST(Validate3d, OverlapFailsAndNamesTheSphereWithItsCoordinates) {
    Packing p = box3d(10.0, 10.0);
    p.push_back(2.0, 5.0, 1.0, 1.0);
    p.push_back(3.9, 5.0, 1.0, 1.0);  // 0.1 into sphere 1
    const auto report = run3(p);
    expect_failing(report, {"overlap"});
    EXPECT_EQ(find_check(report, "overlap")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "overlap", "sphere 2 (x=3.9, y=5, z=1, r=1) overlaps sphere 1"))
        << describe(report);
    EXPECT_TRUE(any_example_contains(report, "overlap", "by 0.1")) << describe(report);
    // An overlap along y and z is found just as well.
    Packing q = box3d(10.0, 10.0);
    q.push_back(5.0, 5.0, 1.0, 1.0);
    q.push_back(5.0, 5.3, 2.5, 1.0);  // sitting on top, too low
    const auto r2 = run3(q);
    EXPECT_EQ(find_check(r2, "overlap")->failures, 1u) << describe(r2);
}

TEST(Validate3d, FloatingSphereFailsStable) {
    Packing p = tetrahedron(box3d(10.0, 10.0), 5.0, 5.0);
    p.push_back(8.0, 8.0, 5.0, 1.0);
    const auto report = run3(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "stable", "sphere 5 (x=8, y=8, z=5, r=1) is not held up")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "stable", "no earlier sphere or side wall touches it")) << describe(report);
}

TEST(Validate3d, SupportsPlacedAfterTheSphereFailStable) {
    const Packing p = tetrahedron(box3d(10.0, 10.0), 5.0, 5.0, /*top_first=*/true);
    const auto report = run3(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "stable", "sphere 1 ")) << describe(report);
}

TEST(Validate3d, SphereOnTwoSpheresOnlyFailsStable) {
    // In 2D this is the pyramid, at rest; a sphere in the groove of two
    // spheres rolls along it.
    Packing p = box3d(10.0, 10.0);
    p.push_back(4.0, 5.0, 1.0, 1.0);
    p.push_back(6.0, 5.0, 1.0, 1.0);
    p.push_back(5.0, 5.0, 1.0 + kSqrt3, 1.0);
    const auto report = run3(p);
    expect_failing(report, {"stable"});
    EXPECT_EQ(find_check(report, "stable")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "stable", "sphere 3 ")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "stable", "earlier contacts: sphere 1, sphere 2")) << describe(report);
    // The same three as a 2D packing are valid (the 2D rule is unchanged).
    Packing d;
    d.box = Container{10.0, 10.0};
    d.push_back(4.0, 1.0, 1.0);
    d.push_back(6.0, 1.0, 1.0);
    d.push_back(5.0, 1.0 + kSqrt3, 1.0);
    expect_failing(run(d), {});
}

TEST(Validate3d, SphereDeadCentreOnAnotherFailsStable) {
    Packing p = box3d(10.0, 10.0);
    p.push_back(5.0, 5.0, 1.0, 1.0);
    p.push_back(5.0, 5.0, 3.0, 1.0);
    const auto report = run3(p);
    expect_failing(report, {"stable"});
    EXPECT_TRUE(any_example_contains(report, "stable", "sphere 2 ")) << describe(report);
}

TEST(Validate3d, SphereOnTwoSpheresAndASideWall) {
    // Two unit spheres against the left wall, touching; a sphere of radius
    // 0.8 on both and against the wall: up is strictly inside the cone.
    Packing p = box3d(10.0, 10.0);
    p.push_back(1.0, 4.0, 1.0, 1.0);
    p.push_back(1.0, 6.0, 1.0, 1.0);
    p.push_back(0.8, 5.0, 1.0 + std::sqrt(2.2), 0.8);
    const auto report = run3(p);
    expect_failing(report, {});
    const ContactGraph g = brute_force_matrix_3d(p, kEps);
    EXPECT_NE(std::find(g.edges().begin(), g.edges().end(), Edge{node3(3, 1), 2}), g.edges().end());
    // A unit sphere there touches the wall with a zero force: it rolls off.
    Packing q = box3d(10.0, 10.0);
    q.push_back(1.0, 4.0, 1.0, 1.0);
    q.push_back(1.0, 6.0, 1.0, 1.0);
    q.push_back(1.0, 5.0, 1.0 + kSqrt3, 1.0);
    expect_failing(run3(q), {"stable"});
    // Away from the wall the small sphere falls.
    Packing f = p;
    f.x[2] += 0.5;
    f.z[2] = 1.0 + std::sqrt(3.24 - 0.3 * 0.3 - 1.0);
    const auto away = run3(f);
    expect_failing(away, {"stable"});
}

TEST(Validate3d, SphereThroughASideWallFailsInside) {
    Packing p = box3d(10.0, 6.0);
    p.push_back(5.0, 3.0, 1.0, 1.0);
    p.push_back(2.0, 5.5, 1.0, 1.0);  // through the back wall (y = 6) by 0.5
    auto report = run3(p);
    expect_failing(report, {"inside"});
    EXPECT_EQ(find_check(report, "inside")->failures, 1u);
    EXPECT_TRUE(any_example_contains(report, "inside", "sphere 2 (x=2, y=5.5, z=1, r=1) crosses the back wall by 0.5"))
        << describe(report);
    p.y[1] = 0.75;  // through the front wall (y = 0)
    report = run3(p);
    EXPECT_TRUE(any_example_contains(report, "inside", "front wall by 0.25")) << describe(report);
    p.y[1] = 3.0;
    p.x[1] = 9.2;  // through the right wall
    report = run3(p);
    EXPECT_TRUE(any_example_contains(report, "inside", "right wall by 0.2")) << describe(report);
    p.x[1] = 8.0;
    p.z[1] = 0.9;  // through the floor
    report = run3(p);
    EXPECT_TRUE(any_example_contains(report, "inside", "floor wall by 0.1")) << describe(report);
    p.z[1] = 1.0;
    p.box.height = 1.5;  // both under a lid at 1.5: through it by 0.5
    report = run3(p);
    EXPECT_EQ(find_check(report, "inside")->failures, 2u) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "inside", "lid wall by 0.5")) << describe(report);
}

TEST(Validate3d, NonFiniteOrMissingCoordinateFailsInside) {
    Packing p = tetrahedron(box3d(10.0, 10.0), 5.0, 5.0);
    p.push_back(1.0, 1.0, std::nan(""), 1.0);
    ContactGraph g = brute_force_matrix_3d(tetrahedron(box3d(10.0, 10.0), 5.0, 5.0), kEps);
    std::vector<Edge> edges = g.edges();
    for (Edge& e : edges)
        if (e.row >= 4) ++e.row;  // one more particle before the walls
    expect_failing(run3(p, ContactGraph(5, edges, 3)), {"inside"});
    p.z.pop_back();  // z missing for the last sphere: reads as NaN
    expect_failing(run3(p, ContactGraph(5, edges, 3)), {"inside"});
}

TEST(Validate3d, MissingAndExtraMatrixEntriesFailMatrix) {
    Packing p = tetrahedron(box3d(10.0, 10.0), 5.0, 5.0);
    p.push_back(9.0, 9.0, 1.0, 1.0);  // in the back right corner: floor, right, back
    const ContactGraph full = brute_force_matrix_3d(p, kEps);
    expect_failing(run3(p, full), {});
    {
        std::vector<Edge> edges = full.edges();
        const auto it = std::find(edges.begin(), edges.end(), Edge{3, 0});  // top - first base sphere
        ASSERT_NE(it, edges.end());
        edges.erase(it);
        const auto report = run3(p, ContactGraph(5, edges, 3));
        expect_failing(report, {"matrix"});
        EXPECT_EQ(find_check(report, "matrix")->failures, 1u);
        EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact sphere 4 - sphere 1")) << describe(report);
    }
    {
        std::vector<Edge> edges = full.edges();
        const auto it = std::find(edges.begin(), edges.end(), Edge{node3(5, 4), 4});  // back wall
        ASSERT_NE(it, edges.end());
        edges.erase(it);
        const auto report = run3(p, ContactGraph(5, edges, 3));
        expect_failing(report, {"matrix"});
        EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact back wall - sphere 5")) << describe(report);
    }
    {
        std::vector<Edge> edges = full.edges();
        edges.push_back({4, 3});                // the corner sphere and the top: far apart
        edges.push_back({node3(5, 3), 4});      // the front wall and the corner sphere
        const auto report = run3(p, ContactGraph(5, edges, 3));
        expect_failing(report, {"matrix"});
        EXPECT_EQ(find_check(report, "matrix")->failures, 2u);
        EXPECT_TRUE(any_example_contains(report, "matrix", "extra contact sphere 5 - sphere 4")) << describe(report);
        EXPECT_TRUE(any_example_contains(report, "matrix", "extra contact front wall - sphere 5")) << describe(report);
    }
    // A 2D matrix (n + 4 nodes) does not fit a 3D packing (n + 6).
    const auto report = run3(p, ContactGraph(5, {}, 2));
    expect_failing(report, {"matrix"});
    EXPECT_TRUE(any_example_contains(report, "matrix", "the packing needs 11 (5 spheres and 6 walls)")) << describe(report);
}

TEST(Validate3d, NeckContactsUseTheContactRadius) {
    // Two spheres of radius 1 with a neck of 0.6 touch at 2 * 0.8 = 1.6.
    Packing p = box3d(10.0, 10.0);
    p.push_back(4.0, 5.0, 1.0, 1.0);
    p.push_back(5.6, 5.0, 1.0, 1.0);
    ValidationOptions o;
    o.eps = kEps;
    o.neck = 0.6;
    const ContactGraph g(2, {{1, 0}, {node3(2, 0), 0}, {node3(2, 0), 1}}, 3);
    expect_failing(validate(p, g, o), {});
    o.neck = 0.0;  // as hard spheres they overlap (the listed pair is still a contact)
    expect_failing(validate(p, g, o), {"overlap"});
}

// ---------------------------------------------------------------- periodic

TEST(Validate3dPeriodic, PairTouchingThroughTheBoundaryMustBeInTheMatrix) {
    Packing p = box3d(10.0, 10.0, kInf, /*periodic=*/true);
    p.push_back(0.5, 5.0, 1.0, 1.0);  // no left wall: x < r is fine
    p.push_back(8.5, 5.0, 1.0, 1.0);  // 2 from sphere 1 through x = 0
    p.push_back(5.0, 9.6, 1.0, 1.0);  // through y = W: touches nothing
    const ContactGraph g = brute_force_matrix_3d(p, kEps);
    ASSERT_NE(std::find(g.edges().begin(), g.edges().end(), Edge{1, 0}), g.edges().end());
    expect_failing(run3(p, g), {});
    // The graph the library builds agrees.
    EXPECT_EQ(ContactGraph::build(p, kEps).edges(), g.edges());
    // Left out: a missing contact.
    const ContactGraph without(3, {{node3(3, 0), 0}, {node3(3, 0), 1}, {node3(3, 0), 2}}, 3);
    const auto report = run3(p, without);
    expect_failing(report, {"matrix"});
    EXPECT_TRUE(any_example_contains(report, "matrix", "missing contact sphere 2 - sphere 1")) << describe(report);
    // A side wall listed in a periodic box is an extra contact.
    std::vector<Edge> edges = g.edges();
    edges.push_back({node3(3, 1), 0});
    const auto walls = run3(p, ContactGraph(3, edges, 3));
    expect_failing(walls, {"matrix"});
    EXPECT_TRUE(any_example_contains(walls, "matrix", "extra contact left wall - sphere 1")) << describe(walls);
    // The same packing with side walls: sphere 1 crosses the left wall, sphere 3 the back one.
    Packing q = p;
    q.box.periodic = false;
    const auto walled = run3(q);
    expect_failing(walled, {"inside"});
    EXPECT_EQ(find_check(walled, "inside")->failures, 2u) << describe(walled);
}

TEST(Validate3dPeriodic, OverlapThroughTheBoundaryFails) {
    Packing p = box3d(10.0, 10.0, kInf, true);
    p.push_back(5.0, 0.2, 1.0, 1.0);
    p.push_back(5.0, 8.7, 1.0, 1.0);  // 1.5 apart through y = 0
    const auto report = run3(p);
    expect_failing(report, {"overlap"});
    EXPECT_TRUE(any_example_contains(report, "overlap", "sphere 2 (x=5, y=8.7, z=1, r=1) overlaps sphere 1")) << describe(report);
    EXPECT_TRUE(any_example_contains(report, "overlap", "by 0.5")) << describe(report);
}

TEST(Validate3dPeriodic, CentreOutsideThePeriodFailsInside) {
    Packing p = box3d(10.0, 10.0, kInf, true);
    p.push_back(10.0, 5.0, 1.0, 1.0);  // x = L is x = 0: stored in [0, L)
    p.push_back(5.0, -0.1, 1.0, 1.0);
    const auto report = run3(p);
    expect_failing(report, {"inside"});
    EXPECT_EQ(find_check(report, "inside")->failures, 2u);
    EXPECT_TRUE(any_example_contains(report, "inside", "sphere 1 (x=10, y=5, z=1, r=1) has its centre outside [0, 10) along the periodic x axis"))
        << describe(report);
    EXPECT_TRUE(any_example_contains(report, "inside", "periodic y axis")) << describe(report);
}

TEST(Validate3dPeriodic, SphereHeldThroughTheCornerIsValid) {
    // A tetrahedron around the corner (0, 0): its base spheres lie on both
    // sides of both boundaries, the top at (0, 0).
    const Packing p = tetrahedron(box3d(9.0, 9.0, kInf, true), 0.0, 0.0, false, /*wrap=*/true);
    const ContactGraph g = brute_force_matrix_3d(p, kEps);
    EXPECT_EQ(g.edges().size(), 9u);
    expect_failing(run3(p, g), {});
    // The top placed first is held by later spheres only.
    const Packing q = tetrahedron(box3d(9.0, 9.0, kInf, true), 0.0, 0.0, true, true);
    const auto report = run3(q);
    expect_failing(report, {"stable"});
    EXPECT_TRUE(any_example_contains(report, "stable", "sphere 1 ")) << describe(report);
    // Without wrapping, the top would have no support at all.
    Packing w = p;
    w.box.periodic = false;
    EXPECT_GT(find_check(run3(w), "stable")->failures, 0u);
}

TEST(Validate3dPeriodic, SmallPeriodsFindEveryPairOnce) {
    // A period of 2.5 cells or less along x: the cells around meet; no pair
    // may be counted twice (the overlap count is exact).
    Packing p = box3d(4.1, 20.0, kInf, true);
    p.push_back(0.5, 5.0, 1.0, 1.0);
    p.push_back(2.4, 5.0, 1.0, 1.0);  // overlaps sphere 1 directly (1.9 apart)
    p.push_back(3.9, 6.0, 1.0, 1.0);  // overlaps sphere 1 through x = 0 (1.22) and sphere 2 (1.80)
    const auto report = run3(p);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const double dx = wrap_d(p.x[i] - p.x[j], 4.1, true), dy = p.y[i] - p.y[j];
            if (std::sqrt(dx * dx + dy * dy) < 2.0 - 1e-9) ++expected;
        }
    ASSERT_EQ(expected, 3u);
    EXPECT_EQ(find_check(report, "overlap")->failures, expected) << describe(report);
}

TEST(Validate2dPeriodic, DiscsTouchingThroughTheBoundary) {
    // validate is generic: a 2D periodic box (not generated yet) works too.
    Packing p;
    p.box = Container{10.0, kInf};
    p.box.periodic = true;
    p.push_back(0.0, 1.0, 1.0);
    p.push_back(8.0, 1.0, 1.0);
    p.push_back(9.0, 1.0 + kSqrt3, 1.0);  // on both, through x = 0
    const ContactGraph g(3, {{1, 0}, {2, 0}, {2, 1}, {3, 0}, {3, 1}});
    expect_failing(run(p, g), {});
    expect_failing(run(p, ContactGraph(3, {{2, 0}, {2, 1}, {3, 0}, {3, 1}})), {"matrix"});
}

// ---------------------------------------------------------------- poured

TEST(Validate3dPoured, MonodisperseUniformAndBidisperseRunsAreValid) {
    struct Case {
        const char* what;
        RadiusDistribution radii;
        std::uint64_t count;
    };
    const std::vector<Case> cases = {
        {"mono", RadiusDistribution::mono(1.0), 700},
        {"uniform 0.5:1", RadiusDistribution::uniform(0.5, 1.0), 1500},
        {"bidisperse 2:1", RadiusDistribution::mixture({0.5, 1.0}, {0.5, 0.5}), 1200},
    };
    std::uint64_t locked = 0;
    for (const Case& c : cases) {
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const Poured r = pour_and_validate(pour3(10.0, 8.0, kInf, c.count, c.radii, seed));
            ASSERT_EQ(r.packing.size(), c.count) << c.what;
            expect_valid_pour(r, std::string(c.what) + " seed " + std::to_string(seed));
            locked += r.locked;
            // The library's graph agrees with the brute force of this file.
            if (seed == 1) {
                EXPECT_EQ(r.graph.edges(), brute_force_matrix_3d(r.packing, r.eps).edges()) << c.what;
            }
        }
    }
    // Known (engine): bidisperse seed 2 places one sphere locked, nearly dead
    // centre on a small sphere and grazing a large one; validate flags it.
    EXPECT_LE(locked, 2u);
}

TEST(Validate3dPoured, LidRunIsValid) {
    const Poured r = pour_and_validate(pour3(8.0, 8.0, 8.0, 0, RadiusDistribution::uniform(0.6, 1.0), 3));
    ASSERT_GT(r.packing.size(), 100u);
    expect_valid_pour(r, "lid");
    // The lid carries contacts, and they are checked.
    const std::uint32_t lid = r.graph.wall_node(Wall::Lid);
    std::vector<Edge> edges;
    std::size_t lid_contacts = 0;
    for (const Edge& e : r.graph.edges()) {
        if (e.row == lid)
            ++lid_contacts;
        else
            edges.push_back(e);
    }
    if (lid_contacts > 0) {
        ValidationOptions v;
        v.eps = r.eps;
        const auto report = validate(r.packing, ContactGraph(r.packing.size(), edges, 3), v);
        EXPECT_EQ(find_check(report, "matrix")->failures, lid_contacts) << describe(report);
    }
}

TEST(Validate3dPoured, NeckRunIsValid) {
    DepositionOptions o = pour3(8.0, 8.0, kInf, 500, RadiusDistribution::uniform(0.6, 1.0), 5);
    o.neck = 0.2;
    const Poured r = pour_and_validate(o);
    expect_valid_pour(r, "neck");
}

TEST(Validate3dPoured, BrokenPouredPackingsFailTheRightCheck) {
    const DepositionOptions o = pour3(10.0, 10.0, kInf, 1500, RadiusDistribution::uniform(0.5, 1.0), 11);
    const Poured r = pour_and_validate(o);
    ASSERT_TRUE(r.report.ok()) << describe(r.report);
    ValidationOptions v;
    v.eps = r.eps;
    const std::size_t n = r.packing.size();
    // Deep inside: the sphere whose centre is closest to the middle of the heap.
    std::size_t mid = 0;
    {
        const double zmid = 0.5 * r.packing.top();
        double best = kInf;
        for (std::size_t i = 0; i < n; ++i) {
            const double d = std::hypot(r.packing.x[i] - 5.0, r.packing.y[i] - 5.0, r.packing.z[i] - zmid);
            if (d < best) best = d, mid = i;
        }
    }
    // A contact left out of the matrix.
    {
        std::vector<Edge> edges = r.graph.edges();
        const auto it = std::find_if(edges.begin(), edges.end(), [&](const Edge& e) { return e.row == mid && e.col < n; });
        ASSERT_NE(it, edges.end());
        const Edge gone = *it;
        edges.erase(it);
        const auto report = validate(r.packing, ContactGraph(n, edges, 3), v);
        expect_failing(report, {"matrix"});
        EXPECT_TRUE(any_example_contains(report, "matrix",
                                         "missing contact sphere " + std::to_string(gone.row + 1) + " - sphere " +
                                             std::to_string(gone.col + 1)))
            << describe(report);
    }
    // The sphere lifted a little: it floats, and its contacts are gone.
    {
        Packing p = r.packing;
        p.z[mid] += 1e-3;
        const auto report = validate(p, r.graph, v);
        EXPECT_GT(find_check(report, "stable")->failures, 0u) << describe(report);
        EXPECT_TRUE(any_example_contains(report, "stable", "sphere " + std::to_string(mid + 1) + " ")) << describe(report);
        EXPECT_GT(find_check(report, "matrix")->failures, 0u);
    }
    // The sphere pushed down a little: overlaps.
    {
        Packing p = r.packing;
        p.z[mid] -= 1e-3;
        const auto report = validate(p, r.graph, v);
        EXPECT_GT(find_check(report, "overlap")->failures, 0u) << describe(report);
    }
    // The radii of another seed.
    {
        ValidationOptions w = v;
        w.radii = &o.radii;
        w.draws_known = true;
        w.seed = o.seed + 1;
        w.attempts = n;
        const auto report = validate(r.packing, r.graph, w);
        expect_failing(report, {"radii"}, kAllChecks);
    }
}

// The periodic engine is another engineer's (SPEC section 7): this test
// validates its packings once they wrap around, and skips itself while the
// engine still ignores `periodic` (no centre within r of a side then).
TEST(Validate3dPoured, PeriodicRunsAreValidOnceTheEngineWraps) {
    struct Case {
        const char* what;
        RadiusDistribution radii;
    };
    const std::vector<Case> cases = {
        {"mono", RadiusDistribution::mono(1.0)},
        {"uniform 0.5:1", RadiusDistribution::uniform(0.5, 1.0)},
        {"bidisperse 2:1", RadiusDistribution::mixture({0.5, 1.0}, {0.5, 0.5})},
    };
    for (const Case& c : cases) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            DepositionOptions o = pour3(9.0, 8.5, kInf, 900, c.radii, seed);
            o.box.periodic = true;
            Deposition dep(o);
            dep.compute();
            const Packing& p = dep.packing();
            std::size_t across = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
                if (p.x[i] < p.r[i] || p.x[i] > 9.0 - p.r[i] || p.y[i] < p.r[i] || p.y[i] > 8.5 - p.r[i]) ++across;
            if (across == 0) GTEST_SKIP() << "the sphere engine does not wrap periodic boxes yet";
            const Poured r = pour_and_validate(o);
            expect_valid_pour(r, std::string("periodic ") + c.what + " seed " + std::to_string(seed));
            EXPECT_EQ(r.graph.edges(), brute_force_matrix_3d(r.packing, r.eps).edges()) << c.what;
            // Some contact goes through a boundary.
            std::size_t through = 0;
            for (const Edge& e : r.graph.edges())
                if (e.row < p.size() && (std::fabs(p.x[e.row] - p.x[e.col]) > 4.0 || std::fabs(p.y[e.row] - p.y[e.col]) > 4.0))
                    ++through;
            EXPECT_GT(through, 0u) << c.what;
        }
    }
}
