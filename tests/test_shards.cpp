// Shards of an ensemble (job arrays): `ensemble --shard I/K` and `merge` give
// runs.csv and ensemble.json byte-identical to one process, for 2D and 3D and
// any K (more shards than runs included); a resumed shard redoes nothing; a
// missing, repeated or foreign shard and a bad I/K are one-line errors, exit
// 2, no output. The shard files' readers are strict.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "pourpack/shards.hpp"
#include "test_support.hpp"

using namespace pourpack;
using pourpack::testing::CliResult;
using pourpack::testing::slurp;
using pourpack::testing::TempDir;
namespace fs = std::filesystem;

namespace {

CliResult cli(const std::string& args) { return pourpack::testing::run_cli("shards", args); }

const std::string k2D = "--width 60 --height 60 --radius 2:4 --seed 7 --runs 5 --quiet";
const std::string k3D = "--dim 3 --width 16 --height 16 --radius 2:3 --seed 3 --runs 4 --quiet";

// `text` with its first `from` replaced by `to` (which must be there).
std::string with(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string files(const fs::path& dir) { return slurp(dir / "runs.csv") + "\n--\n" + slurp(dir / "ensemble.json"); }

// The one-process ensemble, then K shards merged: the same bytes.
void expect_shards_merge_identically(const TempDir& tmp, const std::string& options, std::size_t k) {
    const fs::path one = tmp.path() / "one";
    if (!fs::exists(one / "ensemble.json")) {
        const CliResult r = cli("ensemble " + options + " --out " + one.string());
        ASSERT_EQ(r.status, 0) << r.err;
    }
    std::string dirs;
    for (std::size_t i = 1; i <= k; ++i) {
        const fs::path d = tmp.path() / ("k" + std::to_string(k) + "-" + std::to_string(i));
        const CliResult r = cli("ensemble " + options + " --shard " + std::to_string(i) + "/" + std::to_string(k) +
                                " --threads 2 --out " + d.string());
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_TRUE(fs::exists(d / "shard.json"));
        EXPECT_FALSE(fs::exists(d / "ensemble.json"));  // a shard is no ensemble folder
        dirs += " " + d.string();
    }
    const fs::path merged = tmp.path() / ("merged-" + std::to_string(k));
    const CliResult r = cli("merge" + dirs + " --quiet --out " + merged.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files(merged), files(one)) << "K = " << k;
}

}  // namespace

TEST(Shards, ParseShardAcceptsIOfKAndNamesBadText) {
    const Shard s = parse_shard("2/3");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 3u);
    EXPECT_EQ(shard_text(s), "2/3");
    for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "1", "/3", "1/", "1/3/4", "-1/3", " 1/3", "1/3 "})
        pourpack::testing::expect_input_error([&] { parse_shard(bad); }, {"--shard", std::string("'") + bad + "'"});
}

TEST(Shards, BlocksCoverEveryTaskOnceInOrder) {
    for (std::size_t n : {0u, 1u, 5u, 12u, 101u})
        for (std::size_t k : {1u, 2u, 3u, 7u, 200u}) {
            std::vector<std::size_t> all;
            std::size_t largest = 0, smallest = n;
            for (std::size_t i = 1; i <= k; ++i) {
                const auto block = shard_tasks(n, {i, k});
                for (std::size_t j = 1; j < block.size(); ++j) EXPECT_EQ(block[j], block[j - 1] + 1);
                all.insert(all.end(), block.begin(), block.end());
                largest = std::max(largest, block.size());
                smallest = std::min(smallest, block.size());
            }
            ASSERT_EQ(all.size(), n) << n << " tasks, K = " << k;
            for (std::size_t t = 0; t < n; ++t) EXPECT_EQ(all[t], t);
            EXPECT_LE(largest - smallest, 1u);  // balanced
        }
}

TEST(Shards, RunRecordsRoundTripBitForBit) {
    RunRecord r{};
    r.run = 41;
    r.seed = 18446744073709551615ull;
    r.attempts = 12345;
    r.analysis.n = 977;
    r.analysis.packing_fraction = 0.1 + 0.2;  // not a short decimal
    r.analysis.packing_fraction_interior = std::nextafter(0.8, 1.0);
    r.analysis.packing_fraction_union = std::numeric_limits<double>::quiet_NaN();
    r.analysis.coordination.count = 300;
    r.analysis.coordination.mean = 4.0 / 3.0;
    r.analysis.coordination.min = 2;
    r.analysis.coordination.max = 6;
    r.analysis.coordination.histogram = {{2, 5}, {3, 100}, {6, 1}};
    r.analysis.profiles = {{0.0, 3.5, 0.7071067811865476, 10, 3.25},
                           {3.5, 7.0, std::numeric_limits<double>::infinity(), 0, 0.0}};
    const std::string line = run_record_line(r);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const RunRecord b = parse_run_record(line, "f", 1);
    EXPECT_EQ(b.run, r.run);
    EXPECT_EQ(b.seed, r.seed);
    EXPECT_EQ(b.attempts, r.attempts);
    EXPECT_EQ(b.analysis.n, r.analysis.n);
    EXPECT_EQ(b.analysis.packing_fraction, r.analysis.packing_fraction);
    EXPECT_EQ(b.analysis.packing_fraction_interior, r.analysis.packing_fraction_interior);
    EXPECT_TRUE(std::isnan(b.analysis.packing_fraction_union));
    EXPECT_EQ(b.analysis.coordination.mean, r.analysis.coordination.mean);
    EXPECT_EQ(b.analysis.coordination.histogram, r.analysis.coordination.histogram);
    ASSERT_EQ(b.analysis.profiles.size(), 2u);
    EXPECT_EQ(b.analysis.profiles[0].packing_fraction, r.analysis.profiles[0].packing_fraction);
    EXPECT_EQ(b.analysis.profiles[1].packing_fraction, r.analysis.profiles[1].packing_fraction);
    EXPECT_EQ(b.analysis.profiles[0].count, 10u);
    EXPECT_EQ(run_record_line(b), line);
}

TEST(Shards, RecordReaderIsStrict) {
    RunRecord r{};
    r.analysis.coordination.histogram = {{3, 4}};
    r.analysis.profiles = {{0.0, 1.0, 0.5, 2, 3.0}};
    const std::string good = run_record_line(r);
    const auto replaced = [&](const std::string& from, const std::string& to) { return with(good, from, to); };
    const std::vector<std::pair<std::string, std::string>> bad{
        {"", "malformed"},
        {good.substr(0, good.size() - 1), "malformed"},
        {"[1,2]", "not a JSON object"},
        {replaced("\"n\":0", "\"n\":-1"), "\"n\""},
        {replaced("\"n\":0", "\"m\":0"), "missing \"n\""},
        {replaced("\"run\":0", "\"run\":0,\"extra\":1"), "unexpected key \"extra\""},
        {replaced("\"seed\":0", "\"seed\":\"0\""), "\"seed\""},
        {replaced("[[3,4]]", "[[3,4],[3,5]]"), "repeats f = 3"},
        {replaced("[[3,4]]", "[[3]]"), "histogram"},
        {replaced("\"packing_fraction\":0.0", "\"packing_fraction\":\"x\""), "\"packing_fraction\""},
        {replaced("[[0.0,1.0,0.5,2,3.0]]", "[[0.0,1.0,0.5,3.0]]"), "profiles"},
        {replaced("\"min\":0", "\"min\":4294967296"), "\"min\""},
    };
    for (const auto& [text, needle] : bad)
        pourpack::testing::expect_input_error([&] { parse_run_record(text, "DIR/records/task-000001.json", 1); },
                                              {"DIR/records/task-000001.json:1", needle});
}

TEST(Shards, ManifestRoundTripsAndItsReaderIsStrict) {
    const TempDir tmp("shards");
    ShardManifest m;
    m.study = "ensemble";
    m.key = R"({"generate":{"x":1},"runs":5})";
    m.shard = {2, 3};
    m.tasks = 5;
    m.indices = shard_tasks(5, m.shard);
    m.version = "0.1.0";
    const std::string text = shard_manifest_json(m);
    pourpack::testing::spit(tmp.file("shard.json"), text);
    const ShardManifest b = read_shard_manifest(tmp.file("shard.json"));
    EXPECT_EQ(b.key, m.key);
    EXPECT_EQ(b.indices, m.indices);
    EXPECT_EQ(b.shard.index, 2u);
    const std::vector<std::pair<std::string, std::string>> bad{
        {"{", "malformed JSON"},
        {with(text, "\"shard\": 2", "\"shard\": 4"), "shard 4/3"},
        {with(text, "\"shard\": 2", "\"shard\": 0"), "shard 0/3"},
        {with(text, "\"shards\": 3", "\"shards\": -3"), "\"shards\""},
        {with(text, "\"study\": \"ensemble\"", "\"study\": \"tap\""), "\"study\""},
        {with(text, "\"format\": \"pourpack-shard\"", "\"format\": \"x\""), "\"format\""},
        {with(text, "\"tasks\": 5", "\"tasks\": 6"), "\"shard_tasks\""},
        {with(text, "\"tasks\": 5", "\"tasks\": 5, \"more\": 1"), "unexpected key \"more\""},
        {with(text, "\"key\": {", "\"kex\": {"), "missing \"key\""},
    };
    for (const auto& [t, needle] : bad) {
        pourpack::testing::spit(tmp.file("shard.json"), t);
        pourpack::testing::expect_input_error([&] { read_shard_manifest(tmp.file("shard.json")); },
                                              {tmp.file("shard.json") + ":", needle});
    }
    // The line named is the line of the bad key.
    pourpack::testing::spit(tmp.file("shard.json"), with(text, "\"shard\": 2", "\"shard\": 4"));
    pourpack::testing::expect_input_error([&] { read_shard_manifest(tmp.file("shard.json")); },
                                          {tmp.file("shard.json") + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("\"shard\":")), '\n'))});
}

TEST(Shards, MergedShardsAreByteIdenticalToOneProcess2D) {
    const TempDir tmp("shards");
    for (std::size_t k : {1u, 2u, 3u, 7u}) expect_shards_merge_identically(tmp, k2D, k);
}

TEST(Shards, MergedShardsAreByteIdenticalToOneProcess3D) {
    const TempDir tmp("shards");
    for (std::size_t k : {1u, 3u, 6u}) expect_shards_merge_identically(tmp, k3D, k);
}

TEST(Shards, AResumedShardRunsOnlyTheRunsItLacks) {
    const TempDir tmp("shards");
    const fs::path one = tmp.path() / "one", s1 = tmp.path() / "s1", s2 = tmp.path() / "s2";
    ASSERT_EQ(cli("ensemble " + k2D + " --out " + one.string()).status, 0);
    // Shard 1/2 holds runs 1..2; run 2 fails (as a killed job would stop).
    const std::string cmd = "ensemble " + k2D + " --shard 1/2 --out " + s1.string();
    {
        const std::string env = "POURPACK_FAIL_TASK=2 ";
        const std::string c = env + POURPACK_CLI + " " + cmd + " >/dev/null 2>&1";
        const int raw = std::system(c.c_str());
        ASSERT_TRUE(WIFEXITED(raw));
        EXPECT_EQ(WEXITSTATUS(raw), 1);
    }
    EXPECT_TRUE(fs::exists(s1 / "shard.json"));
    EXPECT_TRUE(fs::exists(shard_record_path(s1.string(), 0)));
    EXPECT_FALSE(fs::exists(shard_record_path(s1.string(), 1)));
    ASSERT_EQ(cli("ensemble " + k2D + " --shard 2/2 --out " + s2.string()).status, 0);
    // Merging the incomplete shard names it.
    CliResult r = cli("merge " + s1.string() + " " + s2.string() + " --out " + (tmp.path() / "m").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("incomplete shard 1/2"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp.path() / "m"));
    // The rerun keeps run 1's record (its bytes and time stamp) and adds run 2.
    const auto stamp = fs::last_write_time(shard_record_path(s1.string(), 0));
    r = cli(cmd + " --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("1 done before, 1 run now"), std::string::npos) << r.err;
    EXPECT_EQ(fs::last_write_time(shard_record_path(s1.string(), 0)), stamp);
    // A complete shard rerun does nothing.
    r = cli(cmd + " --verbose");
    EXPECT_NE(r.err.find("2 done before, 0 run now"), std::string::npos) << r.err;
    r = cli("merge " + s1.string() + " " + s2.string() + " --quiet --out " + (tmp.path() / "m").string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files(tmp.path() / "m"), files(one));
}

TEST(Shards, BadShardsAreOneLineErrorsWithNoOutput) {
    const TempDir tmp("shards");
    const fs::path a = tmp.path() / "a", b = tmp.path() / "b", c = tmp.path() / "c", x = tmp.path() / "x",
                   out = tmp.path() / "out";
    ASSERT_EQ(cli("ensemble " + k2D + " --shard 1/3 --out " + a.string()).status, 0);
    ASSERT_EQ(cli("ensemble " + k2D + " --shard 2/3 --out " + b.string()).status, 0);
    ASSERT_EQ(cli("ensemble " + k2D + " --shard 3/3 --out " + c.string()).status, 0);
    ASSERT_EQ(cli("ensemble --width 60 --height 60 --radius 2:5 --seed 7 --runs 5 --quiet --shard 3/3 --out " +
                  x.string()).status, 0);
    const fs::path y = tmp.path() / "y";
    ASSERT_EQ(cli("ensemble " + k2D + " --shard 2/2 --out " + y.string()).status, 0);
    pourpack::testing::expect_bad_cli_cases(
        "shards", "merge", "--out " + out.string(),
        {{a.string() + " " + b.string(), "missing shard 3/3"},
         {a.string() + " " + b.string() + " " + b.string(), "repeated shard 2/3"},
         {a.string() + " " + b.string() + " " + x.string(), "mixed parameters"},
         {a.string() + " " + b.string() + " " + x.string(), "'radius'"},
         {a.string() + " " + y.string(), "mixed shard counts"},
         {a.string() + " " + (tmp.path() / "nothing").string(), "not a shard folder"}},
        out);
    const fs::path n = tmp.path() / "new";
    pourpack::testing::expect_bad_cli_cases(
        "shards", "ensemble " + k2D, "--out " + n.string(),
        {{"--shard 0/3", "'0/3'"}, {"--shard 4/3", "'4/3'"}, {"--shard 1/0", "'1/0'"}, {"--shard a/b", "'a/b'"},
         {"--shard 1/2 --mpi", "not both"}},
        n);
    // A shard folder reused for another ensemble or another shard is refused.
    CliResult r = cli("ensemble --width 60 --height 60 --radius 2:5 --seed 7 --runs 5 --quiet --shard 1/3 --out " +
                      a.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("another ensemble"), std::string::npos) << r.err;
    r = cli("ensemble " + k2D + " --shard 2/3 --out " + a.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("holds shard 1/3"), std::string::npos) << r.err;
}
