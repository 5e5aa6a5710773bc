// A packing fraction the user chooses (calibration.hpp): the interpolation
// by hand, the strict reader, a calibration measured and read back, the
// shipped calibrations, --target-eta hitting 0.70 and 0.75 as the mean of 20
// structures on seeds the calibration never used (issue 16's figure), and
// the command line's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "pourpack/calibration.hpp"
#include "pourpack/ensemble.hpp"
#include "test_support.hpp"

using namespace pourpack;
using pourpack::testing::CliResult;
using pourpack::testing::expect_input_error;
using pourpack::testing::run_cli;
using pourpack::testing::scratch;
using pourpack::testing::slurp;
using pourpack::testing::spit;

namespace {

Calibration three_points() {
    Calibration c;
    c.key = "{}";
    c.runs = 20;
    c.source = "hand";
    c.points = {{0.0, 0.8, 0.001}, {10.0, 0.7, 0.002}, {20.0, 0.5, 0.004}};
    return c;
}

std::string calibration_text(const std::string& points) {
    return R"({"format":"pourpack-calibration","metric":"packing_fraction_interior","key":{"dimension":2},)"
           R"("runs":20,"seed":"1","points":[)" +
           points + "]}";
}

GenerateOptions paper_uniform() {
    GenerateOptions g;
    g.width = "512";
    g.height = "512";
    g.radii.radius = "3:7";
    return g;
}

}  // namespace

TEST(Calibration, InterpolatesBetweenThePointsAroundTheTarget) {
    const Calibration c = three_points();
    EXPECT_DOUBLE_EQ(c.angle_for(0.75), 5.0);
    EXPECT_DOUBLE_EQ(c.angle_for(0.6), 15.0);
    EXPECT_EQ(c.angle_for(0.8), 0.0);
    EXPECT_EQ(c.angle_for(0.5), 20.0);
    EXPECT_EQ(c.angle_for(0.7), 10.0);
    const CalibrationPoint at = c.at(15.0);
    EXPECT_DOUBLE_EQ(at.mean, 0.6);
    EXPECT_DOUBLE_EQ(at.ci95, 0.003);
    expect_input_error([&] { c.angle_for(0.81); }, {"denser", "0.5000", "0.8000", "compaction"});
    expect_input_error([&] { c.angle_for(0.49); }, {"looser", "0.5000 (rolling angle 20)"});
}

TEST(Calibration, ReaderIsStrictAndRoundTrips) {
    const Calibration c = parse_calibration(
        calibration_text(R"({"rolling_angle":0,"mean":0.8,"ci95":0.001},{"rolling_angle":10,"mean":0.7,"ci95":0.002})"),
        "c.json");
    ASSERT_EQ(c.points.size(), 2u);
    EXPECT_EQ(c.points[1].rolling_angle, 10.0);
    EXPECT_EQ(c.runs, 20u);
    const Calibration back = parse_calibration(calibration_json(c), "back");
    EXPECT_EQ(back.key, c.key);
    EXPECT_EQ(back.points[0].mean, 0.8);
    EXPECT_EQ(back.points[1].ci95, 0.002);
    const std::string one = R"({"rolling_angle":0,"mean":0.8,"ci95":0.001})";
    expect_input_error([&] { parse_calibration("[]", "c.json"); }, {"c.json", "object"});
    expect_input_error([&] { parse_calibration(calibration_text(one), "c.json"); }, {"2 to 1000"});
    expect_input_error(
        [&] { parse_calibration(calibration_text(one + R"(,{"rolling_angle":5,"mean":0.85,"ci95":0})"), "c.json"); },
        {"fall", "0.85"});
    expect_input_error(
        [&] { parse_calibration(calibration_text(one + R"(,{"rolling_angle":0,"mean":0.7,"ci95":0})"), "c.json"); },
        {"increase"});
    expect_input_error(
        [&] { parse_calibration(calibration_text(one + R"(,{"rolling_angle":90,"mean":0.7,"ci95":0})"), "c.json"); },
        {"below 90", "90"});
    expect_input_error(
        [&] { parse_calibration(calibration_text(one + R"(,{"rolling_angle":5,"mean":"x","ci95":0})"), "c.json"); },
        {"mean", "not a number"});
    std::string other = calibration_text(one + "," + one);
    other.replace(other.find("pourpack-calibration"), 20, "something-else-here!");
    expect_input_error([&] { parse_calibration(other, "c.json"); }, {"format"});
}

TEST(Calibration, ShippedOnesAreThePapersCasesAndSpheres) {
    const auto& shipped = shipped_calibrations();
    ASSERT_GE(shipped.size(), 4u);
    const std::string key = calibration_key(make_deposition_options(paper_uniform()), 4.0);
    int found = 0;
    for (const Calibration& c : shipped) {
        EXPECT_GE(c.points.size(), 8u) << c.source;
        EXPECT_GE(c.runs, 20u) << c.source;
        EXPECT_EQ(c.points.front().rolling_angle, 0.0) << c.source;
        // Frictionless interiors: the paper's 2D ones near 0.81-0.82, spheres
        // near Visscher and Bolsterli's 0.58 (docs/3d.md).
        const bool spheres = nlohmann::json::parse(c.key)["dimension"] == 3;
        EXPECT_GT(c.highest(), spheres ? 0.575 : 0.80) << c.source;
        EXPECT_LT(c.highest(), spheres ? 0.59 : 0.83) << c.source;
        found += c.key == key;
    }
    EXPECT_EQ(found, 1);
}

TEST(Calibration, MeasuredCalibrationFallsAndItsPointsComeBack) {
    GenerateOptions g;
    g.width = "120";
    g.height = "120";
    g.radii.radius = "3:7";
    const Calibration c = calibrate(g, {0.0, 20.0, 45.0}, 6, 2);
    ASSERT_EQ(c.points.size(), 3u);
    EXPECT_GT(c.points[0].mean, c.points[1].mean + 0.05);
    EXPECT_GT(c.points[1].mean, c.points[2].mean + 0.05);
    EXPECT_EQ(c.key, calibration_key(make_deposition_options(g), 4.0));
    // The same ensemble as `ensemble` makes: its mean at 20 degrees.
    GenerateOptions at20 = g;
    at20.rolling_angle = "20";
    Ensemble e(make_ensemble_options(at20, 6, 1));
    e.compute();
    EXPECT_EQ(e.metrics().at("packing_fraction_interior").mean, c.points[1].mean);
    EXPECT_EQ(c.angle_for(c.points[1].mean), 20.0);
    expect_input_error([&] { calibrate(g, {0.0}, 6, 1); }, {"two angles"});
    expect_input_error([&] { calibrate(g, {10.0, 5.0}, 6, 1); }, {"increase", "5"});
    expect_input_error([&] { calibrate(at20, {0.0, 5.0}, 6, 1); }, {"--angles"});
}

TEST(Calibration, TargetEtaHitsPointSevenAndPointSevenFiveOnFreshSeeds) {
    // Issue 16: the mean interior packing fraction of 20 structures, R
    // uniform on [3, 7] in the paper's box, within 0.005 of the target; the
    // seeds 1001.. were never run by the shipped calibration (seeds 1..40).
    for (const char* target : {"0.70", "0.75"}) {
        GenerateOptions g = paper_uniform();
        g.target_eta = target;
        g.seed = "1001";
        Ensemble e(make_ensemble_options(g, 20, 2));
        e.compute();
        const Estimate& m = e.metrics().at("packing_fraction_interior");
        EXPECT_NEAR(m.mean, std::stod(target), 0.005) << target;
        EXPECT_LT(m.ci95, 0.003) << target;
        EXPECT_GT(e.options().base.rolling_angle, 5.0) << target;
    }
}

TEST(Calibration, CommandLineCalibratesTargetsAndRefuses) {
    const auto dir = scratch("calibration", "work");
    std::filesystem::create_directories(dir);
    const std::string box = "--width 150 --height 150 --radius 3:7";
    const CliResult c = run_cli("calibration", "calibrate " + box + " --angles 0,15,30 --runs 5 --quiet --out " +
                                                   (dir / "cal.json").string());
    ASSERT_EQ(c.status, 0) << c.err;
    const Calibration cal = parse_calibration(slurp(dir / "cal.json"), "cal.json");
    const double mid = 0.5 * (cal.points[0].mean + cal.points[1].mean);
    char mid_text[32];
    std::snprintf(mid_text, sizeof mid_text, "%.17g", mid);
    const auto out = dir / "target";
    const CliResult g = run_cli("calibration", "generate " + box + " --seed 77 --target-eta " + std::string(mid_text) +
                                                   " --calibration " + (dir / "cal.json").string() + " --out " +
                                                   out.string());
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_NE(g.out.find("interior packing fraction"), std::string::npos) << g.out;
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    const double angle = s["target"]["rolling_angle"];
    EXPECT_NEAR(angle, cal.angle_for(mid), 1e-12);
    EXPECT_GT(angle, 0.0);
    EXPECT_LT(angle, 15.0);
    EXPECT_EQ(s["parameters"]["rolling_angle"], angle);
    EXPECT_GT(s["target"]["reached"].get<double>(), 0.5);
    EXPECT_EQ(s["target"]["calibration_runs"], 5);
    EXPECT_EQ(run_cli("calibration", "validate " + out.string()).status, 0);

    const auto never = dir / "never";
    pourpack::testing::expect_bad_cli_cases(
        "calibration", "generate " + box, "--out " + never.string(),
        {{"--target-eta 0.75", "no calibration"},
         {"--target-eta 0.75 --calibration " + (dir / "cal.json").string() + " --rolling-angle 5", "not both"},
         {"--calibration " + (dir / "cal.json").string(), "needs --target-eta"},
         {"--target-eta 0.95 --calibration " + (dir / "cal.json").string(), "denser"},
         {"--target-eta 0.2 --calibration " + (dir / "cal.json").string(), "looser"},
         {"--target-eta 1.5 --calibration " + (dir / "cal.json").string(), "1.5"},
         {"--target-eta 0.75 --calibration /nonexistent/cal.json", "/nonexistent/cal.json"}},
        never);
    pourpack::testing::expect_bad_cli_cases(
        "calibration", "calibrate " + box + " --runs 3", "",
        {{"--angles 0,10 --out /nonexistent/dir/cal.json", "/nonexistent/dir"},
         {"--angles 10,5 --out " + (dir / "c2.json").string(), "increase"},
         {"--angles 0,abc --out " + (dir / "c2.json").string(), "abc"},
         {"--angles 0,10 --rolling-angle 5 --out " + (dir / "c2.json").string(), "--angles"}},
        dir / "c2.json");
}
