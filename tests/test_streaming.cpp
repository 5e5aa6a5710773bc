// Streaming pours (issue 15, docs/algorithm.md "Streaming"): `generate`
// forgets the particles no later one can reach, and its files are those of
// the same run kept whole in memory (--no-stream), byte for byte; summary.json
// is equal but for its timings and the streaming record. The runs are long
// enough that most particles are forgotten, and `validate` accepts them.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "memory/sliding_vector.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("streaming", name); }
pourpack::testing::CliResult run(const std::string& args) { return pourpack::testing::run_cli("streaming", args); }

struct StreamCase {
    const char* name;
    std::string args;  // generate's, without --out
    std::vector<std::string> files;
};

void expect_streamed_equals_whole(const StreamCase& c) {
    SCOPED_TRACE(c.name);
    const fs::path streamed = scratch(std::string(c.name) + "-streamed"), whole = scratch(std::string(c.name) + "-whole");
    const auto a = run("generate " + c.args + " --quiet --out " + streamed.string());
    ASSERT_EQ(a.status, 0) << a.err;
    const auto b = run("generate " + c.args + " --no-stream --quiet --out " + whole.string());
    ASSERT_EQ(b.status, 0) << b.err;
    for (const std::string& f : c.files) {
        SCOPED_TRACE(f);
        const std::string x = slurp(streamed / f), y = slurp(whole / f);
        EXPECT_GT(x.size(), 1000u);
        EXPECT_TRUE(x == y) << "the streamed file differs";
    }
    nlohmann::json s = nlohmann::json::parse(slurp(streamed / "summary.json"));
    nlohmann::json t = nlohmann::json::parse(slurp(whole / "summary.json"));
    // The streamed run forgot most of its particles: it kept a window.
    ASSERT_TRUE(s.contains("streaming")) << s.dump();
    EXPECT_FALSE(t.contains("streaming"));
    const double n = s["n"].get<double>();
    EXPECT_LT(s["streaming"]["peak_window"].get<double>(), 0.5 * n) << s["streaming"].dump();
    for (nlohmann::json* j : {&s, &t}) j->erase("timings"), j->erase("streaming");
    EXPECT_EQ(s, t);
    const auto v = run("validate " + streamed.string());
    EXPECT_EQ(v.status, 0) << v.err << v.out;
}

}  // namespace

TEST(Streaming, DiscsMonodisperseCsvOpenTop) {
    expect_streamed_equals_whole({"2d-mono-csv", "--width 40 --radius 1 --count 140000 --seed 3 --no-dense --stream-window 16384",
                                  {"particles.csv", "contacts.mtx"}});
}

TEST(Streaming, DiscsPolydisperseNpyUnderALid) {
    expect_streamed_equals_whole({"2d-poly-npy-lid", "--width 40 --height 5200 --radius 0.5:1 --seed 5 --format npy --stream-window 16384",
                                  {"particles.npy", "contacts.npy"}});
}

TEST(Streaming, DiscsMixturePeriodicBoth) {
    expect_streamed_equals_whole({"2d-mix-periodic",
                                  "--width 30 --mixture 0.5:0.7,1:0.3 --count 120000 --seed 8 --periodic --format both "
                                  "--zone 2 --stream-window 16384",
                                  {"particles.csv", "contacts.mtx", "particles.npy", "contacts.npy"}});
}

TEST(Streaming, SpheresMonodisperseNpyOpenTop) {
    expect_streamed_equals_whole({"3d-mono-npy", "--dim 3 --width 8 --depth 8 --radius 1 --count 70000 --seed 2 "
                                  "--format npy --no-dense --stream-window 16384",
                                  {"particles.npy", "contacts.npy"}});
}

TEST(Streaming, SpheresPolydisperseCsvUnderALidPeriodic) {
    expect_streamed_equals_whole({"3d-poly-csv-lid", "--dim 3 --width 7 --depth 7 --height 10000 --radius 0.6:1 "
                                  "--seed 6 --periodic --stream-window 20000",
                                  {"particles.csv", "contacts.mtx"}});
}

// A short run never forgets anything: it is the whole-packing run.
TEST(Streaming, AShortRunKeepsEverything) {
    const fs::path d = scratch("short");
    const auto a = run("generate --width 100 --radius 1 --count 5000 --seed 1 --quiet --out " + d.string());
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_FALSE(nlohmann::json::parse(slurp(d / "summary.json")).contains("streaming"));
}

TEST(Streaming, ABadWindowIsRefused) {
    const fs::path d = scratch("bad-window");
    const auto a = run("generate --width 100 --radius 1 --count 5000 --stream-window 100 --out " + d.string());
    EXPECT_EQ(a.status, 2);
    EXPECT_NE(a.err.find("--stream-window must be between 16384 and 2^31 particles, got 100"), std::string::npos) << a.err;
    EXPECT_FALSE(fs::exists(d));
}

// The flat array a streaming pour drops the front of: absolute indices stay
// valid, the storage is reused once the dropped part is as long as the kept.
TEST(Streaming, SlidingVectorKeepsAbsoluteIndices) {
    pourpack::detail::SlidingVector<std::int64_t> v;
    for (std::int64_t i = 0; i < 100000; ++i) v.push_back(i * 3);
    v.drop_before(10);  // too little to move: kept in place
    EXPECT_EQ(v.base(), 0u);
    EXPECT_EQ(v.kept_from(), 10u);
    v.drop_before(60000);  // more than the rest: moved down
    EXPECT_EQ(v.base(), 60000u);
    EXPECT_EQ(v.size(), 100000u);
    const std::int64_t* o = v.origin();
    for (std::size_t i = 60000; i < 100000; i += 997) EXPECT_EQ(o[i], static_cast<std::int64_t>(i) * 3);
    EXPECT_EQ(v[99999], 99999 * 3);
    const std::size_t capacity = v.capacity();
    for (int round = 0; round < 20; ++round) {  // a window sliding on: no growth
        for (std::int64_t i = 0; i < 40000; ++i) v.push_back(static_cast<std::int64_t>(v.size()) * 3);
        v.drop_before(v.size() - 40000);
    }
    EXPECT_EQ(v.capacity(), capacity);
    EXPECT_EQ(v[v.size() - 1], static_cast<std::int64_t>(v.size() - 1) * 3);
    EXPECT_THROW(v.take(), std::logic_error);
    v.drop_before(5);  // before base: nothing
    EXPECT_EQ(v[v.size() - 40000], static_cast<std::int64_t>(v.size() - 40000) * 3);
}
