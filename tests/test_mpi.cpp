// MPI ranks: `mpirun -n K pourpack ensemble --mpi` (and sweep --mpi) write
// runs.csv and ensemble.json byte-identical to one process; every rank logs
// its share (--verbose) and together they did every run once; a failing rank
// fails the job with a clear message and no files. Built with MPI only
// (POURPACK_MPIEXEC); otherwise --mpi must be a one-line error, exit 2.
#include <gtest/gtest.h>

#include <filesystem>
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

std::string files(const fs::path& dir) { return slurp(dir / "runs.csv") + "\n--\n" + slurp(dir / "ensemble.json"); }

#ifdef POURPACK_MPIEXEC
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

// The tasks each rank logged: "rank R of K on HOST: tasks A..B (N)".
std::set<int> logged_tasks(const std::string& err, int ranks) {
    std::set<int> tasks, seen_ranks;
    const std::regex line(R"(rank (\d+) of (\d+) on \S+: tasks (\d+)\.\.(\d+) \((\d+)\))");
    for (std::sregex_iterator it(err.begin(), err.end(), line), end; it != end; ++it) {
        EXPECT_EQ(std::stoi((*it)[2]), ranks);
        seen_ranks.insert(std::stoi((*it)[1]));
        for (int t = std::stoi((*it)[3]); t <= std::stoi((*it)[4]); ++t) EXPECT_TRUE(tasks.insert(t).second) << t;
    }
    EXPECT_EQ(static_cast<int>(seen_ranks.size()), ranks) << err;
    return tasks;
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
        const std::set<int> tasks = logged_tasks(m.err, n);
        EXPECT_EQ(static_cast<int>(tasks.size()), runs) << m.err;
        EXPECT_EQ(*tasks.begin(), 1);
        EXPECT_EQ(*tasks.rbegin(), runs);
    }
}
#endif

}  // namespace

#ifdef POURPACK_MPIEXEC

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
    EXPECT_EQ(logged_tasks(m.err, 2).size(), 20u);  // 4 points x 5 runs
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
