// Byte identity of the packing files: every command of
// tests/data/packing-checksums.txt, run with the freshly built `pourpack`,
// writes particles.*, contacts.* and connectivity.txt whose SHA-256 sums are
// those recorded there (from the program before the issue 10 rework). One
// test per command; sha256sum (coreutils) computes the sums.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

const char* const kDataFile = POURPACK_SOURCE_DIR "/tests/data/packing-checksums.txt";

struct PackingRun {
    std::string name;
    std::string args;
    std::map<std::string, std::string> sums;  ///< file name -> sha256 hex
};

/// The file's runs in order; a run named "unreadable" (which fails) when the
/// file cannot be read or has a line it does not understand.
std::vector<PackingRun> load_runs() {
    std::ifstream in(kDataFile);
    std::vector<PackingRun> runs;
    std::string line;
    std::size_t number = 0;
    while (in && std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string first;
        ls >> first;
        if (first == "run") {
            PackingRun r;
            ls >> r.name;
            std::getline(ls, r.args);
            runs.push_back(r);
            continue;
        }
        std::string path;
        ls >> path;
        const std::size_t slash = path.find('/');
        if (runs.empty() || first.size() != 64 || slash == std::string::npos ||
            path.substr(0, slash) != runs.back().name) {
            return {{"unreadable", "line " + std::to_string(number) + ": " + line, {}}};
        }
        runs.back().sums[path.substr(slash + 1)] = first;
    }
    if (runs.empty()) return {{"unreadable", std::string("no runs in ") + kDataFile, {}}};
    return runs;
}

/// sha256sum's hex digest of every packing file in `dir`, by file name.
std::map<std::string, std::string> packing_file_sums(const fs::path& dir) {
    std::map<std::string, std::string> sums;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("particles.", 0) != 0 && name.rfind("contacts.", 0) != 0 && name != "connectivity.txt")
            continue;
        const std::string cmd = "sha256sum '" + e.path().string() + "'";
        FILE* pipe = ::popen(cmd.c_str(), "r");
        if (pipe == nullptr) {
            ADD_FAILURE() << "cannot run " << cmd;
            continue;
        }
        std::array<char, 65> hex{};
        const std::size_t got = std::fread(hex.data(), 1, 64, pipe);
        const int status = ::pclose(pipe);
        EXPECT_EQ(got, 64u) << cmd;
        EXPECT_EQ(status, 0) << cmd;
        sums[name] = std::string(hex.data(), got);
    }
    return sums;
}

// Test names and messages show the run's name, not its bytes.
void PrintTo(const PackingRun& run, std::ostream* os) { *os << run.name; }

class PackingChecksums : public ::testing::TestWithParam<PackingRun> {};

TEST_P(PackingChecksums, FilesAreByteIdenticalToTheRecordedOnes) {
    const PackingRun& run = GetParam();
    ASSERT_NE(run.name, "unreadable") << kDataFile << ": " << run.args;
    ASSERT_FALSE(run.sums.empty()) << run.name << " has no recorded sums";
    const fs::path dir = pourpack::testing::scratch("checksums", run.name);
    const auto r = pourpack::testing::run_cli("checksums", run.args + " --out " + dir.string());
    ASSERT_EQ(r.status, 0) << run.args << ": " << r.err;
    // Same files (none missing, none new), each with the recorded bytes.
    EXPECT_EQ(packing_file_sums(dir), run.sums) << "pourpack" << run.args;
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Runs, PackingChecksums, ::testing::ValuesIn(load_runs()),
                         [](const ::testing::TestParamInfo<PackingRun>& info) { return info.param.name; });

}  // namespace
