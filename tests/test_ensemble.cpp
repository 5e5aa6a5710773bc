// Ensembles: independent of the thread count, seeds derived per run, pooled
// figures equal to the per-run ones.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pourpack/ensemble.hpp"
#include "test_support.hpp"
#include "pourpack/random.hpp"

using namespace pourpack;

namespace {

EnsembleOptions small(unsigned threads) {
    EnsembleOptions o;
    o.base.box = {120, 120};
    o.base.radii = RadiusDistribution::uniform(2, 4);
    o.base.seed = 9;
    o.runs = 12;
    o.threads = threads;
    return o;
}

using pourpack::testing::slurp;

}  // namespace

TEST(Ensemble, ResultsDoNotDependOnTheThreadCount) {
    Ensemble one(small(1)), two(small(2)), five(small(5));
    one.compute();
    two.compute();
    five.compute();
    ASSERT_EQ(one.runs().size(), 12u);
    for (std::size_t k = 0; k < 12; ++k) {
        for (const Ensemble* e : {&two, &five}) {
            EXPECT_EQ(e->runs()[k].seed, one.runs()[k].seed);
            EXPECT_EQ(e->runs()[k].analysis.n, one.runs()[k].analysis.n);
            EXPECT_EQ(e->runs()[k].analysis.packing_fraction, one.runs()[k].analysis.packing_fraction);
            EXPECT_EQ(e->runs()[k].analysis.coordination.mean, one.runs()[k].analysis.coordination.mean);
        }
    }
    EXPECT_EQ(one.coordination_histogram(), two.coordination_histogram());
    EXPECT_EQ(one.metrics().at("packing_fraction").mean, five.metrics().at("packing_fraction").mean);
}

TEST(Ensemble, SeedsAreDerivedAndRunsDiffer) {
    Ensemble e(small(2));
    e.compute();
    for (std::size_t k = 0; k < e.runs().size(); ++k) EXPECT_EQ(e.runs()[k].seed, derive_seed(9, k));
    EXPECT_NE(e.runs()[0].analysis.packing_fraction, e.runs()[1].analysis.packing_fraction);
}

TEST(Ensemble, PooledFiguresAreThoseOfTheRuns) {
    Ensemble e(small(2));
    e.compute();
    double sum = 0.0;
    std::size_t pooled = 0;
    for (const RunRecord& r : e.runs()) {
        sum += r.analysis.packing_fraction;
        pooled += r.analysis.coordination.count;
    }
    EXPECT_NEAR(e.metrics().at("packing_fraction").mean, sum / 12, 1e-15);
    EXPECT_GT(e.metrics().at("packing_fraction").ci95, 0.0);
    std::size_t hist = 0;
    for (const auto& [f, c] : e.coordination_histogram()) hist += c;
    EXPECT_EQ(hist, pooled);
    ASSERT_FALSE(e.profiles().empty());
    EXPECT_EQ(e.profiles()[3].packing_fraction.count, 12u);
}

TEST(Ensemble, CliFilesAreByteIdenticalForOneAndTwoThreads) {
    const auto base = std::filesystem::temp_directory_path() / ("pourpack-ens-" + std::to_string(getpid()));
    std::filesystem::remove_all(base);
    std::string outputs[2];
    for (int t = 1; t <= 2; ++t) {
        const auto dir = base / (t == 1 ? "t1" : "t2");
        // Appended piece by piece: g++ 12 -O1 warns falsely (-Warray-bounds)
        // on a chain of operator+ on temporaries.
        std::string cmd = POURPACK_CLI;
        cmd += " ensemble --runs 6 --threads " + std::to_string(t);
        cmd += " --width 150 --height 150 --radius 2:5 --seed 4 --keep --quiet --out " + dir.string();
        const int raw = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
        outputs[t - 1] = slurp(dir / "runs.csv") + slurp(dir / "ensemble.json");
        EXPECT_TRUE(std::filesystem::exists(dir / "run-0006" / "contacts.mtx"));
        // A kept run is a packing folder like any other.
        std::string v = POURPACK_CLI;
        v += " validate --quiet " + (dir / "run-0003").string();
        EXPECT_EQ(std::system(v.c_str()), 0);
    }
    EXPECT_EQ(outputs[0], outputs[1]);
    std::istringstream csv(slurp(base / "t1" / "runs.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union");
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 6);
    std::filesystem::remove_all(base);
}
