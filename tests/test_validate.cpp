// validate() on hand-built packings: each case breaks one invariant of SPEC
// section 5 and must fail exactly that check, while the others pass.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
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
