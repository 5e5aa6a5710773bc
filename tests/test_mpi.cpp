// MPI ranks: `mpirun -n K pourpack ensemble --mpi` (and sweep, percolate
// --runs and paper with --mpi) write files byte-identical to one process
// (percolation.json but for its timings); every rank logs its share
// (--verbose) and together they did every run once; a failing rank fails the
// job with a clear message and no files. Built with MPI only
// (POURPACK_MPIEXEC); otherwise --mpi must be a one-line error, exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <initializer_list>
#include <regex>
#include <set>
#include <string>

#include "test_support.hpp"

using pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string k2D = "--width 60 --height 60 --radius 2:4 --seed 11 --runs 5 --quiet";
const std::string k3D = "--dim 3 --width 16 --height 16 --radius 2:3 --seed 3 --runs 4 --quiet";

#ifdef POURPACK_MPIEXEC
std::string files(const fs::path& dir) { return slurp(dir / "runs.csv") + "\n--\n" + slurp(dir / "ensemble.json"); }

// Runs `ENV mpirun -n N pourpack ARGS`, capturing both outputs.
CliResult mpirun(int ranks, const std::string& args, const std::string& env = "") {
    const auto io = pourpack::testing::scratch("mpi", "_io");
    fs::create_directories(io);
    const std::string cmd = env + " " + POURPACK_MPIEXEC + " --allow-run-as-root --oversubscribe -n " +
                            std::to_string(ranks) + " " + POURPACK_CLI + " " + args + " >" + (io / "out").string() +
                            " 2>" + (io / "err").string() + " </dev/null";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(io / "err"), slurp(io / "out")};
}

// What each rank logged with --verbose: "rank R of K on HOST: NOUN A..B (N)"
// (NOUN tasks, or runs for percolate, whose empty share is "no runs"): the
// 1-based items of every rank, each once, and every rank present.
std::set<int> logged_shares(const std::string& err, int ranks, const std::string& noun = "tasks") {
    std::set<int> items, seen_ranks;
    const std::regex line(R"(rank (\d+) of (\d+) on \S+: (?:)" + noun + R"( (\d+)\.\.(\d+) \(\d+\)|no )" + noun + ")");
    for (std::sregex_iterator it(err.begin(), err.end(), line), end; it != end; ++it) {
        EXPECT_EQ(std::stoi((*it)[2]), ranks);
        seen_ranks.insert(std::stoi((*it)[1]));
        if (!(*it)[3].matched) continue;
        for (int t = std::stoi((*it)[3]); t <= std::stoi((*it)[4]); ++t) EXPECT_TRUE(items.insert(t).second) << t;
    }
    EXPECT_EQ(static_cast<int>(seen_ranks.size()), ranks) << err;
    return items;
}

void expect_mpi_identical(const std::string& options, int runs, std::initializer_list<int> ranks) {
    const TempDir tmp("mpi");
    const fs::path one = tmp.path() / "one";
    const CliResult r = pourpack::testing::run_cli("mpi", "ensemble " + options + " --out " + one.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (int n : ranks) {
        const fs::path dir = tmp.path() / ("n" + std::to_string(n));
        const CliResult m = mpirun(n, "ensemble --mpi --verbose --threads 1 " + options + " --out " + dir.string());
        ASSERT_EQ(m.status, 0) << m.err;
        EXPECT_EQ(files(dir), files(one)) << n << " ranks";
        const std::set<int> tasks = logged_shares(m.err, n);
        EXPECT_EQ(static_cast<int>(tasks.size()), runs) << m.err;
        EXPECT_EQ(*tasks.begin(), 1);
        EXPECT_EQ(*tasks.rbegin(), runs);
    }
}

// Every file of a folder, by relative path; percolation.json without its timings.
std::string folder_bytes(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).string());
    std::string all;
    for (const std::string& n : names) {
        std::string text = slurp(dir / n);
        if (fs::path(n).filename() == "percolation.json") {
            auto j = nlohmann::json::parse(text);
            j.erase("timings");
            text = j.dump();
        }
        all += "== " + n + "\n" + text;
    }
    return all;
}

#endif

}  // namespace

#ifdef POURPACK_MPIEXEC

// percolate's sums over runs are exact (newman_ziff.hpp), so the ranks' and
// threads' split of the runs cannot show: 2D walls (thresholds, curves,
// cluster sizes, fractal dimension) and 3D periodic (wrapping, every direction).
TEST(Mpi, PercolateOverRanksIsTheOneProcessPercolation) {
    const TempDir tmp("mpi");
    const fs::path d2 = tmp.path() / "d2", d3 = tmp.path() / "d3";
    ASSERT_EQ(pourpack::testing::run_cli("mpi", "generate --width 120 --radius 2:4 --seed 5 --quiet --out " + d2.string()).status, 0);
    ASSERT_EQ(pourpack::testing::run_cli("mpi", "generate --dim 3 --width 10 --depth 10 --height 12 --radius 1 --periodic "
                                                "--seed 3 --quiet --out " + d3.string()).status, 0);
    struct Case {
        fs::path input;
        std::string options;
        int runs;
    };
    for (const Case& c : {Case{d2, "--runs 23 --direction both --top-zone 1", 23},
                          Case{d2, "--bond --runs 7 --top-zone 1", 7},
                          Case{d3, "--runs 11 --direction all --top-zone 1", 11}}) {
        const fs::path one = tmp.path() / "one";
        fs::remove_all(one);
        const CliResult r = pourpack::testing::run_cli(
            "mpi", "percolate " + c.input.string() + " " + c.options + " --json --out " + one.string());
        ASSERT_EQ(r.status, 0) << r.err;
        for (int n : {2, 3}) {
            const fs::path dir = tmp.path() / ("n" + std::to_string(n));
            fs::remove_all(dir);
            const CliResult m = mpirun(n, "percolate " + c.input.string() + " --mpi --verbose --threads 2 " + c.options +
                                              " --json --out " + dir.string());
            ASSERT_EQ(m.status, 0) << m.err;
            EXPECT_EQ(folder_bytes(dir), folder_bytes(one)) << c.options << ", " << n << " ranks";
            const std::set<int> runs = logged_shares(m.err, n, "runs");
            EXPECT_EQ(static_cast<int>(runs.size()), c.runs) << m.err;
            EXPECT_EQ(*runs.begin(), 1);
            EXPECT_EQ(*runs.rbegin(), c.runs);
        }
    }
    // More ranks than runs: a rank with none still takes part.
    const fs::path few = tmp.path() / "few", one = tmp.path() / "few1";
    ASSERT_EQ(pourpack::testing::run_cli("mpi", "percolate " + d2.string() + " --runs 2 --out " + one.string()).status, 0);
    const CliResult m = mpirun(3, "percolate " + d2.string() + " --runs 2 --mpi --verbose --out " + few.string());
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(folder_bytes(few), folder_bytes(one));
    EXPECT_NE(m.err.find("no runs"), std::string::npos) << m.err;
}

TEST(Mpi, AFailingRankFailsThePercolationOnceWithNoFiles) {
    const TempDir tmp("mpi");
    const fs::path in = tmp.path() / "in", out = tmp.path() / "out";
    ASSERT_EQ(pourpack::testing::run_cli("mpi", "generate --width 60 --radius 2:4 --quiet --out " + in.string()).status, 0);
    // Run 9 of 10 is rank 1's (runs 1..5 and 6..10).
    const CliResult m = mpirun(2, "percolate " + in.string() + " --mpi --runs 10 --out " + out.string(), "POURPACK_FAIL_TASK=9");
    EXPECT_NE(m.status, 0);
    const std::string what = "percolation: process 2 of 2 failed: run 9 failed";
    const std::size_t at = m.err.find(what);
    EXPECT_NE(at, std::string::npos) << m.err;
    EXPECT_EQ(m.err.find(what, at + 1), std::string::npos) << m.err;  // said once, by rank 0
    EXPECT_FALSE(fs::exists(out));
}

TEST(Mpi, PaperOverRanksIsTheOneProcessPaper) {
    const TempDir tmp("mpi");
    const fs::path one = tmp.path() / "one", two = tmp.path() / "two";
    ASSERT_EQ(pourpack::testing::run_cli("mpi", "paper --runs 3 --quiet --out " + one.string()).status, 0);
    const CliResult m = mpirun(2, "paper --runs 3 --quiet --mpi --verbose --out " + two.string());
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(folder_bytes(two), folder_bytes(one));
    // Each of the three cases: its 3 runs split over the 2 ranks (runs 1 and 2..3).
    const std::regex line(R"(rank ([01]) of 2 on \S+: tasks (\d+)\.\.(\d+) )");
    std::multiset<std::string> shares;
    for (std::sregex_iterator it(m.err.begin(), m.err.end(), line), end; it != end; ++it)
        shares.insert((*it)[1].str() + ":" + (*it)[2].str() + ".." + (*it)[3].str());
    EXPECT_EQ(shares, (std::multiset<std::string>{"0:1..1", "0:1..1", "0:1..1", "1:2..3", "1:2..3", "1:2..3"})) << m.err;
}

TEST(Mpi, RanksGiveTheBytesOfOneProcess2D) { expect_mpi_identical(k2D, 5, {2, 3}); }

TEST(Mpi, RanksGiveTheBytesOfOneProcess3D) { expect_mpi_identical(k3D, 4, {3}); }

TEST(Mpi, SweepOverRanksIsTheOneProcessSweep) {
    const TempDir tmp("mpi");
    const std::string sweep = "sweep " + k2D + " --param radius=2:4 --param radius=2:3 --param neck=0 --param neck=0.5";
    const fs::path one = tmp.path() / "one", two = tmp.path() / "two";
    ASSERT_EQ(pourpack::testing::run_cli("mpi", sweep + " --out " + one.string()).status, 0);
    const CliResult m = mpirun(2, sweep + " --mpi --verbose --out " + two.string());
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(slurp(two / "sweep.csv"), slurp(one / "sweep.csv"));
    EXPECT_EQ(logged_shares(m.err, 2).size(), 20u);  // 4 points x 5 runs
}

TEST(Mpi, AFailingRankFailsTheJobWithNoFiles) {
    const TempDir tmp("mpi");
    const fs::path dir = tmp.path() / "out";
    // Task 5 is rank 1's (of 2: runs 1..2 and 3..5).
    const CliResult m = mpirun(2, "ensemble --mpi " + k2D + " --out " + dir.string(), "POURPACK_FAIL_TASK=5");
    EXPECT_NE(m.status, 0);
    EXPECT_NE(m.err.find("MPI rank 1 of 2 failed: task 5 failed"), std::string::npos) << m.err;
    EXPECT_FALSE(fs::exists(dir / "runs.csv"));
    EXPECT_FALSE(fs::exists(dir / "ensemble.json"));
}

TEST(Mpi, BadOutputFailsEveryRankBeforeAnyRun) {
    const TempDir tmp("mpi");
    pourpack::testing::spit(tmp.file("file"), "x");
    const CliResult m = mpirun(2, "ensemble --mpi --verbose " + k2D + " --out " + tmp.file("file"));
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("not a folder"), std::string::npos) << m.err;
    EXPECT_EQ(m.err.find("rank 1 of 2"), std::string::npos) << m.err;  // no rank ran
    // A bad option value: reported once (by rank 0), exit 2, nothing written.
    const fs::path out = tmp.path() / "bad";
    const CliResult b = mpirun(2, "ensemble --mpi --verbose " + k2D + " --neck 9 --out " + out.string());
    EXPECT_EQ(b.status, 2);
    std::size_t lines = 0;
    for (std::size_t at = b.err.find("pourpack: "); at != std::string::npos; at = b.err.find("pourpack: ", at + 1)) ++lines;
    EXPECT_EQ(lines, 1u) << b.err;
    EXPECT_NE(b.err.find("neck"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(out));
}

#else

TEST(Mpi, WithoutMpiTheFlagIsAOneLineError) {
    const TempDir tmp("mpi");
    const fs::path dir = tmp.path() / "out";
    const CliResult r = pourpack::testing::run_cli("mpi", "ensemble --mpi " + k2D + " --out " + dir.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--mpi: this pourpack was built without MPI"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    EXPECT_FALSE(fs::exists(dir));
}

#endif

// Plain runs never start MPI: no mpirun, no MPI environment needed.
TEST(Mpi, PlainRunsDoNotNeedMpirun) {
    const TempDir tmp("mpi");
    const CliResult r = pourpack::testing::run_cli(
        "mpi", "ensemble " + k2D + " --out " + (tmp.path() / "plain").string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
}
