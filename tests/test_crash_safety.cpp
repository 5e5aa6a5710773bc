// Crash safety, shown on the real `pourpack` program: a large `generate` and
// an `ensemble` killed with SIGKILL at seeded random moments must leave every
// result file either absent or complete (the same bytes as an uninterrupted
// run's), temporary files only under hidden names that no reader opens, and a
// folder whose completion mark (summary.json, ensemble.json) is either absent
// or stands for one complete run. A folder without summary.json is an
// incomplete run for every command (exit 2, saying so); a rerun into the same
// folder removes the stale temporary files and completes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;
using pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::spit;

namespace {

constexpr const char* kSuite = "crash";

fs::path scratch(const std::string& name) { return pourpack::testing::scratch(kSuite, name); }
CliResult run(const std::string& args) { return pourpack::testing::run_cli(kSuite, args); }

std::vector<std::string> split(const std::string& args) {
    std::vector<std::string> out;
    std::istringstream in(args);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

/// Starts `pourpack ARGS` (no input, outputs discarded); returns its pid.
pid_t spawn(const std::string& args) {
    std::vector<std::string> words = split(args);
    words.insert(words.begin(), POURPACK_CLI);
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::FILE* null = std::fopen("/dev/null", "r+");
        if (null != nullptr) {
            ::dup2(::fileno(null), 0);
            ::dup2(::fileno(null), 1);
            ::dup2(::fileno(null), 2);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

int wait_for(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

/// Runs `pourpack ARGS` to the end; returns the wall time in seconds.
double run_to_end(const std::string& args) {
    const auto t0 = std::chrono::steady_clock::now();
    const int status = wait_for(spawn(args));
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args << ": status " << status;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Killed {
    bool interrupted;  ///< the run was still going when the signal came
    pid_t pid;
};

bool has_temporary_of(const fs::path& dir, pid_t pid) {
    const std::string tail = ".tmp." + std::to_string(pid);
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) return true;
    }
    return false;
}

/// Starts `pourpack ARGS` and kills it with SIGKILL after `seconds`; with a
/// `writing` folder, `seconds` after the run has started writing its first file
/// there (it has a temporary file), so the moment falls in the write phase
/// however fast the machine is.
Killed kill_after(const std::string& args, double seconds, const fs::path& writing = {}) {
    const pid_t pid = spawn(args);
    if (!writing.empty()) {
        int status = 0;
        while (!has_temporary_of(writing, pid)) {
            if (::waitpid(pid, &status, WNOHANG) == pid) return {false, pid};  // finished (or failed) first
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    ::kill(pid, SIGKILL);
    const int status = wait_for(pid);
    if (WIFEXITED(status)) {
        EXPECT_EQ(WEXITSTATUS(status), 0) << args;
    }
    return {WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL, pid};
}

bool same_bytes(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    std::vector<char> ba(1 << 20), bb(1 << 20);
    while (fa && fb) {
        fa.read(ba.data(), static_cast<std::streamsize>(ba.size()));
        fb.read(bb.data(), static_cast<std::streamsize>(bb.size()));
        if (fa.gcount() != fb.gcount() || !std::equal(ba.begin(), ba.begin() + fa.gcount(), bb.begin())) return false;
    }
    return fa.eof() && fb.eof();
}

/// summary.json without its timings (the only part that differs between two
/// runs of one command).
nlohmann::json summary_without_timings(const fs::path& file) {
    nlohmann::json j = nlohmann::json::parse(slurp(file));
    j.erase("timings");
    return j;
}

/// A result file compares equal to the reference run's: byte for byte, and
/// summary.json apart from its timings.
bool same_result(const fs::path& file, const fs::path& reference) {
    if (file.filename() == "summary.json") return summary_without_timings(file) == summary_without_timings(reference);
    return same_bytes(file, reference);
}

/// The hidden name io::detail::AtomicFile writes under: .NAME.tmp.PID.
/// (Parsed by hand: std::regex makes g++ 12 warn falsely under ASan.)
bool is_temporary(const std::string& name, std::string* target = nullptr) {
    const std::size_t at = name.rfind(".tmp.");
    if (name.empty() || name[0] != '.' || at == std::string::npos || at < 2) return false;
    const std::string pid = name.substr(at + 5);
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
        return false;
    if (target != nullptr) *target = name.substr(1, at - 1);
    return true;
}

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

const std::set<std::string> kPackingFiles = {"particles.csv", "contacts.mtx", "particles.npy",
                                             "contacts.npy",  "connectivity.txt", "trace.csv", "summary.json"};

// A large run: a million discs of R = 1 in an open box 2000 wide, both formats
// (about 150 MB of files), so that it takes long enough to be hit while writing.
// Under the sanitizers the program runs several times slower, so a fifth of
// the discs take as long: the same kills, in a third of the test's time.
#ifdef POURPACK_SANITIZED
constexpr std::size_t kBigCount = 200000;
#else
constexpr std::size_t kBigCount = 1000000;
#endif
std::string big_run(int seed, const fs::path& out) {
    return "generate --width 2000 --radius 1 --count " + std::to_string(kBigCount) +
           " --format both --quiet --seed " + std::to_string(seed) + " --out " + out.string();
}

/// Checks a packing folder after a kill, against the complete runs it may hold
/// (`references`: seed -> folder of that seed's uninterrupted run). Returns the
/// seed of the complete run found (0 if summary.json is absent).
int check_packing_folder(const fs::path& dir, const std::map<int, fs::path>& references, const std::string& when,
                         std::size_t* temporaries) {
    std::set<std::string> results;
    for (const std::string& name : listing(dir)) {
        std::string target;
        if (is_temporary(name, &target)) {
            // Hidden, and named after a result file: no reader opens it.
            EXPECT_TRUE(kPackingFiles.count(target)) << when << ": temporary of an unknown file " << name;
            ++*temporaries;
            continue;
        }
        EXPECT_TRUE(kPackingFiles.count(name)) << when << ": unexpected file " << name;
        results.insert(name);
    }
    int seed = 0;
    if (results.count("summary.json")) {
        // The mark of a complete run: every file it lists is there and is that
        // run's, and nothing else is.
        const nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"));
        seed = s["parameters"]["seed"].get<int>();
        const auto ref = references.find(seed);
        EXPECT_NE(ref, references.end()) << when << ": summary.json of seed " << seed;
        if (ref == references.end()) return seed;
        std::set<std::string> listed;
        for (const auto& f : s["files"]) listed.insert(f.get<std::string>());
        EXPECT_EQ(results, listed) << when;
        for (const std::string& name : results)
            EXPECT_TRUE(same_result(dir / name, ref->second / name)) << when << ": " << name << " is not seed " << seed
                                                                     << "'s";
    } else {
        // An incomplete run: every file present is complete, some run's whole file.
        for (const std::string& name : results) {
            bool whole = false;
            for (const auto& [s, ref] : references) whole = whole || same_result(dir / name, ref / name);
            EXPECT_TRUE(whole) << when << ": " << name << " is no complete run's file (half written?)";
        }
    }
    return seed;
}

}  // namespace

// generate killed at 20 seeded random moments, alternating two seeds in one
// folder so that each run also replaces a different earlier one (every fifth
// over a complete run of the other seed); then a rerun completes, removes the
// stale temporary files, and validates.
TEST(CrashSafety, GenerateKilledAtRandomMoments) {
    const fs::path ref7 = scratch("ref7"), ref8 = scratch("ref8"), work = scratch("work");
    const double wall = std::min(run_to_end(big_run(7, ref7)), run_to_end(big_run(8, work)));
    fs::copy(work, ref8, fs::copy_options::recursive);  // the folder starts as a complete run of seed 8
    const std::map<int, fs::path> references{{7, ref7}, {8, ref8}};
    const nlohmann::json s7 = nlohmann::json::parse(slurp(ref7 / "summary.json"));
    ASSERT_EQ(s7["n"].get<std::size_t>(), kBigCount);
    EXPECT_EQ(listing(ref7), (std::vector<std::string>{"contacts.mtx", "contacts.npy", "particles.csv",
                                                       "particles.npy", "summary.json"}));
    EXPECT_FALSE(same_bytes(ref7 / "particles.csv", ref8 / "particles.csv"));
    // Half the moments anywhere in the run, half while the files are written.
    const double write_s = s7["timings"]["write_s"].get<double>();

    std::mt19937_64 rng(20240610);
    std::size_t interrupted = 0, temporaries = 0, incomplete = 0, complete = 0, earlier = 0;
    std::vector<pid_t> killed;
    for (int k = 0; k < 20; ++k) {
        const int seed = k % 2 == 0 ? 7 : 8;
        if (k % 5 == 0 && k > 0) run_to_end(big_run(15 - seed, work));  // complete, the other seed
        const bool in_write = k >= 10;
        const double t = std::uniform_real_distribution<double>(0.0, in_write ? write_s : wall)(rng);
        const Killed r = in_write ? kill_after(big_run(seed, work), t, work) : kill_after(big_run(seed, work), t);
        if (r.interrupted) {
            ++interrupted;
            killed.push_back(r.pid);
        }
        const std::string when = "kill " + std::to_string(k) + " (seed " + std::to_string(seed) + ", " +
                                 std::to_string(t) + " s " + (in_write ? "into the writes" : "after the start") +
                                 "; a run takes " + std::to_string(wall) + " s)";
        if (!fs::exists(work)) {  // killed before it made the folder
            ++incomplete;
            continue;
        }
        const int found = check_packing_folder(work, references, when, &temporaries);
        (found == 0 ? incomplete : found == seed ? complete : earlier) += 1;
    }
    std::printf("[ crash    ] 20 kills: %zu interrupted a run; left %zu incomplete folders, %zu complete runs "
                "of the killed command, %zu complete earlier runs; %zu stale temporary files seen\n",
                interrupted, incomplete, complete, earlier, temporaries);
    // The kills in the write phase find the run going, unless it writes faster
    // than the reference run did.
    EXPECT_GE(interrupted, 8u);
    ASSERT_FALSE(HasFailure());

    // The rerun removes the temporary files of dead writers (a planted one
    // too), keeps a live writer's, and completes.
    ASSERT_FALSE(killed.empty());
    const std::string dead = ".particles.csv.tmp." + std::to_string(killed.front());
    const std::string live = ".contacts.mtx.tmp." + std::to_string(::getpid());
    spit(work / dead, "id,x,y,r\n1,2,");
    spit(work / live, "%%MatrixMarket");
    run_to_end(big_run(7, work));
    std::vector<std::string> expected = listing(ref7);
    expected.insert(expected.begin(), live);
    EXPECT_EQ(listing(work), expected);
    fs::remove(work / live);
    std::size_t left = 0;
    EXPECT_EQ(check_packing_folder(work, references, "rerun", &left), 7);
    EXPECT_EQ(left, 0u);
    const CliResult v = run("validate " + work.string());
    EXPECT_EQ(v.status, 0) << v.out << v.err;
    // About 350 MB: not left in the temporary folder.
    for (const fs::path& p : {ref7, ref8, work}) fs::remove_all(p);
}

// Writing into a folder that holds a complete run first removes its
// summary.json (so a kill can never leave an old mark over new files) and the
// files derived from the old packing; completing removes the old run's files
// that the new run does not write.
TEST(CrashSafety, RerunReplacesTheWholeRun) {
    const fs::path d = scratch("replace");
    ASSERT_EQ(run("generate --width 100 --height 60 --radius 2 --seed 1 --format both --trace 1 --quiet --out " +
                  d.string())
                  .status,
              0);
    ASSERT_EQ(run("analyze " + d.string() + " --json").status, 0);
    spit(d / "percolation.json", "{}");
    spit(d / "rdf.csv", "r,g\n");
    spit(d / "notes.txt", "mine");
    ASSERT_TRUE(fs::exists(d / "analysis.json"));
    ASSERT_TRUE(fs::exists(d / "trace.csv"));
    const CliResult r = run("generate --width 100 --height 60 --radius 2 --seed 2 --format csv --no-dense --quiet --out " +
                            d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(listing(d), (std::vector<std::string>{"contacts.mtx", "notes.txt", "particles.csv", "summary.json"}));
    EXPECT_EQ(nlohmann::json::parse(slurp(d / "summary.json"))["parameters"]["seed"].get<int>(), 2);
    EXPECT_EQ(run("validate " + d.string()).status, 0);
}

// The state a kill between the last data file and summary.json leaves: every
// command reports the folder as an incomplete run, exit 2, and writes nothing.
TEST(CrashSafety, FolderWithoutSummaryIsIncompleteForEveryCommand) {
    for (const char* format : {"csv", "npy"}) {
        const fs::path d = scratch(std::string("incomplete-") + format);
        const fs::path pictures = scratch(std::string("pictures-") + format);
        fs::create_directories(pictures);
        ASSERT_EQ(run("generate --width 200 --height 150 --radius 3:7 --seed 2 --quiet --format " + std::string(format) +
                      " --out " + d.string())
                      .status,
                  0);
        fs::remove(d / "summary.json");
        const std::vector<std::string> before = listing(d);
        const std::vector<std::string> commands = {
            "validate " + d.string(),
            "analyze " + d.string(),
            "analyze " + d.string() + " --json",
            "render " + d.string() + " --out " + (pictures / "p.png").string(),
            "render " + d.string() + " --contacts --out " + (pictures / "p.svg").string(),
            "plot " + d.string() + " --what coordination --out " + (pictures / "c.png").string(),
            "plot " + d.string() + " --what profile --out " + (pictures / "f.svg").string(),
            "percolate " + d.string(),
            "percolate " + d.string() + " --bond --runs 2",
        };
        for (const std::string& c : commands) {
            const CliResult r = run(c);
            EXPECT_EQ(r.status, 2) << c << ": " << r.err;
            EXPECT_NE(lower(r.err).find("incomplete"), std::string::npos) << c << ": " << r.err;
            EXPECT_NE(r.err.find("summary.json"), std::string::npos) << c << ": " << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": " << r.err;
            EXPECT_EQ(listing(d), before) << c;
            EXPECT_TRUE(fs::is_empty(pictures)) << c;
        }
        // A temporary file is never taken for the result it will become.
        for (const std::string& name : before) fs::rename(d / name, d / ("." + name + ".tmp.1"));
        for (const std::string& c : {"validate " + d.string(), "analyze " + d.string()}) {
            const CliResult r = run(c);
            EXPECT_EQ(r.status, 2) << c << ": " << r.err;
        }
    }
}

// ensemble killed at seeded random moments into one folder (with --keep),
// then rerun: runs.csv and ensemble.json are absent or the complete run's
// after every kill, and the rerun's are byte-identical to an uninterrupted
// run's.
TEST(CrashSafety, EnsembleKilledThenRerun) {
    const fs::path ref = scratch("ensemble-ref"), work = scratch("ensemble-work");
    const auto args = [](const fs::path& out) {
        return "ensemble --runs 6 --threads 2 --keep --width 400 --radius 1 --count 40000 --seed 3 --quiet --out " +
               out.string();
    };
    const double wall = run_to_end(args(ref));
    ASSERT_TRUE(fs::exists(ref / "ensemble.json"));
    std::vector<std::string> ref_names = listing(ref);
    std::mt19937_64 rng(7);
    std::size_t interrupted = 0, temporaries = 0;
    for (int k = 0; k < 8; ++k) {
        const double t = std::uniform_real_distribution<double>(0.0, wall)(rng);
        interrupted += kill_after(args(work), t).interrupted ? 1 : 0;
        const std::string when = "ensemble kill " + std::to_string(k) + " at " + std::to_string(t) + " s";
        if (!fs::exists(work)) continue;  // killed before it made the folder
        for (const std::string& name : listing(work)) {
            if (is_temporary(name)) {
                ++temporaries;
                continue;
            }
            ASSERT_TRUE(std::find(ref_names.begin(), ref_names.end(), name) != ref_names.end()) << when << ": " << name;
            if (fs::is_directory(work / name)) {
                // A kept run's folder: a packing folder of that run, or incomplete.
                std::map<int, fs::path> by_seed;
                by_seed[nlohmann::json::parse(slurp(ref / name / "summary.json"))["parameters"]["seed"].get<int>()] =
                    ref / name;
                check_packing_folder(work / name, by_seed, when + " " + name, &temporaries);
            } else {
                EXPECT_TRUE(same_bytes(work / name, ref / name)) << when << ": " << name;
            }
        }
    }
    std::printf("[ crash    ] 8 ensemble kills: %zu interrupted a run, %zu temporary files seen\n", interrupted,
                temporaries);
    EXPECT_GE(interrupted, 2u);  // moments below the reference run's wall time
    run_to_end(args(work));
    EXPECT_EQ(listing(work), ref_names);
    for (const char* f : {"runs.csv", "ensemble.json"}) EXPECT_TRUE(same_bytes(work / f, ref / f)) << f;
    for (const std::string& name : ref_names)
        if (fs::is_directory(ref / name)) {
            EXPECT_EQ(listing(work / name), listing(ref / name)) << name;
            for (const std::string& f : listing(ref / name))
                EXPECT_TRUE(same_result(work / name / f, ref / name / f)) << name << "/" << f;
        }
    if (!HasFailure())
        for (const fs::path& p : {ref, work}) fs::remove_all(p);
}
