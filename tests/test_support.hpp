// Helpers shared by the test suites that work with files and the `pourpack`
// program: read and write files, temporary folders, run the CLI, expect an
// InputError, compare doubles bit for bit.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "pourpack/error.hpp"

namespace pourpack::testing {

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

namespace detail {
/// The scratch folders of this test process, removed when it exits with
/// every test passed (a failure keeps them to look at, as does
/// POURPACK_KEEP_SCRATCH=1). Constructed after GoogleTest's UnitTest, so
/// destroyed before it.
struct ScratchRoots {
    std::vector<std::filesystem::path> roots;
    ~ScratchRoots() {
        if (std::getenv("POURPACK_KEEP_SCRATCH") != nullptr || !::testing::UnitTest::GetInstance()->Passed()) return;
        for (const auto& r : roots) {
            std::error_code ec;
            std::filesystem::remove_all(r, ec);
        }
    }
};
inline ScratchRoots& scratch_roots() {
    static ScratchRoots roots;
    return roots;
}
}  // namespace detail

/// An empty path TMP/pourpack-SUITE-PID/NAME (its parent exists, it does not).
inline std::filesystem::path scratch(const std::string& suite, const std::string& name) {
    const auto root = std::filesystem::temp_directory_path() / ("pourpack-" + suite + "-" + std::to_string(getpid()));
    auto& roots = detail::scratch_roots().roots;
    if (std::find(roots.begin(), roots.end(), root) == roots.end()) roots.push_back(root);
    const auto d = root / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d.parent_path());
    return d;
}

struct CliResult {
    int status;  ///< exit status, -1 if it did not exit normally
    std::string err;
    std::string out;
};

/// Runs `pourpack ARGS` with no standard input, capturing both outputs.
inline CliResult run_cli(const std::string& suite, const std::string& args) {
    const auto io = scratch(suite, "_io");
    std::filesystem::create_directories(io);
    const std::string cmd = std::string(POURPACK_CLI) + " " + args + " >" + (io / "out").string() + " 2>" +
                            (io / "err").string() + " </dev/null";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(io / "err"), slurp(io / "out")};
}

/// A small packing (200 x 150, R uniform on 3..7, seed 2) written by
/// `pourpack generate` into the suite's scratch folder "packing".
inline std::filesystem::path generate_small_packing(const std::string& suite) {
    const auto dir = scratch(suite, "packing");
    const CliResult r =
        run_cli(suite, "generate --width 200 --height 150 --radius 3:7 --seed 2 --quiet --out " + dir.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return dir;
}

/// A command line that must fail: its extra arguments, and a word the one-line
/// error must contain (the bad value, or the option).
struct BadCliCase {
    std::string args;
    std::string needle;
};

/// Runs `pourpack HEAD CASE.args TAIL` for every case: each must exit with
/// status 2, with one line on stderr that names its needle, and leave `out`
/// unwritten.
inline void expect_bad_cli_cases(const std::string& suite, const std::string& head, const std::string& tail,
                                 std::initializer_list<BadCliCase> cases, const std::filesystem::path& out) {
    for (const BadCliCase& c : cases) {
        const CliResult r = run_cli(suite, head + " " + c.args + " " + tail);
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
    }
}

inline void spit(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
}

/// A folder of its own for the running test, removed at the end.
class TempDir {
public:
    explicit TempDir(const std::string& suite) {
        static int counter = 0;
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "pourpack_test_" + suite + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
        if (info != nullptr) name += std::string("_") + info->name();
        std::replace(name.begin(), name.end(), '/', '_');
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }

    /// Names of everything in the folder, sorted.
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path path_;
};

/// Runs `f`, expects an InputError with a one-line message that contains
/// every `needle`.
inline void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& needles) {
    try {
        f();
        ADD_FAILURE() << "no InputError thrown" << (needles.empty() ? "" : "; expected a message with '" + needles.front() + "'");
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
        for (const auto& needle : needles)
            EXPECT_NE(what.find(needle), std::string::npos) << "message '" << what << "' lacks '" << needle << "'";
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
    }
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    return true;
}

}  // namespace pourpack::testing
