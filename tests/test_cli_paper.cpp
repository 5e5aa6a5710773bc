// `pourpack paper` as a user runs it: the report goes into the --out folder
// (or to --report FILE), from any working directory; every output path is
// checked before any work, and a bad one leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using Result = pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::spit;

const char* const kSuite = "cli-paper";

fs::path scratch(const std::string& name) { return pourpack::testing::scratch(kSuite, name); }

/// Runs `pourpack ARGS` in the working directory `cwd`, capturing both
/// outputs (as pourpack::testing::run_cli, which runs in the test's own).
Result run_in(const fs::path& cwd, const std::string& args) {
    const auto io = scratch("_io");
    fs::create_directories(io);
    const std::string cmd = "cd '" + cwd.string() + "' && " + std::string(POURPACK_CLI) + " " + args + " >" +
                            (io / "out").string() + " 2>" + (io / "err").string() + " </dev/null";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(io / "err"), slurp(io / "out")};
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

void expect_case_folders(const fs::path& out) {
    for (const char* c : {"mono", "poly", "bidisperse"}) {
        EXPECT_TRUE(fs::exists(out / c / "runs.csv")) << c;
        EXPECT_TRUE(fs::exists(out / c / "ensemble.json")) << c;
    }
}

void expect_report(const fs::path& report) {
    ASSERT_TRUE(fs::exists(report)) << report;
    const std::string md = slurp(report);
    EXPECT_NE(md.find("# The paper's results, reproduced"), std::string::npos);
    EXPECT_NE(md.find("| monodisperse R = 7"), std::string::npos);
    EXPECT_NE(md.find("--runs 2 "), std::string::npos);
}

}  // namespace

// The bug: run in a fresh folder outside the repository, `paper` wrote its
// runs and then failed on docs/paper-reproduction.md. Now the report is in
// the --out folder (default `paper`), relative to where it runs.
TEST(CliPaper, InAFreshFolderTheReportGoesIntoTheOutFolder) {
    const fs::path cwd = scratch("fresh");
    fs::create_directories(cwd);
    const Result r = run_in(cwd, "paper --runs 2 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    expect_report(cwd / "paper" / "paper-reproduction.md");
    expect_case_folders(cwd / "paper");
    EXPECT_FALSE(fs::exists(cwd / "docs"));
    // The report says where its runs are: beside it.
    EXPECT_NE(slurp(cwd / "paper" / "paper-reproduction.md").find("next to this report"), std::string::npos);

    // An explicit --out elsewhere: everything goes there, nothing in cwd.
    const fs::path other = scratch("fresh-other");
    const Result o = run_in(cwd, "paper --runs 2 --quiet --out " + other.string());
    ASSERT_EQ(o.status, 0) << o.err;
    expect_report(other / "paper-reproduction.md");
    expect_case_folders(other);
}

// The other half of the bug: run inside the clone with --out elsewhere, it
// rewrote the tracked docs page. Now the docs page is touched only when asked.
TEST(CliPaper, InsideTheRepositoryTheDocsPageIsLeftAlone) {
    const fs::path page = fs::path(POURPACK_SOURCE_DIR) / "docs" / "paper-reproduction.md";
    ASSERT_TRUE(fs::exists(page));
    const std::string before = slurp(page);
    const auto stamp = fs::last_write_time(page);
    const fs::path out = scratch("inside");
    const Result r = run_in(POURPACK_SOURCE_DIR, "paper --runs 2 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    expect_report(out / "paper-reproduction.md");
    expect_case_folders(out);
    EXPECT_EQ(slurp(page), before);
    EXPECT_EQ(fs::last_write_time(page), stamp);
}

TEST(CliPaper, AnExplicitReportGoesWhereItIsToldAndSaysWhereTheRunsAre) {
    const fs::path out = scratch("report-out"), elsewhere = scratch("report-elsewhere");
    const fs::path report = elsewhere / "sub" / "table.md";  // missing parents are created
    const Result r = run_in(fs::temp_directory_path(),
                            "paper --runs 2 --quiet --out " + out.string() + " --report " + report.string());
    ASSERT_EQ(r.status, 0) << r.err;
    expect_report(report);
    expect_case_folders(out);
    EXPECT_FALSE(fs::exists(out / "paper-reproduction.md"));
    const std::string md = slurp(report);
    EXPECT_NE(md.find("`DIR/<case>/`"), std::string::npos);
    EXPECT_EQ(md.find(out.string()), std::string::npos) << "the report names a temporary folder";
}

// Every output path is checked before any work: exit 2, one line naming the
// path, nothing written (and a bad report path does not leave the runs).
TEST(CliPaper, EveryOutputPathIsCheckedBeforeAnyWork) {
    const fs::path base = scratch("bad");
    fs::create_directories(base);
    const fs::path out = base / "out";

    // The report's folder cannot be created: its parent is a file.
    spit(base / "file", "x");
    {
        const fs::path report = base / "file" / "r.md";
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + out.string() + " --report " + report.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find("--report"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find((base / "file").string()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << "the runs were written before the report path was checked";
    }
    // The report is a folder.
    {
        fs::create_directories(base / "a-folder.md");
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + out.string() + " --report " +
                                          (base / "a-folder.md").string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find((base / "a-folder.md").string()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out));
        EXPECT_TRUE(fs::is_empty(base / "a-folder.md"));
    }
    // The default report inside --out is a folder.
    {
        const fs::path pre = base / "pre";
        fs::create_directories(pre / "paper-reproduction.md");
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + pre.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find("paper-reproduction.md"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(pre / "mono"));
    }
    // --out is a file, or lies under one.
    for (const fs::path& bad : {base / "file", base / "file" / "sub"}) {
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + bad.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
        EXPECT_EQ(slurp(base / "file"), "x");
    }
    // A case folder's place is taken by a file.
    {
        const fs::path taken = base / "taken";
        fs::create_directories(taken);
        spit(taken / "poly", "x");
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + taken.string());
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find((taken / "poly").string()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(taken / "mono"));
        EXPECT_FALSE(fs::exists(taken / "paper-reproduction.md"));
    }
    // A report folder without write permission (skipped as root, who may
    // write anywhere).
    if (::geteuid() != 0) {
        const fs::path locked = base / "locked";
        fs::create_directories(locked);
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
        const Result r = run_in(base, "paper --runs 2 --quiet --out " + out.string() + " --report " +
                                          (locked / "r.md").string());
        fs::permissions(locked, fs::perms::owner_all);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find(locked.string()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
    EXPECT_FALSE(fs::exists(out));
}
