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

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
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
                o.after_tap = [&](std::uint64_t tap, const Packing& q, const ContactGraph& g) {
                    // The graph passed is the packing's, as built from scratch.
                    EXPECT_EQ(g.edges(), ContactGraph::build(q, o.eps, o.neck).edges());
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
                  "tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised,bond_order");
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

TEST(Tapping, EachRecordHoldsTheBondOrderOfAnalyzeAndTheGraphIsThePackings) {
    // psi6 (2D) and Q6 (3D) of the interior particles, as analyze computes
    // them on the tapped packing; the kept graph is the one built from it.
    for (const Case& c : {kCases[0], kCases[3]}) {
        const Packing p = pour(c, 2, c.dim == 3 ? 600 : 500);
        TapOptions o = taps({0.5, 0.5}, TapOrder::Height, 3);
        std::vector<double> seen;
        o.after_tap = [&](std::uint64_t, const Packing& q, const ContactGraph& g) {
            AnalysisOptions ao;
            ao.zone = o.zone;
            PackingAnalysis an(ao);
            an.compute(q, g);
            seen.push_back(an.result().bond_order_mean);
        };
        Tapping t(o);
        t.compute(p);
        ASSERT_EQ(t.records().size(), 3u);
        ASSERT_EQ(seen.size(), 2u);
        for (std::size_t k = 1; k < 3; ++k) {
            const double b = t.records()[k].bond_order;
            EXPECT_EQ(b, seen[k - 1]) << "dim " << c.dim << " tap " << k;
            // A poured pile is neither a perfect lattice nor without order.
            EXPECT_GT(b, 0.2) << c.dim;
            EXPECT_LT(b, 0.95) << c.dim;
        }
        const ContactGraph rebuilt = ContactGraph::build(t.packing(), o.eps, o.neck);
        EXPECT_EQ(t.graph().edges(), rebuilt.edges());
        EXPECT_EQ(t.graph().discs(), t.packing().size());
        // Tap 0 measures the start.
        AnalysisOptions ao;
        ao.zone = o.zone;
        PackingAnalysis start(ao);
        start.compute(p, ContactGraph::build(p, o.eps, o.neck));
        EXPECT_EQ(t.records()[0].bond_order, start.result().bond_order_mean);
    }
}

TEST(TapCli, SnapshotsOfAnEarlierRunAreRemovedAndNothingElse) {
    const fs::path src = scratch("src-stale"), out = scratch("stale");
    ASSERT_EQ(run("generate --width 30 --height 30 --radius 1 --seed 5 --quiet --out " + src.string()).status, 0);
    ASSERT_EQ(run("tap " + src.string() + " --taps 4 --amplitude 0.5 --every 1 --quiet --out " + out.string()).status, 0);
    for (const char* d : {"tap-000001", "tap-000002", "tap-000003"}) EXPECT_TRUE(fs::is_directory(out / d)) << d;
    // Things that are not snapshot folders stay.
    fs::create_directories(out / "tap-12");
    fs::create_directories(out / "tap-000003x");
    fs::create_directories(out / "mine");
    pourpack::io::write_text_file((out / "tap-000009").string(), "a file\n");
    const std::string kept = slurp(out / "tap-000002" / "particles.csv");
    ASSERT_EQ(run("tap " + src.string() + " --taps 4 --amplitude 0.5 --every 2 --quiet --out " + out.string()).status, 0);
    EXPECT_TRUE(fs::is_directory(out / "tap-000002"));
    EXPECT_EQ(slurp(out / "tap-000002" / "particles.csv"), kept);  // the same seed: the same snapshot
    EXPECT_FALSE(fs::exists(out / "tap-000001"));
    EXPECT_FALSE(fs::exists(out / "tap-000003"));
    for (const char* d : {"tap-12", "tap-000003x", "mine", "tap-000009"}) EXPECT_TRUE(fs::exists(out / d)) << d;
    EXPECT_TRUE(fs::is_regular_file(out / "tap-000009"));
    // A run without --every leaves no snapshot folder.
    ASSERT_EQ(run("tap " + src.string() + " --taps 2 --amplitude 0.5 --quiet --out " + out.string()).status, 0);
    EXPECT_FALSE(fs::exists(out / "tap-000002"));
    EXPECT_EQ(run("validate " + out.string()).status, 0);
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

// ---------------------------------------------------------------- taps.csv and the compaction plot

#include "decoded_png.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/plots.hpp"

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
constexpr pourpack::render::Colour kFitColour = 0xD1495B;

double knight_law(double t) { return 0.85 - 0.05 / (1.0 + 0.6 * std::log1p(t / 4.0)); }

/// Tap 0 and `taps` taps whose packing fraction follows the Knight law
/// exactly, the coordination rising from 3.6.
std::vector<TapRecord> knight_records(int taps) {
    std::vector<TapRecord> out;
    for (int k = 0; k <= taps; ++k) {
        TapRecord r;
        r.tap = static_cast<std::uint64_t>(k);
        r.amplitude = k == 0 ? 0.0 : 0.5;
        r.packing_fraction_interior = knight_law(k);
        r.coordination_mean = 3.6 + 0.3 * (1.0 - 1.0 / (1.0 + 0.1 * k));
        r.height = 100.0 - 0.01 * k;
        r.moved_mean = 0.3;
        r.moved_fraction = 0.9;
        r.raised = static_cast<std::uint64_t>(k % 3);
        r.bond_order = 0.4 + 0.01 * k;
        out.push_back(r);
    }
    return out;
}

bool same_value(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

std::string fmt_double(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

}  // namespace

TEST(TapsCsv, WritesAndReadsBackBitForBit) {
    std::vector<TapRecord> r = knight_records(20);
    r[3].packing_fraction_interior = kNoValue;  // an empty interior window
    r[3].coordination_mean = kNoValue;
    r[5].moved_mean = 1.0 / 3.0;
    r[7].height = 1e-300;
    r[8].raised = 12345678901ull;
    r[9].locked = 4;  // not in the file
    r[4].bond_order = kNoValue;  // no interior particle
    r[6].bond_order = 1.0000000000000002;  // a perfect patch, rounded up
    const fs::path f = scratch("round.csv");
    write_taps_csv(f.string(), r);
    const std::string text = slurp(f);
    EXPECT_EQ(text, taps_csv_text(r));
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised,bond_order");
    EXPECT_EQ(lines(text), r.size() + 1);
    const std::vector<TapRecord> back = read_taps_csv(f.string());
    ASSERT_EQ(back.size(), r.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
        EXPECT_EQ(back[k].tap, r[k].tap);
        EXPECT_TRUE(same_value(back[k].amplitude, r[k].amplitude)) << k;
        EXPECT_TRUE(same_value(back[k].packing_fraction_interior, r[k].packing_fraction_interior)) << k;
        EXPECT_TRUE(same_value(back[k].coordination_mean, r[k].coordination_mean)) << k;
        EXPECT_TRUE(same_value(back[k].height, r[k].height)) << k;
        EXPECT_TRUE(same_value(back[k].moved_mean, r[k].moved_mean)) << k;
        EXPECT_TRUE(same_value(back[k].moved_fraction, r[k].moved_fraction)) << k;
        EXPECT_EQ(back[k].raised, r[k].raised);
        EXPECT_TRUE(same_value(back[k].bond_order, r[k].bond_order)) << k;
        EXPECT_EQ(back[k].locked, 0u);
    }
    EXPECT_EQ(taps_csv_text(back), text);
}

TEST(TapsCsv, BadFilesAreOneLineInputErrorsNamingTheFileAndTheLine) {
    const std::string header =
        "tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised,bond_order\n";
    const std::string tap0 = "0,0,0.8,4,10,0,0,0,0.5\n";
    const struct {
        std::string text;
        std::string names;
    } cases[] = {
        {"", "empty"},
        {"tap,amplitude\n" + tap0, "line 1"},
        {header, "no line after the header"},
        {header + "0,0,0.8,4,10,0,0,0\n", "line 2: expected 9 columns, found 8"},
        {header + "0,0,0.8,4,10,0,0,0,0.5,9\n", "line 2: more than 9 columns"},
        {header + tap0 + "2,0.5,0.8,4,10,0,0,0,0.5\n", "line 3: tap '2' out of order"},
        {header + "1,0,0.8,4,10,0,0,0,0.5\n", "line 2: tap '1'"},
        {header + "0,-1,0.8,4,10,0,0,0,0.5\n", "amplitude '-1'"},
        {header + "0,inf,0.8,4,10,0,0,0,0.5\n", "amplitude 'inf'"},
        {header + "0,0,x,4,10,0,0,0,0.5\n", "packing_fraction_interior 'x'"},
        {header + "0,0,0.8,4,10,0,0.5.1,0,0.5\n", "moved_fraction '0.5.1'"},
        {header + "0,0,0.8,4,10,0,0,1.5,0.5\n", "raised '1.5'"},
        {header + "-0,0,0.8,4,10,0,0,0,0.5\n", "tap '-0'"},
        {header + tap0 + "\n", "line 3"},
        {header + "0,0,0.8,4,10,0,0,0,-0.1\n", "bond_order '-0.1'"},
        {header + "0,0,0.8,4,10,0,0,0,inf\n", "bond_order 'inf'"},
        {header + "0,0,0.8,4,10,0,0,0,\n", "bond_order ''"},
    };
    for (const auto& c : cases) {
        const fs::path f = scratch("bad-taps.csv");
        pourpack::io::write_text_file(f.string(), c.text);
        try {
            read_taps_csv(f.string());
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(f.string()), std::string::npos) << what;
            EXPECT_NE(what.find(c.names), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        }
    }
    EXPECT_THROW(read_taps_csv(scratch("no-such.csv").string()), InputError);
}

TEST(CompactionPlot, TapsOnALogAxisFromTapOneTheStartAsAGuideAndTheKnightCurve) {
    const std::vector<TapRecord> r = knight_records(100);
    const render::Figure f = render::compaction_figure(r);
    ASSERT_EQ(f.panels.size(), 3u);  // packing fraction, coordination, bond order
    EXPECT_TRUE(f.share_x);
    for (const render::PlotPanel& p : f.panels) {
        EXPECT_TRUE(p.log_x);
        EXPECT_NE(p.x_label.find("log scale"), std::string::npos) << p.x_label;
        EXPECT_NE(p.x_label.find("from tap 1"), std::string::npos) << p.x_label;
        ASSERT_EQ(p.guides.size(), 1u);
        EXPECT_FALSE(p.guides[0].vertical);
        ASSERT_FALSE(p.series.empty());
        ASSERT_EQ(p.series[0].x.size(), 100u);  // taps 1..100, not the start
        EXPECT_EQ(p.series[0].x.front(), 1.0);
        EXPECT_EQ(p.series[0].x.back(), 100.0);
    }
    EXPECT_EQ(f.panels[0].guides[0].value, r[0].packing_fraction_interior);
    EXPECT_EQ(f.panels[1].guides[0].value, r[0].coordination_mean);
    EXPECT_EQ(f.panels[0].series[0].y[9], r[10].packing_fraction_interior);
    EXPECT_EQ(f.panels[1].series[0].y[9], r[10].coordination_mean);
    EXPECT_EQ(f.panels[2].guides[0].value, r[0].bond_order);
    EXPECT_EQ(f.panels[2].series[0].y[9], r[10].bond_order);
    // Without bond order (NaN everywhere) the third panel is left out.
    std::vector<TapRecord> no_order = r;
    for (TapRecord& x : no_order) x.bond_order = kNoValue;
    EXPECT_EQ(render::compaction_figure(no_order).panels.size(), 2u);
    // The curve is the law fit_knight finds on every record, tap 0 included.
    std::vector<double> t, rho;
    for (const TapRecord& x : r) t.push_back(static_cast<double>(x.tap)), rho.push_back(x.packing_fraction_interior);
    const KnightFit fit = fit_knight(t, rho);
    ASSERT_TRUE(fit.ok);
    ASSERT_EQ(f.panels[0].series.size(), 2u);
    const render::PlotSeries& curve = f.panels[0].series[1];
    EXPECT_FALSE(curve.markers);
    EXPECT_TRUE(curve.line);
    EXPECT_EQ(curve.colour, kFitColour);
    EXPECT_EQ(curve.x.front(), 1.0);
    EXPECT_NEAR(curve.x.back(), 100.0, 1e-9);
    for (std::size_t k = 0; k < curve.x.size(); ++k) EXPECT_NEAR(curve.y[k], knight_law(curve.x[k]), 1e-6);
    EXPECT_NE(f.panels[0].title.find(fmt_double("rho_f = %.4f", fit.rho_f)), std::string::npos) << f.panels[0].title;
    EXPECT_NE(f.panels[0].title.find(fmt_double("tau = %.3g", fit.tau)), std::string::npos) << f.panels[0].title;
    // Fewer than 5 points: no curve, and the title says why; no tap: nothing to plot.
    const render::Figure few = render::compaction_figure(knight_records(3));
    EXPECT_EQ(few.panels[0].series.size(), 1u);
    EXPECT_NE(few.panels[0].title.find("fewer than 5"), std::string::npos);
    EXPECT_THROW(render::compaction_figure(knight_records(0)), InputError);
    EXPECT_THROW(render::compaction_figure({}), InputError);
}

TEST(CompactionPlot, DecodedPixelsShowDecadeTicksAndTheCurveWhereTheLawIs) {
    const render::Figure f = render::compaction_figure(knight_records(100));
    const int h = render::figure_height(f, 900);
    const pourpack::testing::DecodedPng png(render::render_figure(f, render::ImageFormat::Png, 900));
    ASSERT_TRUE(png.ok());
    ASSERT_EQ(png.width(), 900);
    ASSERT_EQ(png.height(), h);
    const auto g = render::figure_geometry(f, 900, h);
    ASSERT_EQ(g.size(), 3u);  // packing fraction, coordination, bond order
    const render::PanelGeometry& top = g[0];
    ASSERT_TRUE(top.log_x);
    EXPECT_EQ(top.x_lo, g[1].x_lo);  // shared x
    EXPECT_EQ(top.x_lo, g[2].x_lo);
    ASSERT_LT(top.x_lo, 1.0);
    ASSERT_GT(top.x_hi, 100.0);
    ASSERT_LT(top.x_hi, 200.0);
    const auto X = [&](double t) {
        return top.area.x + std::log10(t / top.x_lo) / std::log10(top.x_hi / top.x_lo) * top.area.w;
    };
    const auto Y = [&](double y) { return top.area.y + top.area.h - (y - top.y_lo) / (top.y_hi - top.y_lo) * top.area.h; };
    const auto colour_near = [&](double x, double y, std::uint32_t c) {
        for (int dx = -2; dx <= 2; ++dx)
            for (int dy = -2; dy <= 2; ++dy)
                if (png.at(x + dx, y + dy) == c) return true;
        return false;
    };
    // The fitted curve's colour lies on the law, on the log axis, and not
    // 25 px below it.
    for (double t : {3.5, 15.5, 40.5, 90.5}) {
        EXPECT_TRUE(colour_near(X(t), Y(knight_law(t)), kFitColour)) << "t = " << t;
        EXPECT_FALSE(colour_near(X(t), Y(knight_law(t)) + 25.0, kFitColour)) << "t = " << t;
    }
    // Tick marks under the axis, found in the pixels: a row 4 px below the
    // axis crosses only the decade ticks (5 px long), equally spaced at
    // t = 1, 10, 100; a row 2 px below also crosses the minor ticks (3 px) at
    // 2..9 times each decade inside the range.
    const auto tick_centres = [&](const render::PanelGeometry& p, double below) {
        std::vector<double> centres;
        const double row = p.area.y + p.area.h + below;
        double sum = 0.0, weight = 0.0;
        for (int x = static_cast<int>(p.area.x) + 2; x < static_cast<int>(p.area.x + p.area.w) + 2; ++x) {
            const std::uint32_t c = png.at(x, row);
            const double ink = c == render::kBackground ? 0.0 : 255.0 - static_cast<double>(c & 0xFF);
            if (ink > 0.0) {
                sum += ink * (x + 0.5), weight += ink;
            } else if (weight > 0.0) {
                centres.push_back(sum / weight);
                sum = weight = 0.0;
            }
        }
        return centres;
    };
    for (const render::PanelGeometry& p : g) {
        const std::vector<double> major = tick_centres(p, 4.0);
        ASSERT_EQ(major.size(), 3u);
        for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(major[k], X(std::pow(10.0, k)), 1.0) << k;
        EXPECT_NEAR(major[1] - major[0], major[2] - major[1], 1.0);
        std::size_t expected = 0;
        for (double decade : {0.1, 1.0, 10.0, 100.0})
            for (int m = 1; m <= 9; ++m) expected += m * decade > p.x_lo && m * decade < p.x_hi ? 1 : 0;
        EXPECT_EQ(tick_centres(p, 2.0).size(), expected);
    }
}

TEST(TapCli, PlotCompactionDrawsTapsCsvWithTheFitOfTheSummary) {
    const fs::path src = scratch("src-plot"), out = scratch("tapped-plot");
    ASSERT_EQ(run("generate --width 40 --height 40 --radius 1:2 --seed 3 --quiet --out " + src.string()).status, 0);
    ASSERT_EQ(run("tap " + src.string() + " --taps 12 --amplitude 0.5 --quiet --out " + out.string()).status, 0);
    const fs::path png = scratch("compaction.png");
    const Result r = run("plot " + out.string() + " --what compaction --out " + png.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<TapRecord> records = read_taps_csv((out / "taps.csv").string());
    ASSERT_EQ(records.size(), 13u);
    EXPECT_EQ(slurp(png), render::render_figure(render::compaction_figure(records), render::ImageFormat::Png));
    // One source of truth: the fit of the records read back is summary.json's.
    std::vector<double> t, rho;
    for (const TapRecord& x : records) t.push_back(static_cast<double>(x.tap)), rho.push_back(x.packing_fraction_interior);
    const KnightFit fit = fit_knight(t, rho);
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    ASSERT_TRUE(s["tapping"]["knight_fit"].is_object()) << s["tapping"].dump();
    EXPECT_EQ(s["tapping"]["knight_fit"]["rho_f"].get<double>(), fit.rho_f);
    EXPECT_EQ(s["tapping"]["knight_fit"]["tau"].get<double>(), fit.tau);
    // The file itself plots the same; SVG too.
    const fs::path direct = scratch("direct.png"), svg = scratch("compaction.svg");
    ASSERT_EQ(run("plot " + (out / "taps.csv").string() + " --what compaction --quiet --out " + direct.string()).status, 0);
    EXPECT_EQ(slurp(direct), slurp(png));
    ASSERT_EQ(run("plot " + out.string() + " --what compaction --quiet --out " + svg.string()).status, 0);
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
    // No taps.csv, or a bad one: exit 2, one line naming it, nothing written.
    const fs::path none = scratch("none.png");
    const Result missing = run("plot " + src.string() + " --what compaction --out " + none.string());
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(lines(missing.err), 1u) << missing.err;
    EXPECT_NE(missing.err.find("taps.csv"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(none));
    const fs::path broken = scratch("broken");
    fs::copy(out, broken);
    std::string csv = slurp(broken / "taps.csv");
    csv.replace(csv.find("\n2,") + 3, 3, "x,y");
    pourpack::io::write_text_file((broken / "taps.csv").string(), csv);
    const Result bad = run("plot " + broken.string() + " --what compaction --out " + none.string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
    EXPECT_NE(bad.err.find("taps.csv line 4"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(none));
}
