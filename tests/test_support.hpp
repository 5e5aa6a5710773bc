// Helpers shared by the test suites that work with files and the `pourpack`
// program: read a file, a fresh scratch folder, run the CLI.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pourpack::testing {

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// An empty path TMP/pourpack-SUITE-PID/NAME (its parent exists, it does not).
inline std::filesystem::path scratch(const std::string& suite, const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() / ("pourpack-" + suite + "-" + std::to_string(getpid())) / name;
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

}  // namespace pourpack::testing
