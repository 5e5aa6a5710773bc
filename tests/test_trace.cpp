// Recorded paths (DepositionOptions::trace, trace.csv, generate/render
// --trace): every path is continuous, falls straight down, rolls on the circle
// around a pivot placed before, and ends exactly where the disc rests; tracing
// changes nothing in the packing. Spheres likewise: falls vertical, every roll
// on its support(s) (sampled along the recorded arc) and downward, the path's
// end exactly the resting place, the packing bit-identical, a hand-computed
// meridian roll, and trace.csv's 3D columns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "deposition/sphere_engine.hpp"
#include "geometry/vec3.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/wall.hpp"
#include "render/trace_paths.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace pourpack;

namespace {

using pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::spit;

CliResult run(const std::string& args) { return pourpack::testing::run_cli("trace", args); }
fs::path scratch(const std::string& name) { return pourpack::testing::scratch("trace", name); }

DepositionOptions paper_box(RadiusDistribution radii) {
    DepositionOptions o;
    o.box = Container{512.0, 512.0};
    o.radii = radii;
    return o;
}

void expect_valid_path(const DiscTrace& t, const Packing& p) {
    ASSERT_FALSE(t.segments.empty());
    const double tol = 1e-9 * p.max_radius();
    EXPECT_EQ(t.segments.front().kind, TraceSegment::Kind::Fall);
    EXPECT_TRUE(std::isinf(t.segments.front().y0));
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
        const TraceSegment& s = t.segments[k];
        if (k > 0) {
            EXPECT_EQ(s.x0, t.segments[k - 1].x1) << "disc " << t.disc << " segment " << k;
            EXPECT_EQ(s.y0, t.segments[k - 1].y1) << "disc " << t.disc << " segment " << k;
        }
        if (s.kind == TraceSegment::Kind::Fall) {
            EXPECT_EQ(s.x0, s.x1);
            EXPECT_LE(s.y1, s.y0) << "falls go down (a roll that leaves a floor disc at floor height falls by 0)";
            EXPECT_EQ(s.pivot, -1);
        } else {
            ASSERT_GE(s.pivot, 0);
            const auto j = static_cast<std::size_t>(s.pivot);
            EXPECT_LT(j, t.disc) << "a pivot is placed before the disc";
            EXPECT_EQ(s.cx, p.x[j]);
            EXPECT_EQ(s.cy, p.y[j]);
            EXPECT_NEAR(s.radius, p.r[j] + p.r[t.disc], tol);
            EXPECT_NEAR(std::hypot(s.x0 - s.cx, s.y0 - s.cy), s.radius, tol);
            EXPECT_NEAR(std::hypot(s.x1 - s.cx, s.y1 - s.cy), s.radius, tol);
            EXPECT_LE(s.y1, s.y0) << "a roll goes down";
            EXPECT_EQ(s.dir > 0, s.x1 > s.x0) << "the direction is the way the centre moves";
        }
    }
    EXPECT_EQ(t.segments.back().x1, p.x[t.disc]);
    EXPECT_EQ(t.segments.back().y1, p.y[t.disc]);
}

TEST(Trace, PathsAreContinuousAndEndWhereTheDiscRests) {
    for (const RadiusDistribution& radii : {RadiusDistribution::mono(7.0), RadiusDistribution::uniform(3.0, 7.0)}) {
        DepositionOptions o = paper_box(radii);
        o.trace = {0, 1, 10, 100, 500, 1000, 1200, 2000, 999999};
        Deposition d(o);
        d.compute();
        const Packing& p = d.packing();
        std::size_t expected = 0;
        for (const std::uint64_t i : o.trace) expected += i < p.size();
        ASSERT_EQ(d.traces().size(), expected);
        std::size_t rolls = 0;
        for (const DiscTrace& t : d.traces()) {
            expect_valid_path(t, p);
            for (const TraceSegment& s : t.segments) rolls += s.kind == TraceSegment::Kind::Roll;
        }
        EXPECT_GT(rolls, 0u) << "discs on a pile roll";
        EXPECT_EQ(d.traces().front().segments.size(), 1u) << "the first disc falls onto the floor";
    }
}

TEST(Trace, TracingChangesNothing) {
    DepositionOptions o = paper_box(RadiusDistribution::uniform(3.0, 7.0));
    Deposition plain(o);
    plain.compute();
    o.trace = {5, 50, 500};
    Deposition traced(o);
    traced.compute();
    EXPECT_EQ(plain.packing().x, traced.packing().x);
    EXPECT_EQ(plain.packing().y, traced.packing().y);
    EXPECT_EQ(plain.packing().r, traced.packing().r);
    EXPECT_EQ(traced.traces().size(), 3u);
}

TEST(Trace, NeedsTheExactMethod) {
    DepositionOptions o = paper_box(RadiusDistribution::mono(7.0));
    o.method = Method::Step;
    o.trace = {3};
    EXPECT_THROW(Deposition{o}, InputError);
}

TEST(Trace, CsvRoundTripsBitForBitAndRejectsMalformedRows) {
    DepositionOptions o = paper_box(RadiusDistribution::mono(7.0));
    o.trace = {0, 300, 900};
    Deposition d(o);
    d.compute();
    const fs::path f = scratch("trace.csv");
    io::write_trace_csv(f.string(), d.traces());
    const std::vector<DiscTrace> back = io::read_trace_csv(f.string());
    ASSERT_EQ(back.size(), d.traces().size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        EXPECT_EQ(back[i].disc, d.traces()[i].disc);
        ASSERT_EQ(back[i].segments.size(), d.traces()[i].segments.size());
        for (std::size_t k = 0; k < back[i].segments.size(); ++k) {
            const TraceSegment &a = back[i].segments[k], &b = d.traces()[i].segments[k];
            EXPECT_EQ(a.kind, b.kind);
            EXPECT_EQ(a.x0, b.x0);
            EXPECT_EQ(a.y0, b.y0);
            EXPECT_EQ(a.x1, b.x1);
            EXPECT_EQ(a.y1, b.y1);
            EXPECT_EQ(a.pivot, b.pivot);
            EXPECT_EQ(a.cx, b.cx);
            EXPECT_EQ(a.cy, b.cy);
            EXPECT_EQ(a.radius, b.radius);
            EXPECT_EQ(a.dir, b.dir);
        }
    }
    const std::string header = "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir\n";
    for (const std::string row : {"1,1,jump,1,inf,1,7,0,0,0,0,0", "1,2,fall,1,inf,1,7,0,0,0,0,0",
                                  "1,1,fall,1,inf,1,7,3,0,0,0,0", "1,1,fall,1,inf,1,7,0,0,0,0",
                                  "1,1,fall,nan,inf,1,7,0,0,0,0,0", "1,1,roll,1,9,2,8,0,1,1,1,1"}) {
        spit(f, header + row + "\n");
        EXPECT_THROW(io::read_trace_csv(f.string()), InputError) << row;
    }
}

TEST(Trace, DrawnPointsFollowTheArcsAndStartAtTheTop) {
    DepositionOptions o = paper_box(RadiusDistribution::mono(7.0));
    o.trace = {1000};
    Deposition d(o);
    d.compute();
    const DiscTrace& t = d.traces().front();
    const auto pts = render::detail::trace_points(t, 512.0, 0.05);
    ASSERT_GE(pts.size(), t.segments.size() + 1);
    EXPECT_EQ(pts.front().second, 512.0);
    EXPECT_EQ(pts.back().first, d.packing().x[1000]);
    EXPECT_EQ(pts.back().second, d.packing().y[1000]);
    // Every point lies on the fall line or on a roll's circle.
    for (const auto& [x, y] : pts) {
        bool on_path = false;
        for (const TraceSegment& s : t.segments) {
            if (s.kind == TraceSegment::Kind::Fall) on_path |= x == s.x0;
            else on_path |= std::abs(std::hypot(x - s.cx, y - s.cy) - s.radius) < 1e-9;
        }
        EXPECT_TRUE(on_path) << x << ", " << y;
    }
}

TEST(TraceCli, GenerateWritesTraceCsvAndRenderDrawsIt) {
    const fs::path dir = scratch("packing");
    const CliResult g = run("generate --trace 1,40,900,99999 --quiet --out " + dir.string());
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_NE(g.err.find("99999"), std::string::npos) << "a disc never placed is named: " << g.err;
    const auto traces = io::read_trace_csv((dir / "trace.csv").string());
    ASSERT_EQ(traces.size(), 3u);
    const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
    EXPECT_EQ(summary["traced"], nlohmann::json::array({1, 40, 900}));

    const fs::path plain = scratch("plain.svg"), traced = scratch("traced.svg");
    ASSERT_EQ(run("render " + dir.string() + " --out " + plain.string()).status, 0);
    const CliResult r = run("render " + dir.string() + " --trace 40,900 --out " + traced.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto lines = [](const std::string& svg) {
        std::size_t n = 0;
        for (std::size_t at = svg.find("<line"); at != std::string::npos; at = svg.find("<line", at + 1)) ++n;
        return n;
    };
    EXPECT_GT(lines(slurp(traced)), lines(slurp(plain)) + 2) << "the two paths add lines";
    EXPECT_NE(slurp(traced).find("#d62728"), std::string::npos) << "in the trace colour";
}

TEST(TraceCli, BadTracesExitTwoNamingTheValue) {
    const fs::path dir = scratch("packing2");
    ASSERT_EQ(run("generate --trace 5 --quiet --out " + dir.string()).status, 0);
    const fs::path untraced = scratch("untraced");
    ASSERT_EQ(run("generate --quiet --out " + untraced.string()).status, 0);
    const fs::path out = scratch("bad.png");
    pourpack::testing::expect_bad_cli_cases("trace", "render " + dir.string(), "--out " + out.string(),
                                            {{"--trace 6", "6"}, {"--trace 0", "0"}, {"--trace x", "x"}}, out);
    pourpack::testing::expect_bad_cli_cases("trace", "render " + untraced.string(), "--out " + out.string(),
                                            {{"--trace all", "trace.csv"}}, out);
    const fs::path frames = scratch("frames");
    pourpack::testing::expect_bad_cli_cases("trace", "render " + dir.string(), "--out " + frames.string(),
                                            {{"--trace 5 --frames 3", "--frames"}}, frames);
    const fs::path folder = scratch("step");
    pourpack::testing::expect_bad_cli_cases("trace", "generate", "--out " + folder.string(),
                                            {{"--method step --trace 3", "exact"}, {"--trace 2,-1", "-1"}}, folder);
}

// ------------------------------------------------------------ spheres (3D)

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();

DepositionOptions sphere_box(RadiusDistribution radii, std::uint64_t count, bool periodic = false) {
    DepositionOptions o;
    o.box = Container{12.0, kOpen, 12.0, 3};  // width, height (open), depth, dimension
    o.box.periodic = periodic;
    o.count = count;
    o.seed = 7;
    o.radii = radii;
    return o;
}

using pourpack::detail::Vec3;

Vec3 at(const Packing& p, std::size_t i) { return {p.x[i], p.y[i], p.z[i]}; }

// The displacement b - a, as its minimum image in a periodic box.
Vec3 apart(const Packing& p, Vec3 a, Vec3 b) {
    return {p.box.min_image(0, b.x - a.x), p.box.min_image(1, b.y - a.y), b.z - a.z};
}

struct PathCounts {
    std::size_t meridians = 0, circles = 0, walls = 0, balances = 0;
};

// Every property of a recorded sphere path against the packing it ends in.
void expect_valid_sphere_path(const DiscTrace& t, const Packing& p, PathCounts& counts) {
    ASSERT_EQ(t.dimension, 3);
    ASSERT_FALSE(t.segments.empty());
    const std::size_t i = t.disc;
    const double tol = 1e-9 * p.max_radius();
    const bool periodic = p.box.periodic;
    EXPECT_EQ(t.segments.front().kind, TraceSegment::Kind::Fall);
    EXPECT_TRUE(std::isinf(t.segments.front().z0) && t.segments.front().z0 > 0.0);
    for (std::size_t k = 0; k < t.segments.size(); ++k) {
        const TraceSegment& s = t.segments[k];
        const std::string where = "sphere " + std::to_string(i + 1) + " segment " + std::to_string(k + 1);
        if (k > 0) {
            const TraceSegment& b = t.segments[k - 1];
            if (!periodic) {
                EXPECT_EQ(s.x0, b.x1) << where;
                EXPECT_EQ(s.y0, b.y1) << where;
            } else {  // the end wrapped back into the box
                EXPECT_NEAR(norm(apart(p, {b.x1, b.y1, 0.0}, {s.x0, s.y0, 0.0})), 0.0, tol) << where;
            }
            EXPECT_EQ(s.z0, b.z1) << where;
        }
        EXPECT_LE(s.z1, s.z0) << where << ": the centre only goes down";
        if (s.kind == TraceSegment::Kind::Fall) {
            EXPECT_EQ(s.x0, s.x1) << where << ": falls are vertical";
            EXPECT_EQ(s.y0, s.y1) << where << ": falls are vertical";
            EXPECT_EQ(s.pivot, -1);
            EXPECT_EQ(s.support2, -1);
            EXPECT_FALSE(s.balance);
            continue;
        }
        ASSERT_GE(s.pivot, 0) << where;
        ASSERT_LT(static_cast<std::uint64_t>(s.pivot), i) << where << ": a support is placed before";
        const Vec3 C{s.cx, s.cy, s.cz}, e1{s.e1[0], s.e1[1], s.e1[2]}, e2{s.e2[0], s.e2[1], s.e2[2]};
        EXPECT_NEAR(norm(e1), 1.0, 1e-12);
        EXPECT_NEAR(norm(e2), 1.0, 1e-12);
        EXPECT_NEAR(dot(e1, e2), 0.0, 1e-12);
        EXPECT_GE(s.angle, 0.0);
        EXPECT_LT(s.angle, std::numbers::pi);
        EXPECT_NEAR(norm(C + s.radius * e1 - Vec3{s.x0, s.y0, s.z0}), 0.0, tol) << where << ": the arc starts at the start";
        const Vec3 end = C + s.radius * (std::cos(s.angle) * e1 + std::sin(s.angle) * e2);
        EXPECT_NEAR(norm(end - Vec3{s.x1, s.y1, s.z1}), 0.0, tol) << where << ": and ends at the end";
        counts.balances += s.balance;
        if (s.support2 == -1) ++counts.meridians;
        else ++counts.circles;
        if (s.support2 < -1) ++counts.walls;
        if (s.support2 >= 0) {
            EXPECT_LT(static_cast<std::uint64_t>(s.support2), i) << where;
            EXPECT_NE(s.support2, s.pivot) << where;
        }
        // Sampled along the arc: on each support, and going down.
        double z_before = s.z0;
        for (int j = 0; j <= 32; ++j) {
            const double a = s.angle * j / 32.0;
            const Vec3 q = C + s.radius * (std::cos(a) * e1 + std::sin(a) * e2);
            for (const std::int64_t support : {s.pivot, s.support2}) {
                if (support >= 0) {
                    const auto u = static_cast<std::size_t>(support);
                    EXPECT_NEAR(norm(apart(p, at(p, u), q)), p.r[u] + p.r[i], tol)
                        << where << " at s = " << a << ": on support " << support + 1;
                } else if (support < -1) {
                    const Wall w = partner_wall(static_cast<std::int32_t>(support));
                    const int axis = wall_axis(w, 3);
                    const double plane = wall_at_upper_end(w) ? p.box.extent(axis) - p.r[i] : p.r[i];
                    EXPECT_NEAR(pourpack::detail::component(q, axis), plane, tol) << where << ": on wall " << wall_name(w);
                }
            }
            EXPECT_LE(q.z, z_before + tol) << where << " at s = " << a << ": a roll goes down";
            z_before = q.z;
        }
    }
    const TraceSegment& last = t.segments.back();
    if (!periodic) {
        EXPECT_EQ(last.x1, p.x[i]);
        EXPECT_EQ(last.y1, p.y[i]);
    } else {
        EXPECT_NEAR(norm(apart(p, {last.x1, last.y1, 0.0}, {p.x[i], p.y[i], 0.0})), 0.0, tol);
    }
    EXPECT_EQ(last.z1, p.z[i]) << "the path ends where the sphere rests";
}

}  // namespace

TEST(SphereTrace, PathsAreContinuousRollOnTheirSupportsAndEndWhereTheSphereRests) {
    struct Case {
        RadiusDistribution radii;
        bool periodic;
    };
    const Case cases[] = {{RadiusDistribution::mono(1.0), false},
                          {RadiusDistribution::uniform(0.5, 1.0), false},
                          {RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), false},
                          {RadiusDistribution::mono(1.0), true}};
    PathCounts all;
    std::uint64_t balances = 0;
    for (const Case& c : cases) {
        DepositionOptions o = sphere_box(c.radii, 600, c.periodic);
        for (std::uint64_t i = 0; i < 600; ++i) o.trace.push_back(i);  // every sphere
        Deposition d(o);
        d.compute();
        ASSERT_EQ(d.traces().size(), d.packing().size());
        PathCounts counts;
        for (const DiscTrace& t : d.traces()) expect_valid_sphere_path(t, d.packing(), counts);
        EXPECT_GT(counts.meridians, 0u);
        EXPECT_GT(counts.circles, 0u);
        if (!c.periodic) {
            EXPECT_GT(counts.walls, 0u) << "some spheres roll along a side wall";
        }
        EXPECT_LE(counts.balances, d.stats().balances) << "a flagged roll leaves a balance";
        all.balances += counts.balances;
        balances += d.stats().balances;
        EXPECT_EQ(d.traces().front().segments.size(), 1u) << "the first sphere falls onto the floor";
    }
    if (balances > 0) {
        EXPECT_GT(all.balances, 0u) << "the roll-offs from exact balances are flagged";
    }
}

TEST(SphereTrace, TracingLeavesThePackingBitIdentical) {
    for (const bool periodic : {false, true}) {
        DepositionOptions o = sphere_box(RadiusDistribution::uniform(0.5, 1.0), 800, periodic);
        Deposition plain(o);
        plain.compute();
        o.trace = {0, 3, 50, 400, 799};
        Deposition traced(o);
        traced.compute();
        EXPECT_EQ(plain.packing().x, traced.packing().x);
        EXPECT_EQ(plain.packing().y, traced.packing().y);
        EXPECT_EQ(plain.packing().z, traced.packing().z);
        EXPECT_EQ(plain.packing().r, traced.packing().r);
        EXPECT_EQ(plain.stats().events, traced.stats().events);
        EXPECT_EQ(plain.stats().balances, traced.stats().balances);
        EXPECT_EQ(traced.traces().size(), 5u);
    }
}

TEST(SphereTrace, OffCentreDropRollsDownTheMeridianAndLeavesAtTheEquator) {
    // A sphere of radius 1 dropped at (10.5, 10) onto one of radius 2 resting
    // at (10, 10, 2): it lands at height 2 + sqrt(3^2 - 0.5^2), rolls in the
    // vertical plane y = 10 down the meridian of the sphere of radius 3 around
    // the support, leaves it at the support's equator (13, 10, 2), after
    // turning by atan2(sqrt(8.75), 0.5), and falls onto the floor at (13, 10, 1).
    DepositionOptions o;
    o.box = Container{20.0, kOpen, 20.0, 3};
    o.count = 2;
    o.radii = RadiusDistribution::uniform(1.0, 2.0);
    pourpack::detail::SphereEngine engine(o.box, 2.0, o);
    engine.insert(10.0, 10.0, 2.0, 2.0);
    SplitMix64 coins(1);
    std::vector<TraceSegment> path;
    const auto rest = engine.drop(1.0, 10.5, 10.0, coins, &path);
    ASSERT_EQ(path.size(), 3u);
    const double h = std::sqrt(8.75);
    EXPECT_EQ(path[0].kind, TraceSegment::Kind::Fall);
    EXPECT_TRUE(std::isinf(path[0].z0));
    EXPECT_NEAR(path[0].z1, 2.0 + h, 1e-12);
    const TraceSegment& roll = path[1];
    EXPECT_EQ(roll.kind, TraceSegment::Kind::Roll);
    EXPECT_EQ(roll.pivot, 0);
    EXPECT_EQ(roll.support2, -1) << "one support: a meridian";
    EXPECT_FALSE(roll.balance);
    EXPECT_EQ(roll.cx, 10.0);
    EXPECT_EQ(roll.cy, 10.0);
    EXPECT_EQ(roll.cz, 2.0);
    EXPECT_NEAR(roll.radius, 3.0, 1e-15);
    EXPECT_NEAR(roll.e1[0], 0.5 / 3.0, 1e-15);
    EXPECT_EQ(roll.e1[1], 0.0);
    EXPECT_NEAR(roll.e1[2], h / 3.0, 1e-15);
    EXPECT_NEAR(roll.e2[0], h / 3.0, 1e-15);
    EXPECT_EQ(roll.e2[1], 0.0);
    EXPECT_NEAR(roll.e2[2], -0.5 / 3.0, 1e-15);
    EXPECT_NEAR(roll.angle, std::atan2(h, 0.5), 1e-12);
    EXPECT_NEAR(roll.x1, 13.0, 1e-12) << "detaches at the equator";
    EXPECT_EQ(roll.y1, 10.0);
    EXPECT_NEAR(roll.z1, 2.0, 1e-12);
    const TraceSegment& fall = path[2];
    EXPECT_EQ(fall.kind, TraceSegment::Kind::Fall);
    EXPECT_EQ(fall.x0, roll.x1);
    EXPECT_EQ(fall.z0, roll.z1);
    EXPECT_EQ(fall.z1, 1.0) << "onto the floor";
    EXPECT_EQ(rest.x, fall.x1);
    EXPECT_EQ(rest.y, fall.y1);
    EXPECT_EQ(rest.z, 1.0);
    EXPECT_EQ(rest.events, 3u);
    // Drawn points of the path lie on it: the fall lines and the meridian.
    const DiscTrace t{1, path, 3};
    const auto lines = render::detail::trace_points_3d(t, 20.0, 0.05);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].front().z, 20.0) << "the first fall drawn from the top";
    EXPECT_GT(lines[0].size(), 20u);
    for (const Vec3& q : lines[0]) {
        const bool first_fall = q.x == 10.5 && q.y == 10.0;
        const bool on_meridian = std::abs(std::hypot(q.x - 10.0, q.z - 2.0) - 3.0) < 1e-12 && q.y == 10.0;
        const bool last_fall = q.x == roll.x1 && q.y == 10.0;
        EXPECT_TRUE(first_fall || on_meridian || last_fall) << q.x << ", " << q.y << ", " << q.z;
    }
}

TEST(SphereTrace, DeadCentreLandingRollsOffAlongADrawnMeridianFlaggedAsABalance) {
    // Dropped exactly over the support's centre: it lands on top at height
    // 2 + 3 (an exact balance), rolls off along a meridian in a direction
    // drawn from its stream (flagged), leaves at the equator a quarter turn
    // later, 3 from the support's axis, and falls onto the floor.
    DepositionOptions o;
    o.box = Container{20.0, kOpen, 20.0, 3};
    o.count = 2;
    o.radii = RadiusDistribution::uniform(1.0, 2.0);
    pourpack::detail::SphereEngine engine(o.box, 2.0, o);
    engine.insert(10.0, 10.0, 2.0, 2.0);
    SplitMix64 coins(5);
    std::vector<TraceSegment> path;
    const auto rest = engine.drop(1.0, 10.0, 10.0, coins, &path);
    EXPECT_EQ(rest.balances, 1u);
    ASSERT_EQ(path.size(), 3u);
    EXPECT_EQ(path[0].z1, 5.0);
    const TraceSegment& roll = path[1];
    EXPECT_EQ(roll.kind, TraceSegment::Kind::Roll);
    EXPECT_TRUE(roll.balance) << "the roll leaves an exact balance";
    EXPECT_EQ(roll.support2, -1);
    EXPECT_NEAR(roll.e1[2], 1.0, 1e-15) << "from the top";
    EXPECT_NEAR(roll.e2[2], 0.0, 1e-15) << "horizontally at first";
    EXPECT_NEAR(roll.angle, std::numbers::pi / 2.0, 1e-12);
    EXPECT_NEAR(std::hypot(roll.x1 - 10.0, roll.y1 - 10.0), 3.0, 1e-12);
    EXPECT_NEAR(roll.z1, 2.0, 1e-12);
    EXPECT_FALSE(path[2].balance);
    EXPECT_EQ(path[2].z1, 1.0);
    EXPECT_EQ(rest.x, path[2].x1);
    EXPECT_EQ(rest.y, path[2].y1);
    // Without a trace, the same drop lands in the same place.
    SplitMix64 again(5);
    const auto plain = engine.drop(1.0, 10.0, 10.0, again);
    EXPECT_EQ(plain.x, rest.x);
    EXPECT_EQ(plain.y, rest.y);
    EXPECT_EQ(plain.z, rest.z);
}

TEST(SphereTrace, CsvRoundTripsBitForBitAndRejectsMalformedRows) {
    DepositionOptions o = sphere_box(RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3}), 500);
    for (std::uint64_t i = 0; i < 500; i += 7) o.trace.push_back(i);
    Deposition d(o);
    d.compute();
    const fs::path f = scratch("trace3.csv");
    io::write_trace_csv(f.string(), d.traces());
    const std::string text = slurp(f);
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "sphere,segment,kind,x0,y0,z0,x1,y1,z1,support,support2,cx,cy,cz,radius,e1x,e1y,e1z,e2x,e2y,e2z,"
              "angle,balance");
    EXPECT_NE(text.find(",circle,"), std::string::npos);
    EXPECT_NE(text.find(",meridian,"), std::string::npos);
    const std::vector<DiscTrace> back = io::read_trace_csv(f.string());
    ASSERT_EQ(back.size(), d.traces().size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        const DiscTrace& a = back[i];
        const DiscTrace& b = d.traces()[i];
        EXPECT_EQ(a.disc, b.disc);
        EXPECT_EQ(a.dimension, 3);
        ASSERT_EQ(a.segments.size(), b.segments.size());
        for (std::size_t k = 0; k < a.segments.size(); ++k) {
            const TraceSegment &u = a.segments[k], &v = b.segments[k];
            EXPECT_EQ(u.kind, v.kind);
            for (const auto& [x, y] : {std::pair{u.x0, v.x0}, {u.y0, v.y0}, {u.z0, v.z0}, {u.x1, v.x1},
                                       {u.y1, v.y1}, {u.z1, v.z1}, {u.cx, v.cx}, {u.cy, v.cy}, {u.cz, v.cz},
                                       {u.radius, v.radius}, {u.angle, v.angle}})
                EXPECT_EQ(x, y);
            EXPECT_EQ(u.e1, v.e1);
            EXPECT_EQ(u.e2, v.e2);
            EXPECT_EQ(u.pivot, v.pivot);
            EXPECT_EQ(u.support2, v.support2);
            EXPECT_EQ(u.balance, v.balance);
        }
    }
    const std::string header =
        "sphere,segment,kind,x0,y0,z0,x1,y1,z1,support,support2,cx,cy,cz,radius,e1x,e1y,e1z,e2x,e2y,e2z,angle,"
        "balance\n";
    const std::string fall = "1,1,fall,1,1,inf,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
    const std::string fall2 = "2,1,fall,1,1,inf,1,1,3,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
    spit(f, header + fall + "\n" + fall2 + "2,2,circle,1,1,3,2,1,2,1,left,1,1,1,2,0,0,1,1,0,0,0.5,0\n");
    EXPECT_EQ(io::read_trace_csv(f.string()).back().segments.back().support2, wall_partner(Wall::Left));
    const std::vector<std::string> bad = {
        fall + ",0", "1,1,fall,1,1,7,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0", "1,1,meridian,1,1,inf,1,1,1,1,0,0,0,0,1,0,0,1,1,0,0,0.5,0",
          "1,1,fall,1,1,inf,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0,1", "1,1,fall,1,1,inf,1,1,1,0,left,0,0,0,0,0,0,0,0,0,0,0,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,2,0,1,1,1,2,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,1,left,1,1,1,2,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,circle,1,1,3,2,1,2,1,0,1,1,1,2,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,circle,1,1,3,2,1,2,1,1,1,1,1,2,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,circle,1,1,3,2,1,2,1,floor,1,1,1,2,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,1,0,1,1,1,0,0,0,1,1,0,0,0.5,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,1,0,1,1,1,2,0,0,1,1,0,0,4,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,1,0,1,1,1,2,0,0,1,1,0,0,nan,0",
          fall + "\n" + fall2 + "2,2,meridian,1,1,3,2,1,2,1,0,1,1,1,2,0,0,1,1,0,0,0.5,2",
          fall + "\n" + fall2 + "2,2,fall,1,1,inf,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0",
          "1,1,fall,1,1,inf,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0"};
    for (const std::string& rows : bad) {
        spit(f, header + rows + "\n");
        EXPECT_THROW(io::read_trace_csv(f.string()), InputError) << rows;
    }
}

TEST(SphereTraceCli, GenerateWritesTheSpherePathsAndRenderDrawsThem) {
    const fs::path dir = scratch("spheres");
    const CliResult g = run("generate --dim 3 --width 10 --count 300 --radius 1 --trace 1,40,250,9999 --quiet --out " +
                            dir.string());
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_NE(g.err.find("9999"), std::string::npos) << "a sphere never placed is named: " << g.err;
    const auto traces = io::read_trace_csv((dir / "trace.csv").string());
    ASSERT_EQ(traces.size(), 3u);
    Packing p;
    p.box = Container{10.0, kOpen, 10.0, 3};
    io::read_particles_csv((dir / "particles.csv").string(), p);
    ASSERT_EQ(p.z.size(), p.size());
    for (const DiscTrace& t : traces) {
        EXPECT_EQ(t.dimension, 3);
        EXPECT_EQ(t.segments.back().x1, p.x[t.disc]) << "the file's paths end where the spheres rest";
        EXPECT_EQ(t.segments.back().y1, p.y[t.disc]);
        EXPECT_EQ(t.segments.back().z1, p.z[t.disc]);
    }
    for (const std::string view : {"", " --slice y=5", " --slice z=2"}) {
        const fs::path out = scratch("traced.png");
        const CliResult r = run("render " + dir.string() + " --trace 40,250 --contacts" + view + " --out " + out.string());
        EXPECT_EQ(r.status, 0) << view << ": " << r.err;
        EXPECT_TRUE(fs::exists(out)) << view;
    }
    const fs::path bad = scratch("bad-trace.png");
    pourpack::testing::expect_bad_cli_cases("trace", "render " + dir.string(), "--out " + bad.string(),
                                            {{"--trace 2", "2"}}, bad);
    const fs::path step = scratch("step3");
    pourpack::testing::expect_bad_cli_cases("trace", "generate --dim 3 --width 10 --count 20 --radius 1", "--out " + step.string(),
                                            {{"--method step --trace 3", "exact"}}, step);
}

}  // namespace

namespace {

const char* const kSphereHeader =
    "sphere,segment,kind,x0,y0,z0,x1,y1,z1,support,support2,cx,cy,cz,radius,e1x,e1y,e1z,e2x,e2y,e2z,angle,balance";
const char* const kDiscHeader = "disc,segment,kind,x0,y0,x1,y1,pivot,cx,cy,radius,dir";

TEST(SphereTrace, AnEmptyTraceHasTheHeaderOfItsPackingsDimension) {
    const fs::path f = scratch("empty3.csv");
    io::write_trace_csv(f.string(), {}, 3);
    EXPECT_EQ(slurp(f), std::string(kSphereHeader) + "\n");
    EXPECT_TRUE(io::read_trace_csv(f.string()).empty());
    io::write_trace_csv(f.string(), {}, 2);
    EXPECT_EQ(slurp(f), std::string(kDiscHeader) + "\n");
    io::write_trace_csv(f.string(), {});  // no dimension given, no paths: the 2D header
    EXPECT_EQ(slurp(f), std::string(kDiscHeader) + "\n");
    // Paths of another dimension than the packing's are refused.
    DiscTrace disc{0, {}, 2};
    disc.segments.push_back({});
    EXPECT_THROW(io::write_trace_csv(f.string(), {disc}, 3), InputError);
    EXPECT_THROW(io::write_trace_csv(f.string(), {}, 4), InputError);
}

TEST(SphereTraceCli, ARunThatTracedNothingStillWritesTheSphereHeader) {
    // Sphere 500 is never placed: the file has no rows, and the 3D header.
    const fs::path out = scratch("untraced3");
    fs::remove_all(out);
    const CliResult r = run("generate --dim 3 --width 20 --height 20 --count 3 --radius 3 --trace 500 --quiet --out " +
                            out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(out / "trace.csv"), std::string(kSphereHeader) + "\n");
    EXPECT_TRUE(io::read_trace_csv((out / "trace.csv").string()).empty());
}

}  // namespace
