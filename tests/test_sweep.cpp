// Parameter sweeps: the product grid in order, each point's figures those of
// `pourpack ensemble` with its options (its folder byte-identical), values
// with commas, unknown parameter names, and a sweep in shards merged to the
// same sweep.csv; sweep.csv read back and drawn (plot --what sweep).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "decoded_png.hpp"
#include "pourpack/render/plots.hpp"
#include "pourpack/sweep.hpp"
#include "test_support.hpp"

using namespace pourpack;
using pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::TempDir;
namespace fs = std::filesystem;

namespace {

CliResult cli(const std::string& args) { return pourpack::testing::run_cli("sweep", args); }

const std::string kBase = "--width 60 --height 60 --seed 5 --runs 3 --quiet";
const std::string kParams = "--param radius=2:4 --param radius=2:3 --param neck=0 --param neck=0.5";

std::vector<std::string> split_csv_line(const std::string& line) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += line[++i];
            else if (c == '"') quoted = false;
            else cur += c;
        } else if (c == '"') quoted = true;
        else if (c == ',') {
            out.push_back(cur);
            cur.clear();
        } else cur += c;
    }
    out.push_back(cur);
    return out;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
    std::istringstream in(slurp(p));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(split_csv_line(line));
    return rows;
}

}  // namespace

TEST(Sweep, ParametersGroupByNameInOrderAndKeepCommas) {
    const auto p = parse_sweep_parameters({"radius=3:7", "neck=0", "radius=3:5", "mixture=3.5:0.7,7:0.3", "neck=0.5"});
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].name, "radius");
    EXPECT_EQ(p[0].values, (std::vector<std::string>{"3:7", "3:5"}));
    EXPECT_EQ(p[1].values, (std::vector<std::string>{"0", "0.5"}));
    EXPECT_EQ(p[2].values, (std::vector<std::string>{"3.5:0.7,7:0.3"}));
    pourpack::testing::expect_input_error([] { parse_sweep_parameters({"radious=3", "neck=0", "foo=1"}); },
                                          {"unknown parameters", "'radious'", "'foo'"});
    pourpack::testing::expect_input_error([] { parse_sweep_parameters({"radius"}); }, {"'radius'", "NAME=VALUE"});
    pourpack::testing::expect_input_error([] { parse_sweep_parameters({"radius="}); }, {"empty value"});
    pourpack::testing::expect_input_error([] { parse_sweep_parameters({"neck=0", "neck=0"}); }, {"twice"});
    pourpack::testing::expect_input_error([] { parse_sweep_parameters({}); }, {"--param"});
}

TEST(Sweep, GridIsTheProductFirstParameterSlowest) {
    GenerateOptions base;
    const auto params = parse_sweep_parameters({"radius=2:4", "radius=2:3", "neck=0", "neck=0.5", "neck=1"});
    const auto points = sweep_grid(base, params);
    ASSERT_EQ(points.size(), 6u);
    EXPECT_EQ(points[0].values, (std::vector<std::string>{"2:4", "0"}));
    EXPECT_EQ(points[2].values, (std::vector<std::string>{"2:4", "1"}));
    EXPECT_EQ(points[3].values, (std::vector<std::string>{"2:3", "0"}));
    EXPECT_EQ(points[5].generate.radii.radius, "2:3");
    EXPECT_EQ(points[5].generate.neck, "1");
    EXPECT_EQ(points[5].generate.seed, base.seed);
    // A point whose options are bad is named.
    pourpack::testing::expect_input_error(
        [&] { sweep_grid(base, parse_sweep_parameters({"radius=2:4", "neck=0", "neck=3"})); },
        {"sweep point radius=2:4 neck=3", "neck must be"});
}

TEST(Sweep, EachRowIsThePointsEnsembleAndItsFolderIsByteIdentical) {
    const TempDir tmp("sweep");
    const fs::path out = tmp.path() / "sweep";
    const CliResult r = cli("sweep " + kBase + " " + kParams + " --ensembles --threads 2 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = read_csv(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 5u);
    ASSERT_GE(rows[0].size(), 5u);
    EXPECT_EQ(rows[0][0], "radius");
    EXPECT_EQ(rows[0][1], "neck");
    EXPECT_EQ(rows[0][2], "runs");
    EXPECT_EQ(rows[0][3], "n_mean");
    EXPECT_EQ(rows[0][4], "n_ci95");
    const char* radius[] = {"2:4", "2:4", "2:3", "2:3"};
    const char* neck[] = {"0", "0.5", "0", "0.5"};
    for (int p = 0; p < 4; ++p) {
        const fs::path single = tmp.path() / ("single-" + std::to_string(p));
        const CliResult e = cli("ensemble " + kBase + " --radius " + radius[p] + " --neck " + neck[p] + " --out " +
                                single.string());
        ASSERT_EQ(e.status, 0) << e.err;
        char name[32];
        std::snprintf(name, sizeof name, "point-%04d", p + 1);
        EXPECT_EQ(slurp(out / name / "runs.csv"), slurp(single / "runs.csv")) << name;
        EXPECT_EQ(slurp(out / name / "ensemble.json"), slurp(single / "ensemble.json")) << name;
        const auto j = nlohmann::json::parse(slurp(single / "ensemble.json"));
        const auto& row = rows[static_cast<std::size_t>(p) + 1];
        EXPECT_EQ(row[0], radius[p]);
        EXPECT_EQ(row[1], neck[p]);
        EXPECT_EQ(row[2], "3");
        for (std::size_t c = 3; c < rows[0].size(); ++c) {
            const std::string& col = rows[0][c];
            const std::size_t us = col.rfind('_');
            const std::string metric = col.substr(0, us), what = col.substr(us + 1);
            ASSERT_TRUE(j["metrics"].contains(metric)) << col;
            EXPECT_EQ(std::strtod(row[c].c_str(), nullptr), j["metrics"][metric][what].get<double>()) << name << " " << col;
        }
    }
}

TEST(Sweep, MixtureValuesWithCommasAreQuotedColumns) {
    const TempDir tmp("sweep");
    const fs::path out = tmp.path() / "s";
    const CliResult r = cli("sweep " + kBase + " --param mixture=2:0.5,3:0.5 --param mixture=2:0.3,4:0.7 --out " +
                            out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = slurp(out / "sweep.csv");
    EXPECT_NE(text.find("\n\"2:0.5,3:0.5\",3,"), std::string::npos) << text;
    const auto rows = read_csv(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2][0], "2:0.3,4:0.7");
    EXPECT_EQ(rows[2].size(), rows[0].size());
}

TEST(Sweep, BadParametersAreOneLineErrorsWithNoOutput) {
    const TempDir tmp("sweep");
    const fs::path out = tmp.path() / "s";
    pourpack::testing::expect_bad_cli_cases(
        "sweep", "sweep " + kBase, "--out " + out.string(),
        {{"--param radious=3 --param neck=0 --param foo=2", "'radious', 'foo'"},
         {"--param radius", "'radius'"},
         {"--param neck=0 --param neck=9", "neck=9"},
         {"--param dim=x", "'x'"},
         {"--param radius=3 --keep", "--keep"},
         {"--param radius=3 --shard 3/2", "'3/2'"}},
        out);
}

TEST(Sweep, ShardedSweepMergesToTheSameTable) {
    const TempDir tmp("sweep");
    const fs::path one = tmp.path() / "one";
    ASSERT_EQ(cli("sweep " + kBase + " " + kParams + " --ensembles --out " + one.string()).status, 0);
    std::string dirs;
    for (int i = 1; i <= 5; ++i) {  // 12 tasks in 5 shards: blocks across points
        const fs::path d = tmp.path() / ("s" + std::to_string(i));
        const CliResult r = cli("sweep " + kBase + " " + kParams + " --shard " + std::to_string(i) + "/5 --out " + d.string());
        ASSERT_EQ(r.status, 0) << r.err;
        dirs += " " + d.string();
    }
    const fs::path merged = tmp.path() / "merged";
    const CliResult r = cli("merge" + dirs + " --ensembles --quiet --out " + merged.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(merged / "sweep.csv"), slurp(one / "sweep.csv"));
    EXPECT_EQ(slurp(merged / "point-0003" / "ensemble.json"), slurp(one / "point-0003" / "ensemble.json"));
    // A sweep's shard and an ensemble's do not mix.
    const fs::path e = tmp.path() / "e";
    ASSERT_EQ(cli("ensemble " + kBase + " --shard 1/5 --out " + e.string()).status, 0);
    const CliResult bad = cli("merge " + e.string() + dirs.substr(dirs.find(' ', 1)) + " --out " + (tmp.path() / "m").string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("mixed studies"), std::string::npos) << bad.err;
}

// sweep.csv read back: the values of the program's file, field for field
// (quoted mixtures included), and plot --what sweep draws a series per
// combination of the other parameters with the points' colours.
TEST(SweepCsv, ReadsBackTheProgramsTableAndPlotsIt) {
    const TempDir tmp("sweep");
    const fs::path out = tmp.path() / "s";
    const CliResult r = cli("sweep " + kBase + " --param mixture=2:0.5,3:0.5 --param mixture=2:0.3,4:0.7 " +
                            "--param neck=0 --param neck=0.5 --param neck=1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const SweepTable t = read_sweep_csv((out / "sweep.csv").string());
    const auto rows = read_csv(out / "sweep.csv");
    ASSERT_EQ(t.parameters, (std::vector<std::string>{"mixture", "neck"}));
    ASSERT_EQ(t.values.size(), 6u);
    ASSERT_EQ(t.metrics, ensemble_metric_names());
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_EQ(t.values[i][0], rows[i + 1][0]);
        EXPECT_EQ(t.values[i][1], rows[i + 1][1]);
        EXPECT_EQ(t.runs[i], 3u);
        for (std::size_t m = 0; m < t.metrics.size(); ++m) {
            EXPECT_EQ(t.mean[m][i], std::strtod(rows[i + 1][3 + 2 * m].c_str(), nullptr)) << i << " " << m;
            EXPECT_EQ(t.ci95[m][i], std::strtod(rows[i + 1][4 + 2 * m].c_str(), nullptr)) << i << " " << m;
        }
    }
    EXPECT_EQ(t.values[3][0], "2:0.3,4:0.7");

    // Numbers on x (neck): one series per mixture, three points each, in x order,
    // the interval as error bars.
    const render::Figure f = render::sweep_figure(t, "neck", "packing_fraction");
    ASSERT_EQ(f.panels.size(), 1u);
    const auto& series = f.panels[0].series;
    ASSERT_EQ(series.size(), 2u);
    EXPECT_EQ(series[1].label, "mixture = 2:0.3,4:0.7");
    EXPECT_EQ(series[1].x, (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_EQ(series[1].y[2], t.mean[1][5]);
    EXPECT_EQ(series[1].err[2], t.ci95[1][5]);
    // Text on x (mixture): positions 1 and 2, named in the axis label.
    const render::Figure g = render::sweep_figure(t, "mixture", "f_mean");
    ASSERT_EQ(g.panels[0].series.size(), 3u);
    EXPECT_EQ(g.panels[0].series[0].x, (std::vector<double>{1.0, 2.0}));
    EXPECT_NE(g.panels[0].x_label.find("1 = 2:0.5,3:0.5, 2 = 2:0.3,4:0.7"), std::string::npos) << g.panels[0].x_label;
    pourpack::testing::expect_input_error([&] { render::sweep_figure(t, "radius", "f_mean"); },
                                          {"--x: 'radius'", "mixture, neck"});
    pourpack::testing::expect_input_error([&] { render::sweep_figure(t, "neck", "density"); }, {"--y: 'density'"});

    const fs::path png = tmp.path() / "sweep.png";
    const CliResult p = cli("plot " + out.string() + " --what sweep --x neck --y f_mean --out " + png.string());
    ASSERT_EQ(p.status, 0) << p.err;
    const pourpack::testing::DecodedPng img(slurp(png));
    ASSERT_TRUE(img.ok());
    std::size_t first = 0, second = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            first += img.at(x, y) == 0x31688E;
            second += img.at(x, y) == 0xD1495B;
        }
    EXPECT_GT(first, 100u);
    EXPECT_GT(second, 100u);
    // Bad input: one line, exit 2, no picture.
    for (const std::string bad : {"--what sweep --x radius", "--what sweep --y density", "--what coordination --x neck"}) {
        const fs::path never = tmp.path() / "never.png";
        const CliResult b = cli("plot " + out.string() + " " + bad + " --out " + never.string());
        EXPECT_EQ(b.status, 2) << bad;
        EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
        EXPECT_FALSE(fs::exists(never)) << bad;
    }
    const CliResult none = cli("plot " + tmp.path().string() + " --what sweep --out " + (tmp.path() / "n.png").string());
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find("sweep.csv"), std::string::npos) << none.err;
}

// The reader is strict: each malformed file is an InputError naming the file
// and the line.
TEST(SweepCsv, MalformedFilesAreRejectedNamingTheLine) {
    const TempDir tmp("sweep");
    std::string header = "neck,runs";
    for (const auto& m : ensemble_metric_names()) header += "," + m + "_mean," + m + "_ci95";
    std::string row = "0.5,3";
    for (std::size_t m = 0; m < ensemble_metric_names().size(); ++m) row += ",1.5,0.25";
    const fs::path good = tmp.path() / "good.csv";
    pourpack::testing::spit(good, header + "\n" + row + "\n\"a \"\"b\"\", c\"" + row.substr(3) + "\n");
    const SweepTable t = read_sweep_csv(good.string());
    ASSERT_EQ(t.values.size(), 2u);
    EXPECT_EQ(t.values[1][0], "a \"b\", c");
    struct Case {
        const char* name;
        std::string text;
        const char* what;
    };
    const std::string bad_metric = header.substr(0, header.size() - 4) + "_ci96";
    const std::vector<Case> cases = {
        {"empty", "", "empty file"},
        {"header-only", header + "\n", "no point"},
        {"no-parameter", header.substr(5) + "\n" + row.substr(4) + "\n", "line 1"},
        {"bad-metric", bad_metric + "\n" + row + "\n", "line 1"},
        {"runs-twice", "runs," + header + "\n3," + row + "\n", "line 1"},
        {"short-row", header + "\n" + row.substr(0, row.size() - 5) + "\n", "line 2"},
        {"runs-zero", header + "\n0.5,0" + row.substr(5) + "\n", "line 2"},
        {"runs-real", header + "\n0.5,2.5" + row.substr(5) + "\n", "line 2"},
        {"text-figure", header + "\n" + row.substr(0, row.size() - 4) + "high\n", "line 2"},
        {"open-quote", header + "\n\"0.5" + row.substr(3) + "\n", "line 2"},
        {"stray-quote", header + "\n0\"5" + row.substr(3) + "\n", "line 2"},
        {"after-quote", header + "\n\"0\"5" + row.substr(3) + "\n", "line 2"},
    };
    for (const Case& c : cases) {
        const fs::path f = tmp.path() / (std::string(c.name) + ".csv");
        pourpack::testing::spit(f, c.text);
        pourpack::testing::expect_input_error([&] { read_sweep_csv(f.string()); }, {f.string(), c.what});
    }
}
