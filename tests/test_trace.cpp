// Recorded paths (DepositionOptions::trace, trace.csv, generate/render
// --trace): every path is continuous, falls straight down, rolls on the circle
// around a pivot placed before, and ends exactly where the disc rests; tracing
// changes nothing in the packing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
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

}  // namespace
