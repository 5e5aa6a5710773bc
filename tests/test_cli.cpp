// The `pourpack` program as a user runs it: files, exit codes, messages,
// reproducibility, and nothing left behind on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using Result = pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("cli", name); }
Result run(const std::string& args) { return pourpack::testing::run_cli("cli", args); }

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

}  // namespace

TEST(Cli, PaperDefaultCaseWritesEveryFileAndValidates) {
    const fs::path d = scratch("mono");
    const Result r = run("generate --width 512 --height 512 --radius 7 --seed 1 --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"particles.csv", "contacts.mtx", "connectivity.txt", "summary.json"})
        EXPECT_TRUE(fs::exists(d / f)) << f;
    const auto s = summary(d);
    const auto n = s["n"].get<std::size_t>();
    EXPECT_GT(n, 1300u);
    EXPECT_NEAR(s["packing_fraction"].get<double>(), 0.80, 0.02);
    EXPECT_EQ(s["parameters"]["seed"].get<int>(), 1);
    for (const char* k : {"deposition_s", "contacts_s", "write_s"}) EXPECT_TRUE(s["timings"].contains(k)) << k;
    // Dense matrix: n+4 rows of n+4 zeros and ones, symmetric with the .mtx.
    std::ifstream dense(d / "connectivity.txt");
    std::string line;
    std::size_t rows = 0;
    while (std::getline(dense, line)) {
        std::istringstream ls(line);
        std::size_t cols = 0;
        int v;
        while (ls >> v) {
            ASSERT_TRUE(v == 0 || v == 1);
            ++cols;
        }
        ASSERT_EQ(cols, n + 4) << "row " << rows;  // monodisperse: no R column
        ++rows;
    }
    EXPECT_EQ(rows, n + 4);
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 0) << v.out;
}

TEST(Cli, PolydisperseAndMixtureFormsWorkAsWritten) {
    const fs::path a = scratch("poly"), b = scratch("mix");
    ASSERT_EQ(run("generate --width 512 --height 512 --radius 3:7 --seed 1 --out " + a.string()).status, 0);
    ASSERT_EQ(run("generate --width 512 --height 512 --mixture 3.5:0.7,7:0.3 --seed 1 --out " + b.string()).status, 0);
    EXPECT_EQ(run("validate " + a.string()).status, 0);
    EXPECT_EQ(run("validate " + b.string()).status, 0);
    // Polydisperse dense form carries the extra R column.
    std::ifstream dense(a / "connectivity.txt");
    std::string first;
    std::getline(dense, first);
    std::istringstream ls(first);
    std::size_t cols = 0;
    std::string tok;
    while (ls >> tok) ++cols;
    EXPECT_EQ(cols, summary(a)["n"].get<std::size_t>() + 5);
}

TEST(Cli, SameSeedGivesByteIdenticalFiles) {
    const fs::path a = scratch("same-a"), b = scratch("same-b"), c = scratch("same-c");
    const std::string args = "generate --width 200 --height 150 --radius 2:5 --seed 42 --out ";
    ASSERT_EQ(run(args + a.string()).status, 0);
    ASSERT_EQ(run(args + b.string()).status, 0);
    ASSERT_EQ(run("generate --width 200 --height 150 --radius 2:5 --seed 43 --out " + c.string()).status, 0);
    for (const char* f : {"particles.csv", "contacts.mtx", "connectivity.txt"}) {
        EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
        EXPECT_NE(slurp(a / f), slurp(c / f)) << f;
    }
    auto sa = summary(a), sb = summary(b);
    sa.erase("timings");
    sb.erase("timings");
    EXPECT_EQ(sa.dump(), sb.dump());
}

TEST(Cli, BadInputExitsTwoWithOneLineNamingTheValueAndLeavesNothing) {
    const fs::path blocker = scratch("blocker-file");
    std::ofstream(blocker) << "not a folder";
    const fs::path d = scratch("bad");
    pourpack::testing::expect_bad_cli_cases("cli", "generate", "--out " + d.string(),
                                            {
                                                {"--radius -3", "-3"},
                                                {"--radius 0", "0"},
                                                {"--radius nan", "nan"},
                                                {"--radius inf", "inf"},
                                                {"--radius 7:3", "7"},
                                                {"--radius 300", "300"},
                                                {"--width 0", "0"},
                                                {"--width -5", "-5"},
                                                {"--height 0", "0"},
                                                {"--height abc", "abc"},
                                                {"--mixture 3.5:0.7,7", "7"},
                                                {"--mixture 3.5:-0.7,7:0.3", "-0.7"},
                                                {"--mixture 3.5:x,7:0.3", "x"},
                                                {"--normal 5", "5"},
                                                {"--sieve /nonexistent/sieve.csv", "/nonexistent/sieve.csv"},
                                                {"--method leapfrog", "leapfrog"},
                                                {"--by weight --mixture 1:1", "weight"},
                                                {"--eps -1", "-1"},
                                                {"--dy 0 --method step", "0"},
                                                {"--max-failures 0", "0"},
                                                {"--count -5", "-5"},
                                                {"--count 0", "0"},
                                                {"--seed -1", "-1"},
                                                {"--seed x", "x"},
                                                {"--radius 3:7 --mixture 3:1", "--mixture"},
                                            },
                                            d);
    const Result r = run("generate --radius 7 --out " + (blocker / "sub").string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("blocker-file"), std::string::npos) << r.err;
    const Result u = run("generate --radius 7 --frobnicate 3 --out " + scratch("u").string());
    EXPECT_EQ(u.status, 2);
    EXPECT_FALSE(fs::exists(scratch("u")));
}

TEST(Cli, AnOpenBoxNeedsACount) {
    const fs::path d = scratch("open");
    ASSERT_EQ(run("generate --width 300 --radius 3:5 --count 500 --out " + d.string()).status, 0);
    const auto s = summary(d);
    EXPECT_EQ(s["n"].get<int>(), 500);
    EXPECT_TRUE(s["parameters"]["height"].is_null());
    EXPECT_EQ(s["wall_contacts"]["lid"].get<int>(), 0);
    EXPECT_EQ(run("validate " + d.string()).status, 0);
}

TEST(Cli, ValidateRejectsATamperedPackingAndAMalformedFile) {
    const fs::path d = scratch("tamper");
    ASSERT_EQ(run("generate --width 100 --height 100 --radius 3 --seed 5 --out " + d.string()).status, 0);
    ASSERT_EQ(run("validate " + d.string()).status, 0);
    // Move disc 2 onto disc 1: overlap, and the matrix no longer matches.
    std::string csv = slurp(d / "particles.csv");
    std::istringstream in(csv);
    std::string header, l1, l2, rest;
    std::getline(in, header);
    std::getline(in, l1);
    std::getline(in, l2);
    std::stringstream tail;
    tail << in.rdbuf();
    const std::string moved = "2" + l1.substr(l1.find(','));
    std::ofstream(d / "particles.csv") << header << "\n" << l1 << "\n" << moved << "\n" << tail.str();
    const Result bad = run("validate " + d.string());
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.out.find("FAIL  overlap"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("FAIL  matrix"), std::string::npos) << bad.out;
    std::ofstream(d / "particles.csv") << "id,x,y,r\n1,2,3\n";
    const Result malformed = run("validate " + d.string());
    EXPECT_EQ(malformed.status, 2);
    EXPECT_NE(malformed.err.find("particles.csv"), std::string::npos) << malformed.err;
    EXPECT_EQ(run("validate " + scratch("nothing-here").string()).status, 2);
}

TEST(Cli, SteppedMethodRunsAndValidates) {
    const fs::path d = scratch("step");
    const Result r = run("generate --width 100 --height 60 --radius 3 --method step --dy 0.03 --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(summary(d)["parameters"]["method"], "step");
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 0) << v.out;
}

TEST(Cli, AnalyzeWritesAnalysisJsonWithTheDocumentedKeys) {
    const fs::path d = scratch("analyze");
    ASSERT_EQ(run("generate --width 300 --height 300 --radius 2:5 --seed 3 --out " + d.string()).status, 0);
    const Result r = run("analyze " + d.string() + " --zone 4");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("interior coordination"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(slurp(d / "analysis.json"));
    for (const char* k : {"n", "packing_fraction", "packing_fraction_interior", "zone", "interior_n", "coordination",
                          "coordination_all", "wall_contacts", "by_radius", "profiles"})
        EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k : {"mean", "min", "max", "std", "histogram"}) EXPECT_TRUE(j["coordination"].contains(k)) << k;
    EXPECT_EQ(j["n"], summary(d)["n"]);
    EXPECT_FALSE(j["by_radius"].empty());
    // Interior figures agree with those generate put in summary.json.
    EXPECT_DOUBLE_EQ(j["coordination"]["mean"].get<double>(), summary(d)["mean_coordination_interior"].get<double>());
    // --json prints the same document.
    const Result js = run("analyze --json " + d.string());
    EXPECT_EQ(nlohmann::json::parse(js.out), j);
    // A packing from elsewhere: no summary.json, no contacts.mtx.
    fs::remove(d / "summary.json");
    fs::remove(d / "contacts.mtx");
    EXPECT_EQ(run("analyze " + d.string()).status, 2);  // needs the box
    const Result foreign = run("analyze --width 300 --height 300 " + d.string());
    EXPECT_EQ(foreign.status, 0) << foreign.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(d / "analysis.json"))["coordination"], j["coordination"]);
}

TEST(Cli, EnsembleAndPaperRejectBadCountsAndWriteTheirFiles) {
    EXPECT_EQ(run("ensemble --runs 0 --out " + scratch("e0").string()).status, 2);
    EXPECT_FALSE(fs::exists(scratch("e0")));
    EXPECT_EQ(run("ensemble --runs 3 --threads 0 --out " + scratch("e1").string()).status, 2);
    const fs::path p = scratch("paper"), doc = scratch("paper.md");
    const Result r = run("paper --runs 2 --quiet --out " + p.string() + " --doc " + doc.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string md = slurp(doc);
    for (const char* c : {"mono", "poly", "bidisperse"}) EXPECT_TRUE(fs::exists(p / c / "ensemble.json")) << c;
    // The table's "pourpack" column is the ensemble's: the monodisperse row
    // ends with the mean n and its 95 % half-width from mono/ensemble.json.
    const auto mono = nlohmann::json::parse(slurp(p / "mono" / "ensemble.json"))["metrics"]["n"];
    char ours[64];
    std::snprintf(ours, sizeof ours, "%.1f \u00b1 %.1f |", mono["mean"].get<double>(), mono["ci95"].get<double>());
    const std::size_t row = md.find("| monodisperse R = 7");
    ASSERT_NE(row, std::string::npos) << md;
    const std::string line = md.substr(row, md.find('\n', row) - row);
    EXPECT_NE(line.find("| discs n |"), std::string::npos) << line;
    EXPECT_EQ(line.substr(line.size() - std::strlen(ours)), ours) << line;
}

// --format none: the statistics of a run without its particle files; the
// summary is the csv run's but for the files and the timings.
TEST(Cli, FormatNoneWritesTheSummaryOnly) {
    const fs::path csv = scratch("none-csv"), none = scratch("none-none");
    const std::string args = "generate --width 120 --radius 1 --count 3000 --seed 4 --no-dense --quiet --out ";
    ASSERT_EQ(run(args + csv.string()).status, 0);
    ASSERT_EQ(run(args + none.string() + " --format none").status, 0);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(none)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"summary.json"});
    nlohmann::json a = summary(csv), b = summary(none);
    EXPECT_EQ(b["files"], nlohmann::json::array({"summary.json"}));
    EXPECT_EQ(b["contacts"], a["contacts"]);
    EXPECT_GT(b["contacts"].get<int>(), 3000);
    for (nlohmann::json* j : {&a, &b}) j->erase("files"), j->erase("timings");
    EXPECT_EQ(a, b);
    const Result v = run("validate " + none.string());
    EXPECT_EQ(v.status, 2);
    EXPECT_NE(v.err.find("neither particles.csv nor particles.npy"), std::string::npos) << v.err;
    const Result mixed = run(args + scratch("none-mixed").string() + " --format none,mat");
    EXPECT_EQ(mixed.status, 2);
    EXPECT_NE(mixed.err.find("'none' (no particle files) cannot be combined"), std::string::npos) << mixed.err;
}

TEST(Cli, ARunTooBigForMemoryIsRefusedUpFront) {
    const fs::path d = scratch("huge");
    const Result r = run("generate --width 1e6 --radius 1 --count 2000000000 --no-stream --out " + d.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("too big for memory"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2000000000"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d));
}

namespace {

/// Names of everything in a folder, sorted.
std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// `text` with every occurrence of `from` replaced by `to` (folder names in
/// the programs' outputs).
std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

/// Runs `args` (a command that must refuse its input): exit status 2, one
/// line on stderr containing every needle, and `dir` left exactly as it was,
/// `out` (a picture, a folder) not created.
void expect_refused(const std::string& args, const std::vector<std::string>& needles, const fs::path& dir,
                    const fs::path& out = {}) {
    const std::vector<std::string> before = listing(dir);
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    for (const std::string& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(listing(dir), before) << args << ": nothing may be written into the folder";
    if (!out.empty()) {
        EXPECT_FALSE(fs::exists(out)) << args;
    }
}

}  // namespace

// `generate --format npy` writes no CSV: every reader takes the npy folder
// and gives, byte for byte, what it gives for the CSV folder of the same run.
TEST(Cli, AnNpyOnlyFolderGoesThroughEveryCommandLikeItsCsvTwin) {
    const fs::path npy = scratch("twin-npy"), csv = scratch("twin-csv");
    const std::string args = "generate --width 200 --height 150 --radius 3:7 --seed 2 --quiet --out ";
    ASSERT_EQ(run(args + csv.string()).status, 0);
    const Result g = run(args + npy.string() + " --format npy");
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_TRUE(fs::exists(npy / "particles.npy"));
    EXPECT_TRUE(fs::exists(npy / "contacts.npy"));
    EXPECT_FALSE(fs::exists(npy / "particles.csv"));
    EXPECT_FALSE(fs::exists(npy / "contacts.mtx"));
    // Each command on both folders; outputs compared with the folder's name
    // replaced by DIR.
    struct Step {
        std::string name, args;  // args: DIR and OUT are replaced
        std::string out;         // a file the command writes, compared too ("" if none)
    };
    const std::vector<Step> steps = {
        {"validate", "validate DIR", ""},
        {"analyze", "analyze DIR", "DIR/analysis.json"},
        {"render", "render DIR --contacts --color coordination --out OUT.svg", "OUT.svg"},
        {"render-cluster", "render DIR --contacts --color cluster --out OUT.svg", "OUT.svg"},
        {"plot", "plot DIR --what coordination --out OUT.svg", "OUT.svg"},
        {"plot-profile", "plot DIR --what profile --out OUT.svg", "OUT.svg"},
        {"percolate", "percolate DIR --runs 20 --direction both --out OUT", "OUT/percolation.json"},
        {"percolate-bond", "percolate DIR --bond --runs 20 --out OUT", "OUT/percolation.csv"},
    };
    for (const Step& s : steps) {
        std::string outputs[2];
        for (int k = 0; k < 2; ++k) {
            const fs::path dir = k == 0 ? csv : npy;
            const fs::path out = scratch(s.name + (k == 0 ? "-csv" : "-npy"));
            const std::string a = replace_all(replace_all(s.args, "DIR", dir.string()), "OUT", out.string());
            const Result r = run(a);
            EXPECT_EQ(r.status, 0) << a << ": " << r.err;
            // The times a command reports differ from run to run.
            std::string text = std::regex_replace(r.out, std::regex("[0-9.]+ s\\b"), "T s");
            if (!s.out.empty()) {
                const fs::path file = replace_all(replace_all(s.out, "DIR", dir.string()), "OUT", out.string());
                std::string bytes = slurp(file);
                EXPECT_FALSE(bytes.empty()) << a << ": " << file;
                if (file.extension() == ".json") {
                    nlohmann::json j = nlohmann::json::parse(bytes);
                    j.erase("timings");
                    bytes = j.dump(1);
                }
                text += bytes;
            }
            outputs[k] = replace_all(replace_all(text, dir.string(), "DIR"), out.string(), "OUT");
        }
        const auto diff = std::mismatch(outputs[0].begin(), outputs[0].end(), outputs[1].begin(), outputs[1].end());
        const auto at = static_cast<std::size_t>(diff.first - outputs[0].begin());
        EXPECT_TRUE(outputs[0] == outputs[1])
            << s.name << ": the npy folder's output differs at byte " << at << ": csv '"
            << outputs[0].substr(at < 80 ? 0 : at - 80, 160) << "' npy '" << outputs[1].substr(at < 80 ? 0 : at - 80, 160)
            << "'";
    }
}

// A contacts.mtx entry between two walls (lid n+4, right wall n+3): every
// reader refuses the folder with one line naming the entry, and writes nothing.
TEST(Cli, AWallWallContactIsBadInputForEveryReader) {
    const fs::path d = scratch("wall-wall");
    ASSERT_EQ(run("generate --width 100 --height 80 --radius 3:5 --seed 4 --quiet --out " + d.string()).status, 0);
    const std::size_t n = summary(d)["n"].get<std::size_t>();
    // Append the entry and count it in the size line (the third line).
    std::istringstream in(slurp(d / "contacts.mtx"));
    std::string banner, comment, size, rest;
    std::getline(in, banner);
    std::getline(in, comment);
    std::getline(in, size);
    std::stringstream entries;
    entries << in.rdbuf();
    std::istringstream sz(size);
    std::size_t rows = 0, cols = 0, nnz = 0;
    sz >> rows >> cols >> nnz;
    ASSERT_EQ(rows, n + 4);
    const std::string entry = std::to_string(n + 4) + " " + std::to_string(n + 3);
    std::ofstream(d / "contacts.mtx") << banner << "\n"
                                      << comment << "\n"
                                      << rows << " " << cols << " " << nnz + 1 << "\n"
                                      << entries.str() << entry << "\n";
    const std::vector<std::string> needles = {"contacts.mtx", "(" + std::to_string(n + 4) + ", " +
                                                                  std::to_string(n + 3) + ")",
                                              "two walls"};
    const fs::path pic = scratch("wall-wall.png"), perc = scratch("wall-wall-perc");
    expect_refused("validate " + d.string(), needles, d);
    expect_refused("analyze " + d.string(), needles, d);
    expect_refused("render " + d.string() + " --contacts --out " + pic.string(), needles, d, pic);
    expect_refused("render " + d.string() + " --color cluster --out " + pic.string(), needles, d, pic);
    expect_refused("percolate " + d.string(), needles, d);
    expect_refused("percolate " + d.string() + " --out " + perc.string(), needles, d, perc);
    expect_refused("percolate " + (d / "contacts.mtx").string(), needles, d);
    expect_refused("plot " + d.string() + " --what coordination --out " + pic.string(), needles, d, pic);
}

// The grids are sized by the discs, not the box: ten discs in a box 1e12 wide.
TEST(Cli, TenDiscsInAVeryWideBoxArePlacedAndValidate) {
    const fs::path d = scratch("wide");
    const Result r = run("generate --width 1e12 --count 10 --radius 1 --quiet --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(summary(d)["n"].get<int>(), 10);
    const Result v = run("validate " + d.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    const Result a = run("analyze " + d.string());
    EXPECT_EQ(a.status, 0) << a.err;
}

// A summary.json whose box is not finite and positive, or whose area
// overflows: one line naming the value, exit 2, no analysis.json, no picture.
TEST(Cli, ABadBoxInSummaryJsonIsBadInputForEveryReader) {
    const fs::path d = scratch("bad-box");
    ASSERT_EQ(run("generate --width 100 --height 100 --radius 3 --seed 5 --quiet --out " + d.string()).status, 0);
    const nlohmann::json good = summary(d);
    struct Case {
        double width, height;
        std::string needle;
    };
    for (const Case& c : {Case{-5, 100, "-5"}, Case{1e308, 100, "e+308"}, Case{100, 0, "height"}}) {
        SCOPED_TRACE(c.needle);
        nlohmann::json s = good;
        s["parameters"]["width"] = c.width;
        s["parameters"]["height"] = c.height;
        std::ofstream(d / "summary.json") << s.dump(2) << "\n";
        const std::vector<std::string> needles = {"summary.json", c.needle};
        const fs::path pic = scratch("bad-box.png"), perc = scratch("bad-box-perc");
        expect_refused("analyze " + d.string(), needles, d);
        expect_refused("analyze --json " + d.string(), needles, d);
        expect_refused("validate " + d.string(), needles, d);
        expect_refused("render " + d.string() + " --out " + pic.string(), needles, d, pic);
        expect_refused("plot " + d.string() + " --what profile --out " + pic.string(), needles, d, pic);
        expect_refused("percolate " + d.string() + " --out " + perc.string(), needles, d, perc);
    }
    EXPECT_FALSE(fs::exists(d / "analysis.json"));
}
