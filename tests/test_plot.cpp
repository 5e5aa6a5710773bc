// Plots of the analysis: the bars and points each figure holds (built from
// the library's results), where they are drawn (checked on decoded PNG
// pixels), and the `pourpack plot` command, which reads analysis.json and
// ensemble.json back into those results or analyses a folder on the spot.
#include <cairo.h>
#include <gtest/gtest.h>

#include "decoded_png.hpp"
#include "test_support.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>

#include "pourpack/analysis.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace pourpack;
using namespace pourpack::render;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The analysis of a small packing (the fields the plots read).
AnalysisResult analysis_fixture() {
    AnalysisResult a;
    a.n = 120;
    a.rmin = a.rmax = 7.0;
    a.zone = 4.0;
    a.packing_fraction = 0.79;
    a.packing_fraction_interior = 0.81;
    a.coordination = {100, 4.0, 0.45, 3, 5, {{3, 10}, {4, 80}, {5, 10}}};
    a.coordination_all = {120, 3.8, 0.6, 2, 5, {{2, 15}, {3, 15}, {4, 80}, {5, 10}}};
    a.profiles = {{0.0, 3.5, 0.4, 0, 0.0}, {3.5, 7.0, 0.7, 12, 2.5}, {7.0, 10.5, 0.85, 20, 3.9}, {10.5, 14.0, 0.8, 18, 4.0}};
    return a;
}

/// analysis_fixture() as `pourpack analyze` writes it.
std::string analysis_fixture_json() {
    return R"({
      "n": 120, "width": 0, "height": 0, "rmin": 7, "rmax": 7, "polydisperse": false, "zone": 4,
      "packing_fraction": 0.79, "packing_fraction_union": 0, "packing_fraction_interior": 0.81,
      "window": {"x0": 0, "x1": 0, "y0": 0, "y1": 0}, "interior_n": 0,
      "coordination": {"count": 100, "mean": 4.0, "std": 0.45, "min": 3, "max": 5,
                       "histogram": {"3": 10, "4": 80, "5": 10}},
      "coordination_all": {"count": 120, "mean": 3.8, "std": 0.6, "min": 2, "max": 5,
                           "histogram": {"2": 15, "3": 15, "4": 80, "5": 10}},
      "wall_contacts": {"floor": 0, "left": 0, "right": 0, "lid": 0},
      "by_radius": [],
      "profiles": {"bin_width": 3.5, "d_lo": [0, 3.5, 7, 10.5], "d_hi": [3.5, 7, 10.5, 14],
                   "packing_fraction": [0.4, 0.7, 0.85, 0.8],
                   "mean_coordination": [0, 2.5, 3.9, 4.0],
                   "count": [0, 12, 20, 18]}
    })";
}

/// The pooled results of 4 runs (rmax unknown, as in ensemble.json).
EnsembleResult ensemble_fixture() {
    EnsembleResult e;
    e.runs = 4;
    e.zone = 4.0;
    e.metrics["f_mean"] = {4, 3.95, 0.01, 0.02};
    e.metrics["packing_fraction_interior"] = {4, 0.81, 0.003, 0.004};
    e.coordination_histogram = {{2, 5}, {3, 20}, {4, 70}, {5, 4}, {6, 1}};
    e.profiles = {{0.0, 3.5, {4, 0.4, kNaN, 0.01}, {0, 0.0, kNaN, 0.0}},
                  {3.5, 7.0, {4, 0.7, kNaN, 0.02}, {4, 2.6, kNaN, 0.1}},
                  {7.0, 10.5, {4, 0.8, kNaN, 0.01}, {4, 3.9, kNaN, 0.05}}};
    return e;
}

/// ensemble_fixture() as `pourpack ensemble` writes it, with radius 7 (so
/// Rmax = 7).
std::string ensemble_fixture_json() {
    return R"({
      "runs": 4,
      "metrics": {"f_mean": {"mean": 3.95, "ci95": 0.02, "std": 0.01, "count": 4},
                  "packing_fraction_interior": {"mean": 0.81, "ci95": 0.004, "std": 0.003, "count": 4}},
      "coordination_histogram": {"2": 5, "3": 20, "4": 70, "5": 4, "6": 1},
      "profiles": {"d_lo": [0, 3.5, 7], "d_hi": [3.5, 7, 10.5],
                   "packing_fraction": {"mean": [0.4, 0.7, 0.8], "ci95": [0.01, 0.02, 0.01], "runs": [4, 4, 4]},
                   "mean_coordination": {"mean": [0, 2.6, 3.9], "ci95": [0, 0.1, 0.05], "runs": [0, 4, 4]}},
      "boundary_width_rmax": {"packing_fraction": 1.5, "coordination": -1},
      "parameters": {"zone": 4, "distribution": {"radius": "7"}}
    })";
}

using Png = pourpack::testing::DecodedPng;

using pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("plot", name); }
CliResult run(const std::string& args) { return pourpack::testing::run_cli("plot", args); }

}  // namespace

// ------------------------------------------------------------------ figures

TEST(PlotFigures, CoordinationHasOneBarPerHistogramEntry) {
    const Figure f = coordination_figure(analysis_fixture());
    ASSERT_EQ(f.panels.size(), 1u);
    const PlotPanel& p = f.panels[0];
    ASSERT_EQ(p.bars.size(), 3u);
    EXPECT_DOUBLE_EQ(p.bars[0].x0, 2.6);
    EXPECT_DOUBLE_EQ(p.bars[0].x1, 3.4);
    EXPECT_DOUBLE_EQ(p.bars[0].y, 0.1);
    EXPECT_DOUBLE_EQ(p.bars[1].y, 0.8);
    EXPECT_DOUBLE_EQ(p.bars[2].y, 0.1);
    for (const PlotBar& b : p.bars) EXPECT_EQ(b.err, 0.0);
    ASSERT_EQ(p.guides.size(), 1u);
    EXPECT_DOUBLE_EQ(p.guides[0].value, 4.0);
    EXPECT_EQ(p.title, "100 discs, mean 4.000, std 0.450");
}

TEST(PlotFigures, EnsembleCoordinationIsPooledWithErrorBars) {
    const Figure f = coordination_figure(ensemble_fixture());
    const PlotPanel& p = f.panels[0];
    ASSERT_EQ(p.bars.size(), 5u);
    double total = 0.0;
    for (const PlotBar& b : p.bars) {
        total += b.y;
        EXPECT_GT(b.err, 0.0);
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(p.bars[2].err, 1.96 * std::sqrt(0.7 * 0.3 / 100.0), 1e-12);
    EXPECT_EQ(p.title, "100 discs pooled over 4 runs, mean 3.760 +- 0.020");
}

TEST(PlotFigures, ProfileHasTwoPanelsAndSkipsEmptyCoordinationBins) {
    const Figure f = profile_figure(analysis_fixture());
    ASSERT_EQ(f.panels.size(), 2u);
    EXPECT_TRUE(f.share_x);
    const PlotSeries& eta = f.panels[0].series.at(0);
    const PlotSeries& z = f.panels[1].series.at(0);
    EXPECT_EQ(eta.y.size(), 4u);
    EXPECT_EQ(z.y.size(), 3u);  // the first band holds no disc centre
    EXPECT_DOUBLE_EQ(eta.x[0], 1.75);
    EXPECT_TRUE(eta.err.empty());
    // Guides: the interior value and the boundary zone, 4 Rmax = 28.
    ASSERT_EQ(f.panels[0].guides.size(), 2u);
    EXPECT_DOUBLE_EQ(f.panels[0].guides[0].value, 0.81);
    EXPECT_DOUBLE_EQ(f.panels[0].guides[1].value, 28.0);
    EXPECT_DOUBLE_EQ(f.panels[1].guides[0].value, 4.0);
}

TEST(PlotFigures, EnsembleProfileCarriesConfidenceIntervals) {
    EnsembleResult e = ensemble_fixture();
    const Figure unknown = profile_figure(e);  // no Rmax: no zone guide
    ASSERT_EQ(unknown.panels.size(), 2u);
    EXPECT_EQ(unknown.panels[0].guides.size(), 1u);
    EXPECT_EQ(unknown.panels[0].x_label.find("Rmax"), std::string::npos);
    e.rmax = 7.0;
    const Figure f = profile_figure(e);
    ASSERT_EQ(f.panels.size(), 2u);
    const PlotSeries& eta = f.panels[0].series.at(0);
    EXPECT_EQ(eta.y.size(), 3u);
    ASSERT_EQ(eta.err.size(), 3u);
    EXPECT_DOUBLE_EQ(eta.err[1], 0.02);
    EXPECT_EQ(f.panels[1].series.at(0).y.size(), 2u);  // no run had a disc in the first band
    EXPECT_DOUBLE_EQ(f.panels[0].guides.back().value, 28.0);
    EXPECT_DOUBLE_EQ(f.panels[1].guides.front().value, 3.95);
}

TEST(PlotFigures, FiguresOfAComputedAnalysisAndEnsemble) {
    // The library's own results, not a file: a poured packing and a small
    // ensemble go straight into the figures.
    DepositionOptions o;
    o.box = {96.0, 96.0};
    o.radii = RadiusDistribution::uniform(3.0, 7.0);
    o.seed = 3;
    Deposition d(o);
    d.compute();
    PackingAnalysis analysis;
    analysis.compute(d.packing(), ContactGraph::build(d.packing(), 1e-6 * 3.0));
    const AnalysisResult& a = analysis.result();
    const Figure c = coordination_figure(a);
    ASSERT_EQ(c.panels.size(), 1u);
    double sum = 0.0;
    for (const PlotBar& b : c.panels[0].bars) sum += b.y;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_EQ(c.panels[0].bars.size(), a.coordination.histogram.size());
    EXPECT_EQ(profile_figure(a).panels[0].series.at(0).y.size(), a.profiles.size());

    EnsembleOptions eo;
    eo.base = o;
    eo.runs = 3;
    Ensemble ensemble(eo);
    ensemble.compute();
    EXPECT_EQ(ensemble.result().runs, 3u);
    EXPECT_DOUBLE_EQ(ensemble.result().rmax, 7.0);
    const Figure ec = coordination_figure(ensemble.result());
    EXPECT_NE(ec.panels[0].title.find("pooled over 3 runs"), std::string::npos) << ec.panels[0].title;
    const Figure ep = profile_figure(ensemble.result());
    EXPECT_DOUBLE_EQ(ep.panels[0].guides.back().value, 4.0 * 7.0);
    EXPECT_EQ(ep.panels[0].series.at(0).err.size(), ensemble.result().profiles.size());
}

TEST(PlotFigures, RadiusHistogramOfAContinuousDistributionWithExpectedCounts) {
    const RadiusDistribution d = RadiusDistribution::uniform(3.0, 7.0);
    std::vector<double> radii;
    for (int i = 0; i < 400; ++i) radii.push_back(3.0 + 4.0 * (i + 0.5) / 400.0);
    const Figure f = radius_figure(radii, &d, "uniform:3:7", 8);
    const PlotPanel& p = f.panels.at(0);
    ASSERT_EQ(p.bars.size(), 8u);
    double sum = 0.0;
    for (const PlotBar& b : p.bars) {
        sum += b.y;
        EXPECT_DOUBLE_EQ(b.y, 50.0);
        EXPECT_NEAR(b.x1 - b.x0, 0.5, 1e-12);
    }
    EXPECT_DOUBLE_EQ(sum, 400.0);
    ASSERT_EQ(p.series.size(), 1u);
    ASSERT_EQ(p.series[0].y.size(), 8u);
    for (double e : p.series[0].y) EXPECT_NEAR(e, 50.0, 1e-9);
    EXPECT_EQ(radius_figure(radii, &d, "uniform:3:7").panels[0].bars.size(), 20u);  // round(sqrt 400)
}

TEST(PlotFigures, RadiusHistogramOfAMixtureHasOneBarPerRadius) {
    const RadiusDistribution d = RadiusDistribution::mixture({3.5, 7.0}, {0.7, 0.3});
    std::vector<double> radii(70, 3.5);
    radii.insert(radii.end(), 30, 7.0);
    const Figure f = radius_figure(radii, &d, d.describe());
    const PlotPanel& p = f.panels.at(0);
    ASSERT_EQ(p.bars.size(), 2u);
    EXPECT_DOUBLE_EQ(p.bars[0].y, 70.0);
    EXPECT_DOUBLE_EQ(p.bars[1].y, 30.0);
    ASSERT_EQ(p.series.at(0).y.size(), 2u);
    EXPECT_NEAR(p.series[0].y[0], 70.0, 1e-9);
    EXPECT_NEAR(p.series[0].y[1], 30.0, 1e-9);
    // Pooled over runs: Poisson error bars.
    const Figure pooled = radius_figure(radii, &d, d.describe(), 0, 5);
    EXPECT_NEAR(pooled.panels[0].bars[0].err, 1.96 * std::sqrt(70.0), 1e-12);
}

TEST(PlotFigures, EmptyResultsAreInputErrors) {
    EXPECT_THROW(coordination_figure(AnalysisResult{}), InputError);
    EXPECT_THROW(coordination_figure(EnsembleResult{}), InputError);
    EXPECT_THROW(profile_figure(AnalysisResult{}), InputError);
    EXPECT_THROW(profile_figure(EnsembleResult{}), InputError);
    EXPECT_THROW(radius_figure({}, nullptr, ""), InputError);
    EXPECT_THROW(parse_plot_kind("pie"), InputError);
    EXPECT_EQ(parse_plot_kind("profile"), PlotKind::Profile);
}

// ------------------------------------------------------------------ drawing

TEST(PlotDrawing, GeometryPlacesBarsProportionallyInsideTheArea) {
    const Figure f = coordination_figure(analysis_fixture());
    const auto g = figure_geometry(f, 900, figure_height(f, 900));
    ASSERT_EQ(g.size(), 1u);
    ASSERT_EQ(g[0].bars.size(), 3u);
    const PlotRect& a = g[0].area;
    for (const PlotRect& b : g[0].bars) {
        EXPECT_GE(b.x, a.x);
        EXPECT_LE(b.x + b.w, a.x + a.w + 1e-9);
        EXPECT_NEAR(b.y + b.h, a.y + a.h, 1e-9);  // bars stand on the x axis
    }
    EXPECT_NEAR(g[0].bars[1].h / g[0].bars[0].h, 8.0, 1e-9);
    EXPECT_NEAR(g[0].bars[0].w, g[0].bars[2].w, 1e-9);
}

TEST(PlotDrawing, ALegendThatMeetsTheTitleGetsALineOfItsOwn) {
    Figure f = coordination_figure(analysis_fixture());
    const double short_top = figure_geometry(f, 900, 600)[0].area.y;
    f.panels[0].title = std::string(90, 'x');
    const auto g = figure_geometry(f, 900, 600);
    EXPECT_GT(g[0].area.y, short_top);
    EXPECT_EQ(g[0].bars.size(), 3u);
}

TEST(PlotDrawing, PngHasTheSizeAndTheBarColourWhereTheGeometrySays) {
    const Figure f = coordination_figure(analysis_fixture());
    const int h = figure_height(f, 900);
    const Png png(render_figure(f, ImageFormat::Png, 900));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png.width(), 900);
    EXPECT_EQ(png.height(), h);
    const auto g = figure_geometry(f, 900, h);
    const PlotPanel& p = f.panels[0];
    for (std::size_t i : {0u, 2u}) {  // bars 3 and 5, away from the mean's dashed line
        const PlotRect& b = g[0].bars[i];
        char want[16], got[16];
        std::snprintf(want, sizeof want, "#%06x", p.bar_colour);
        std::snprintf(got, sizeof got, "#%06x", png.at(b.x + b.w / 2, b.y + b.h / 2));
        EXPECT_STREQ(got, want) << "bar " << i;
    }
    // Between two bars, just above the axis: background.
    const double gap = 0.5 * (g[0].bars[0].x + g[0].bars[0].w + g[0].bars[1].x);
    EXPECT_EQ(png.at(gap, g[0].area.y + g[0].area.h - 5.0), kBackground);
}

TEST(PlotDrawing, SvgAndPdfAreVectorDocuments) {
    const Figure f = profile_figure(analysis_fixture());
    const std::string svg = render_figure(f, ImageFormat::Svg, 700);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    const std::string pdf = render_figure(f, ImageFormat::Pdf, 700);
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    EXPECT_THROW(render_figure(f, ImageFormat::Png, 50), InputError);
}

// ------------------------------------------------------------------ command line

class PlotCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() { dir_ = pourpack::testing::generate_small_packing("plot"); }
    static fs::path dir_;
};
fs::path PlotCli::dir_;

TEST_F(PlotCli, WithoutAnalysisJsonItAnalysesTheFolderAndWritesNothingThere) {
    const fs::path d = scratch("fresh");
    fs::copy(dir_, d);
    for (const char* what : {"coordination", "profile"}) {
        const fs::path out = scratch(std::string("fresh-") + what + ".png");
        const CliResult r = run("plot " + d.string() + " --what " + what + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << what << ": " << r.err;
        // The same picture as the library's analysis of the folder gives.
        const LoadedFolder in = load_folder(d.string());
        AnalysisOptions options;
        options.zone = in.summary.zone;
        PackingAnalysis analysis(options);
        analysis.compute(in.packing, in.graph);
        const Figure f = std::string(what) == "coordination" ? coordination_figure(analysis.result())
                                                             : profile_figure(analysis.result());
        EXPECT_EQ(slurp(out), render_figure(f, ImageFormat::Png)) << what;
        // And the same as after `pourpack analyze` (analysis.json read back).
        const fs::path analyzed = scratch(std::string("analyzed-") + what);
        fs::copy(dir_, analyzed);
        ASSERT_EQ(run("analyze " + analyzed.string()).status, 0);
        const fs::path again = scratch(std::string("analyzed-") + what + ".png");
        ASSERT_EQ(run("plot " + analyzed.string() + " --what " + what + " --out " + again.string()).status, 0);
        EXPECT_EQ(slurp(again), slurp(out)) << what;
    }
    EXPECT_FALSE(fs::exists(d / "analysis.json"));
}

TEST_F(PlotCli, AnalysisJsonIsReadBackIntoTheAnalysis) {
    const fs::path d = scratch("with-analysis");
    fs::copy(dir_, d);
    io::write_text_file((d / "analysis.json").string(), analysis_fixture_json());
    for (const char* what : {"coordination", "profile", "radius"}) {
        const fs::path out = scratch(std::string(what) + ".png");
        const CliResult r = run("plot " + d.string() + " --what " + what + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << what << ": " << r.err;
        const Png png(slurp(out));
        ASSERT_TRUE(png.ok()) << what;
        EXPECT_EQ(png.width(), 900) << what;
        if (std::string(what) == "coordination") {
            EXPECT_EQ(slurp(out), render_figure(coordination_figure(analysis_fixture()), ImageFormat::Png));
        } else if (std::string(what) == "profile") {
            EXPECT_EQ(slurp(out), render_figure(profile_figure(analysis_fixture()), ImageFormat::Png));
        }
    }
    const fs::path svg = scratch("radius.svg");
    ASSERT_EQ(run("plot " + d.string() + " --what radius --bins 12 --width-px 640 --out " + svg.string()).status, 0);
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
}

TEST_F(PlotCli, HistogramKeysOfAnalysisJsonAreSortedAsNumbers) {
    const fs::path d = scratch("keys");
    fs::copy(dir_, d);
    json doc = json::parse(analysis_fixture_json());
    doc["coordination"]["histogram"] = {{"10", 1}, {"9", 1}, {"2", 2}};
    io::write_text_file((d / "analysis.json").string(), doc.dump());
    const fs::path out = scratch("keys.png");
    ASSERT_EQ(run("plot " + d.string() + " --what coordination --out " + out.string()).status, 0);
    AnalysisResult a = analysis_fixture();
    a.coordination.histogram = {{2, 2}, {9, 1}, {10, 1}};
    EXPECT_EQ(slurp(out), render_figure(coordination_figure(a), ImageFormat::Png));
}

TEST_F(PlotCli, MalformedAnalysisJsonExitsTwoNamingTheKey) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"/coordination/histogram/x", "'x'"},     // a key that is not a number
        {"/coordination/histogram/3", "-3"},      // a negative count
        {"/profiles/d_hi", "profiles.d_hi"},      // lengths differ
        {"/packing_fraction_interior", "packing_fraction_interior"},  // missing
        {"/coordination", "coordination"},        // not an object
    };
    for (const auto& [pointer, needle] : cases) {
        json doc = json::parse(analysis_fixture_json());
        if (pointer == "/coordination/histogram/x") doc["coordination"]["histogram"]["x"] = 1;
        if (pointer == "/coordination/histogram/3") doc["coordination"]["histogram"]["3"] = -3;
        if (pointer == "/profiles/d_hi") doc["profiles"]["d_hi"] = {3.5};
        if (pointer == "/packing_fraction_interior") doc.erase("packing_fraction_interior");
        if (pointer == "/coordination") doc["coordination"] = 4;
        const fs::path d = scratch("malformed");
        fs::copy(dir_, d);
        io::write_text_file((d / "analysis.json").string(), doc.dump());
        const fs::path out = scratch("malformed.png");
        const CliResult r = run("plot " + d.string() + " --what coordination --out " + out.string());
        EXPECT_EQ(r.status, 2) << pointer;
        EXPECT_NE(r.err.find("analysis.json"), std::string::npos) << pointer << ": " << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << pointer << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << pointer << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << pointer;
    }
    // An empty histogram reads fine but has nothing to draw.
    json doc = json::parse(analysis_fixture_json());
    doc["coordination"]["histogram"] = json::object();
    const fs::path d = scratch("empty");
    fs::copy(dir_, d);
    io::write_text_file((d / "analysis.json").string(), doc.dump());
    const CliResult r = run("plot " + d.string() + " --what coordination --out " + scratch("empty.png").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
}

TEST_F(PlotCli, EnsembleJsonIsReadBackIntoThePooledResults) {
    const fs::path d = scratch("ensemble");
    fs::create_directories(d);
    io::write_text_file((d / "ensemble.json").string(), ensemble_fixture_json());
    EnsembleResult e = ensemble_fixture();
    e.rmax = 7.0;  // of the requested distribution, radius 7
    for (const char* what : {"coordination", "profile"}) {
        const fs::path out = scratch(std::string("ens-") + what + ".png");
        const CliResult r = run("plot " + d.string() + " --what " + what + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << what << ": " << r.err;
        const Figure f = std::string(what) == "coordination" ? coordination_figure(e) : profile_figure(e);
        EXPECT_EQ(slurp(out), render_figure(f, ImageFormat::Png)) << what;
    }
    const CliResult radius = run("plot " + d.string() + " --what radius --out " + scratch("ens-r.png").string());
    EXPECT_EQ(radius.status, 2);  // no runs kept
    EXPECT_NE(radius.err.find("--keep"), std::string::npos) << radius.err;

    json doc = json::parse(ensemble_fixture_json());
    doc["profiles"]["mean_coordination"].erase("ci95");
    io::write_text_file((d / "ensemble.json").string(), doc.dump());
    const CliResult bad = run("plot " + d.string() + " --what profile --out " + scratch("ens-bad.png").string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("profiles.mean_coordination.ci95"), std::string::npos) << bad.err;
}

TEST_F(PlotCli, AKeptEnsemblePlotsEachKind) {
    const fs::path d = scratch("kept");
    const CliResult g = run("ensemble --width 96 --height 96 --radius 3:7 --runs 3 --keep --quiet --out " + d.string());
    ASSERT_EQ(g.status, 0) << g.err;
    for (const char* what : {"coordination", "profile", "radius"}) {
        const fs::path out = scratch(std::string("kept-") + what + ".png");
        const CliResult r = run("plot " + d.string() + " --what " + what + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << what << ": " << r.err;
        EXPECT_TRUE(Png(slurp(out)).ok()) << what;
    }
}

TEST_F(PlotCli, AnNpyFolderPlotsLikeItsCsvTwin) {
    const fs::path d = scratch("npy");
    const CliResult g = run("generate --width 200 --height 150 --radius 3:7 --seed 2 --quiet --format npy --out " +
                            d.string());
    ASSERT_EQ(g.status, 0) << g.err;
    ASSERT_FALSE(fs::exists(d / "particles.csv"));
    for (const char* what : {"coordination", "profile", "radius"}) {
        const fs::path npy = scratch(std::string("npy-") + what + ".png"), csv = scratch(std::string("csv-") + what + ".png");
        const CliResult r = run("plot " + d.string() + " --what " + what + " --out " + npy.string());
        ASSERT_EQ(r.status, 0) << what << ": " << r.err;
        ASSERT_EQ(run("plot " + dir_.string() + " --what " + what + " --out " + csv.string()).status, 0);
        EXPECT_EQ(slurp(npy), slurp(csv)) << what;
    }
}

TEST_F(PlotCli, BadOptionsExitTwoNamingTheValue) {
    const fs::path out = scratch("bad.png");
    pourpack::testing::expect_bad_cli_cases("plot", "plot " + dir_.string(), "--out " + out.string(),
                                            {
                                                {"--what pie", "pie"},
                                                {"--what radius --width-px 12", "12"},
                                                {"--what radius --bins 0", "--bins"},
                                            },
                                            out);
    const CliResult ext = run("plot " + dir_.string() + " --what radius --out " + scratch("r.gif").string());
    EXPECT_EQ(ext.status, 2);
}
