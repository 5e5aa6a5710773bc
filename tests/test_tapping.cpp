// Compaction by tapping (SPEC section 8): the machinery test (A = 0 in
// placement order gives the packing back bit for bit), every tapped packing
// valid by the independent checker of validate.hpp over seeds, 2D and 3D,
// mono and poly, walls and periodic; reproducibility; hand cases; the
// amplitude schedules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/random.hpp"
#include "pourpack/tapping.hpp"
#include "pourpack/validate.hpp"
#include "test_support.hpp"

using namespace pourpack;

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();

struct Case {
    int dim;
    bool poly;
    bool periodic;
};

Packing pour(const Case& c, std::uint64_t seed, std::uint64_t count) {
    DepositionOptions o;
    o.box = c.dim == 3 ? Container{12.0, kOpen, 10.0, 3} : Container{40.0, kOpen, 0.0, 2};
    o.box.periodic = c.periodic;
    o.radii = c.poly ? RadiusDistribution::uniform(0.5, 1.0) : RadiusDistribution::mono(1.0);
    o.count = count;
    o.seed = seed;
    Deposition d(o);
    d.compute();
    return d.packing();
}

TapOptions taps(std::vector<double> amplitudes, TapOrder order, std::uint64_t seed = 7) {
    TapOptions t;
    t.amplitudes = std::move(amplitudes);
    t.order = order;
    t.seed = seed;
    t.eps = 1e-6;
    t.zone = 2.0;
    return t;
}

bool identical(const Packing& a, const Packing& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a.x[i] != b.x[i] || a.y[i] != b.y[i] || a.r[i] != b.r[i]) return false;
        if (a.dimension() == 3 && a.z[i] != b.z[i]) return false;
    }
    return true;
}

std::string failures(const Packing& p) {
    const ContactGraph g = ContactGraph::build(p, 1e-6);
    ValidationOptions vo;
    vo.eps = 1e-6;
    const ValidationReport rep = validate(p, g, vo);
    std::string out;
    for (const auto& c : rep.checks)
        if (c.failures) out += c.name + " (" + std::to_string(c.failures) + ": " + (c.examples.empty() ? "" : c.examples[0]) + ") ";
    return out;
}

const Case kCases[] = {{2, false, false}, {2, true, false}, {2, false, true},
                       {3, false, false}, {3, true, false}, {3, true, true}};

}  // namespace

TEST(Tapping, ZeroAmplitudeInPlacementOrderGivesThePackingBackBitForBit) {
    for (const Case& c : kCases)
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const Packing p = pour(c, seed, c.dim == 3 ? 600 : 400);
            Tapping t(taps({0.0, 0.0}, TapOrder::Placement));
            t.compute(p);
            EXPECT_TRUE(identical(p, t.packing())) << "dim " << c.dim << " poly " << c.poly << " periodic " << c.periodic
                                                    << " seed " << seed;
            EXPECT_EQ(t.records().back().moved_fraction, 0.0);
            EXPECT_EQ(t.records().back().raised, 0u);
        }
}

TEST(Tapping, EveryTappedPackingIsValidInItsNewOrder) {
    for (const Case& c : kCases)
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            const Packing p = pour(c, seed, c.dim == 3 ? 500 : 400);
            for (const TapOrder order : {TapOrder::Height, TapOrder::Placement}) {
                std::vector<std::string> bad;
                TapOptions o = taps({0.0, 0.5, 1.0, 2.0}, order, seed);
                o.after_tap = [&](std::uint64_t tap, const Packing& q) {
                    const std::string f = failures(q);
                    if (!f.empty()) bad.push_back("tap " + std::to_string(tap) + ": " + f);
                    EXPECT_EQ(q.size(), p.size());  // the lid is lifted: nothing discarded
                };
                Tapping checked(o);
                checked.compute(p);
                EXPECT_TRUE(bad.empty()) << "dim " << c.dim << " poly " << c.poly << " periodic " << c.periodic
                                         << " seed " << seed << ": " << (bad.empty() ? "" : bad[0]);
                for (const TapRecord& r : checked.records()) EXPECT_EQ(r.locked, 0u);
            }
        }
}

TEST(Tapping, ZeroAmplitudeInHeightOrderMovesOnlyAFewParticles) {
    // SPEC section 8: only arches change (a particle resting against a higher
    // neighbour is re-settled before it). In a poured mono pile that is a few
    // per cent of the discs.
    const Packing p = pour({2, false, false}, 3, 2000);
    Tapping t(taps({0.0}, TapOrder::Height));
    t.compute(p);
    const double moved = t.records().back().moved_fraction;
    std::printf("A = 0, height order, 2000 discs: %.4f moved\n", moved);
    EXPECT_LT(moved, 0.5);
    EXPECT_TRUE(failures(t.packing()).empty());
}

TEST(Tapping, TheSameSeedGivesTheSamePackingAndAnotherSeedAnother) {
    for (const Case& c : {kCases[1], kCases[4]}) {
        const Packing p = pour(c, 2, 400);
        Tapping a(taps({0.7, 0.7}, TapOrder::Height, 11)), b(taps({0.7, 0.7}, TapOrder::Height, 11)),
            d(taps({0.7, 0.7}, TapOrder::Height, 12));
        a.compute(p);
        b.compute(p);
        d.compute(p);
        EXPECT_TRUE(identical(a.packing(), b.packing()));
        EXPECT_FALSE(identical(a.packing(), d.packing()));
    }
}

TEST(Tapping, ALoneDiscLandsOnTheFloorWhereItsShiftPutIt) {
    // One disc on the floor: a tap lifts and shifts it; it falls straight back
    // to y = r at its new abscissa, clamped to [r, L - r].
    Packing p;
    p.box = Container{10.0, kOpen, 0.0, 2};
    p.push_back(5.0, 1.0, 1.0);
    Tapping t(taps({1.5}, TapOrder::Height, 3));
    t.compute(p);
    const Packing& q = t.packing();
    ASSERT_EQ(q.size(), 1u);
    EXPECT_EQ(q.y[0], 1.0);
    EXPECT_GE(q.x[0], 1.0);
    EXPECT_LE(q.x[0], 9.0);
    EXPECT_NE(q.x[0], 5.0);
    EXPECT_NEAR(t.records().back().moved_mean, std::abs(q.x[0] - 5.0), 1e-12);
}

TEST(Tapping, AStartInsideAnotherParticleIsRaisedUntilFree) {
    // Two equal discs stacked: a tap of amplitude 0 in placement order leaves
    // them. Then put the second one's start inside the first (a hand-made
    // packing with the upper disc sunk by 0.5): re-settling raises it to touch
    // the first from above, dead centre, and it rolls off to a side and lands
    // on the floor beside it (2D: a disc exactly on top picks a side by coin).
    Packing p;
    p.box = Container{20.0, kOpen, 0.0, 2};
    p.push_back(10.0, 1.0, 1.0);
    p.push_back(10.0, 2.5, 1.0);  // overlaps the first by 0.5
    Tapping t(taps({0.0}, TapOrder::Placement));
    t.compute(p);
    const Packing& q = t.packing();
    EXPECT_EQ(t.records().back().raised, 1u);
    EXPECT_EQ(q.y[1], 1.0);
    EXPECT_NEAR(std::abs(q.x[1] - 10.0), 2.0, 1e-9);  // touching the first on the floor
    EXPECT_TRUE(failures(q).empty());
}

TEST(Tapping, SpheresCompactOrStayAtLeastAsDenseUnderGentleTaps) {
    // Not a law, a sanity figure: gentle taps of a poured mono pile do not
    // loosen its interior by more than the noise (issue: compaction curves).
    const Packing p = pour({3, false, true}, 5, 2500);
    Tapping t(taps(std::vector<double>(5, 0.3), TapOrder::Height, 5));
    t.compute(p);
    const auto& r = t.records();
    std::printf("3D periodic mono, 5 taps of 0.3: eta %.4f -> %.4f, Z %.3f -> %.3f, moved %.3f\n",
                r.front().packing_fraction_interior, r.back().packing_fraction_interior, r.front().coordination_mean,
                r.back().coordination_mean, r.back().moved_mean);
    EXPECT_GT(r.back().packing_fraction_interior, r.front().packing_fraction_interior - 0.01);
    EXPECT_TRUE(failures(t.packing()).empty());
}

TEST(TapSchedule, ConstantRampAndList) {
    EXPECT_EQ(amplitude_schedule("0.5", 3), (std::vector<double>{0.5, 0.5, 0.5}));
    EXPECT_EQ(amplitude_schedule("1:0", 5), (std::vector<double>{1.0, 0.75, 0.5, 0.25, 0.0}));
    EXPECT_EQ(amplitude_schedule("0.1,0.2,0.4", 0), (std::vector<double>{0.1, 0.2, 0.4}));
    EXPECT_EQ(amplitude_schedule("2:3", 1), (std::vector<double>{2.0}));
    for (const char* bad : {"-1", "x", "1:", ":1", "nan", "inf", "0.1,,0.2", "1e400"}) {
        try {
            amplitude_schedule(bad, 3);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(amplitude_schedule("0.5", 0), InputError);
    EXPECT_THROW(amplitude_schedule("0.1,0.2", 3), InputError);
    TapOptions none;
    EXPECT_THROW(Tapping{none}, InputError);
}

TEST(KnightFit, RecoversTheParametersOfItsOwnLaw) {
    // Exact data of the law at t = 0..300: the fit returns its parameters
    // (B and tau are nearly degenerate along ln tau ~ 1/B: the curve is
    // what must match, and then the parameters to a few per cent).
    std::vector<double> t, rho;
    for (int k = 0; k <= 300; ++k) {
        t.push_back(k);
        rho.push_back(0.85 - 0.05 / (1.0 + 0.6 * std::log1p(k / 4.0)));
    }
    const KnightFit f = fit_knight(t, rho);
    ASSERT_TRUE(f.ok);
    EXPECT_LT(f.rms, 1e-7);
    EXPECT_NEAR(f.rho_f, 0.85, 0.002);
    EXPECT_NEAR(f.delta, 0.05, 0.002);
    EXPECT_NEAR(f.B, 0.6, 0.05);
    EXPECT_NEAR(f.tau, 4.0, 0.4);
    // Noise: the curve is still found, its residual is the noise's.
    SplitMix64 g(3);
    for (double& r : rho) r += 1e-3 * (2.0 * g.uniform() - 1.0);
    const KnightFit n = fit_knight(t, rho);
    EXPECT_LT(n.rms, 1e-3);
    EXPECT_NEAR(n.rho_f - n.delta, 0.80, 0.003);
    EXPECT_FALSE(fit_knight({0, 1, 2}, {0.8, 0.81, 0.82}).ok);
}

// ---------------------------------------------------------------- the command

namespace {

namespace fs = std::filesystem;
using Result = pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("tap", name); }
Result run(const std::string& args) { return pourpack::testing::run_cli("tap", args); }

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(TapCli, WritesAValidFolderWithTapsCsvAndSnapshots) {
    for (const char* make : {"generate --width 40 --height 40 --radius 1:2 --seed 3 --quiet",
                             "generate --dim 3 --width 10 --count 500 --radius 1 --periodic --seed 3 --quiet"}) {
        const fs::path src = scratch("src"), out = scratch("tapped");
        ASSERT_EQ(run(std::string(make) + " --out " + src.string()).status, 0);
        const Result t = run("tap " + src.string() + " --taps 4 --amplitude 1:0.25 --every 2 --seed 9 --out " +
                             out.string());
        ASSERT_EQ(t.status, 0) << t.err;
        EXPECT_NE(t.out.find("4 taps of"), std::string::npos) << t.out;
        const std::string csv = slurp(out / "taps.csv");
        EXPECT_EQ(csv.substr(0, csv.find('\n')),
                  "tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised");
        EXPECT_EQ(lines(csv), 6u);  // header, tap 0 and 4 taps
        EXPECT_NE(csv.find("\n4,0.25,"), std::string::npos) << csv;
        const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
        EXPECT_EQ(s["tapping"]["taps"].get<int>(), 4);
        EXPECT_FALSE(s.contains("attempts"));
        EXPECT_TRUE(s["parameters"]["height"].is_null());  // the lid is lifted
        const Result v = run("validate " + out.string());
        EXPECT_EQ(v.status, 0) << v.out << v.err;
        // Snapshots every 2 taps, but not the last (that is OUT itself).
        EXPECT_TRUE(fs::exists(out / "tap-000002" / "summary.json"));
        EXPECT_FALSE(fs::exists(out / "tap-000004"));
        EXPECT_EQ(run("validate " + (out / "tap-000002").string()).status, 0);
        // Tapping a tapped folder goes on from it.
        EXPECT_EQ(run("tap " + out.string() + " --amplitude 0.5 --taps 1 --quiet --out " + scratch("again").string())
                      .status,
                  0);
    }
}

TEST(TapCli, TheSameSeedGivesByteIdenticalFiles) {
    const fs::path src = scratch("src-same"), a = scratch("a"), b = scratch("b");
    ASSERT_EQ(run("generate --width 30 --height 30 --radius 1 --seed 5 --quiet --out " + src.string()).status, 0);
    for (const fs::path& d : {a, b})
        ASSERT_EQ(run("tap " + src.string() + " --taps 3 --amplitude 0.8 --quiet --out " + d.string()).status, 0);
    for (const char* f : {"particles.csv", "contacts.mtx", "taps.csv"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
}

TEST(TapCli, BadInputExitsTwoNamingTheValueAndWritesNothing) {
    const fs::path src = scratch("src-bad");
    ASSERT_EQ(run("generate --width 20 --height 20 --radius 1 --seed 1 --quiet --out " + src.string()).status, 0);
    const struct {
        const char* args;
        const char* names;
    } cases[] = {
        {"--taps 3 --amplitude -1", "-1"},
        {"--taps 3 --amplitude x", "'x'"},
        {"--taps 0 --amplitude 1", "taps"},
        {"--taps 2 --amplitude 1,2,3", "1,2,3"},
        {"--taps 2 --amplitude 1 --order random", "random"},
        {"--taps 2 --amplitude 1 --every 5", "--every 5"},
        {"--taps 2 --amplitude 1 --zone -3", "-3"},
        {"--taps 2 --amplitude 1 --format xls", "xls"},
    };
    for (const auto& c : cases) {
        const fs::path out = scratch("bad-out");
        const Result t = run("tap " + src.string() + " " + c.args + " --out " + out.string());
        EXPECT_EQ(t.status, 2) << c.args;
        EXPECT_EQ(lines(t.err), 1u) << t.err;
        EXPECT_NE(t.err.find(c.names), std::string::npos) << c.args << ": " << t.err;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
    const Result none = run("tap " + scratch("no-such").string() + " --taps 1 --amplitude 1 --out " +
                            scratch("bad-out2").string());
    EXPECT_EQ(none.status, 2);
    EXPECT_FALSE(fs::exists(scratch("bad-out2")));
}
