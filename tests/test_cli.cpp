// The `pourpack` program as a user runs it: files, exit codes, messages,
// reproducibility, and nothing left behind on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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
    EXPECT_NE(md.find("| monodisperse R = 7"), std::string::npos);
    EXPECT_NE(md.find("| 1358 |"), std::string::npos);
    for (const char* c : {"mono", "poly", "bidisperse"}) EXPECT_TRUE(fs::exists(p / c / "ensemble.json")) << c;
}

TEST(Cli, ARunTooBigForMemoryIsRefusedUpFront) {
    const fs::path d = scratch("huge");
    const Result r = run("generate --width 1e6 --radius 1 --count 2000000000 --out " + d.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("too big for memory"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2000000000"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d));
}
