// Random sequential addition (`generate --method rsa`): no overlaps by an
// independent all-pairs check, the stopping rules (target, count, K
// consecutive rejections), the approach to the jamming limit, the random
// stream, reproducible files, validate's verdict, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "deposition/engine.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/validate.hpp"
#include "test_support.hpp"

using namespace pourpack;
namespace fs = std::filesystem;

namespace {

using pourpack::testing::CliResult;
using pourpack::testing::slurp;

fs::path scratch(const std::string& name) { return pourpack::testing::scratch("rsa", name); }
CliResult run(const std::string& args) { return pourpack::testing::run_cli("rsa", args); }
nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

DepositionOptions rsa_options(int dim, bool periodic, const RadiusDistribution& radii, std::uint64_t seed) {
    DepositionOptions o;
    o.method = Method::Rsa;
    o.box.dimension = dim;
    o.box.periodic = periodic;
    o.box.width = dim == 3 ? 9.0 : 24.0;
    o.box.depth = dim == 3 ? 8.0 : 0.0;
    o.box.height = dim == 3 ? 10.0 : 20.0;
    o.radii = radii;
    o.seed = seed;
    o.max_failures = 3000;
    return o;
}

/// The worst overlap (r_i + r_j - distance, > 0 for an overlap) over all
/// pairs, by brute force, with the minimum image along the periodic axes
/// computed here from scratch (not the library's helper).
double worst_overlap(const Packing& p) {
    const int D = p.dimension();
    const std::size_t n = p.size();
    double worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            double d2 = 0.0;
            for (int a = 0; a < D; ++a) {
                double d = p.coord(a)[i] - p.coord(a)[j];
                if (p.box.periodic && a < D - 1) {
                    const double L = a == 0 ? p.box.width : p.box.depth;
                    d -= L * std::round(d / L);
                }
                d2 += d * d;
            }
            worst = std::max(worst, p.r[i] + p.r[j] - std::sqrt(d2));
        }
    return worst;
}

/// Whether every particle lies in the box: [r, E - r] along a walled axis,
/// [0, E) along a periodic one.
bool all_inside(const Packing& p) {
    const int D = p.dimension();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int a = 0; a < D; ++a) {
            const double c = p.coord(a)[i], r = p.r[i];
            const double e = a == D - 1 ? p.box.height : a == 0 ? p.box.width : p.box.depth;
            const bool wraps = p.box.periodic && a < D - 1;
            if (wraps ? !(c >= 0.0 && c < e) : !(c >= r && c <= e - r)) return false;
        }
    return true;
}

const ValidationReport::Check& check_named(const ValidationReport& rep, const std::string& name) {
    for (const auto& c : rep.checks)
        if (c.name == name) return c;
    static const ValidationReport::Check none;
    ADD_FAILURE() << "no check " << name;
    return none;
}

}  // namespace

TEST(Rsa, NoOverlapsOverSeedsDimensionsDistributionsAndBoxes) {
    const std::vector<std::pair<std::string, RadiusDistribution>> dists{
        {"mono", RadiusDistribution::mono(1.0)},
        {"uniform 0.5..1", RadiusDistribution::uniform(0.5, 1.0)},
        {"2:1 mixture", RadiusDistribution::mixture({0.5, 1.0}, {0.7, 0.3})},
        {"lognormal", RadiusDistribution::lognormal(0.8, 0.25, 0.5, 1.2)},
    };
    for (int dim : {2, 3})
        for (bool periodic : {false, true})
            for (const auto& [name, radii] : dists)
                for (std::uint64_t seed = 1; seed <= 6; ++seed) {
                    const DepositionOptions o = rsa_options(dim, periodic, radii, seed);
                    const std::string what = std::to_string(dim) + "D " + (periodic ? "periodic " : "walls ") + name +
                                             " seed " + std::to_string(seed);
                    Deposition d(o);
                    d.compute();
                    const Packing& p = d.packing();
                    ASSERT_GT(p.size(), 20u) << what;
                    EXPECT_LE(worst_overlap(p), 1e-12) << what;
                    EXPECT_TRUE(all_inside(p)) << what;
                    // Stopped by K consecutive rejections; every attempt is counted.
                    EXPECT_EQ(d.stats().last_rejections, o.max_failures) << what;
                    EXPECT_EQ(d.stats().attempts, p.size() + d.stats().discards) << what;

                    // The independent validator agrees, with the radii recomputed
                    // from the seed (the first draw of each attempt, as the pour's).
                    const double eps = 1e-6 * radii.rmin();
                    const ContactGraph g = ContactGraph::build(p, eps);
                    ValidationOptions vo;
                    vo.eps = eps;
                    vo.radii = &o.radii;
                    vo.draws_known = true;
                    vo.seed = seed;
                    vo.attempts = d.stats().attempts;
                    vo.gravity = false;
                    const ValidationReport rep = validate(p, g, vo);
                    for (const auto& c : rep.checks)
                        EXPECT_EQ(c.failures, 0u) << what << ": " << c.name << (c.examples.empty() ? "" : ": " + c.examples[0]);
                    EXPECT_TRUE(check_named(rep, "stable").not_applicable) << what;
                    EXPECT_EQ(check_named(rep, "stable").not_checked, "rsa") << what;
                    // These particles float: judged as a poured packing they are not held up.
                    vo.gravity = true;
                    EXPECT_GT(check_named(validate(p, g, vo), "stable").failures, p.size() / 2) << what;
                }
}

TEST(Rsa, CentresAreUniformWhereTheParticleFits) {
    // A sparse run (few rejections): each coordinate's mean and spread are
    // those of a uniform variable on [r, E - r] (on [0, E) when periodic).
    for (bool periodic : {false, true}) {
        DepositionOptions o;
        o.method = Method::Rsa;
        o.box = {1000.0, 500.0};
        o.box.periodic = periodic;
        o.radii = RadiusDistribution::mono(1.0);
        o.count = 20000;
        Deposition d(o);
        d.compute();
        const Packing& p = d.packing();
        ASSERT_EQ(p.size(), 20000u);
        for (int a = 0; a < 2; ++a) {
            const double lo = periodic && a == 0 ? 0.0 : 1.0;
            const double hi = (a == 0 ? 1000.0 : 500.0) - (periodic && a == 0 ? 0.0 : 1.0);
            double mean = 0.0, m2 = 0.0, mn = INFINITY, mx = -INFINITY;
            for (double c : p.coord(a)) {
                mean += c;
                mn = std::min(mn, c);
                mx = std::max(mx, c);
            }
            mean /= static_cast<double>(p.size());
            for (double c : p.coord(a)) m2 += (c - mean) * (c - mean);
            const double sd = std::sqrt(m2 / static_cast<double>(p.size()));
            const double w = hi - lo;
            EXPECT_NEAR(mean, (lo + hi) / 2, 5.0 * w / std::sqrt(12.0 * 20000.0)) << "axis " << a;
            EXPECT_NEAR(sd, w / std::sqrt(12.0), 0.01 * w) << "axis " << a;
            EXPECT_GE(mn, lo);
            EXPECT_LE(mx, hi);
            EXPECT_LT(mn, lo + 0.01 * w);
            EXPECT_GT(mx, hi - 0.01 * w);
        }
    }
}

TEST(Rsa, StopsAtTheFirstParticleThatReachesTheTarget) {
    for (int dim : {2, 3})
        for (const RadiusDistribution& radii : {RadiusDistribution::mono(1.0), RadiusDistribution::uniform(0.5, 1.0)}) {
            DepositionOptions o = rsa_options(dim, false, radii, 3);
            o.target_fraction = dim == 3 ? 0.25 : 0.4;
            Deposition d(o);
            d.compute();
            const Packing& p = d.packing();
            ASSERT_GT(p.size(), 1u);
            EXPECT_GE(p.packing_fraction(), o.target_fraction);
            EXPECT_EQ(d.stats().last_rejections < o.max_failures, true);
            Packing less = p;
            less.x.pop_back();
            less.y.pop_back();
            if (dim == 3) less.z.pop_back();
            less.r.pop_back();
            EXPECT_LT(less.packing_fraction(), o.target_fraction);
            // The same run without a target places the same particles first.
            DepositionOptions all = o;
            all.target_fraction = 0.0;
            Deposition e(all);
            e.compute();
            ASSERT_GT(e.packing().size(), p.size());
            for (std::size_t i = 0; i < p.size(); ++i) ASSERT_EQ(e.packing().x[i], p.x[i]);
        }
}

TEST(Rsa, CountStopsTooAndTheRadiusIsTheAttemptsFirstDraw) {
    DepositionOptions o = rsa_options(3, true, RadiusDistribution::uniform(0.5, 1.0), 9);
    o.count = 50;
    Deposition d(o);
    d.compute();
    ASSERT_EQ(d.packing().size(), 50u);
    // Attempt 0 never overlaps: the first particle has the radius the pour's
    // attempt 0 draws.
    EXPECT_EQ(d.packing().r[0], detail::attempt_radius(o.radii, 9, 0));
}

TEST(Rsa, ApproachesTheJammingLimitFromBelow) {
    // Measured (docs/algorithm.md): mono discs in a 100 x 100 box, K = 1e6,
    // reach 0.53..0.54; spheres in 20^3, K = 1e5, about 0.34. The jamming
    // limits: 0.5471 (2D), 0.3841 (3D).
    for (bool periodic : {false, true}) {
        DepositionOptions o;
        o.method = Method::Rsa;
        o.box = {100.0, 100.0};
        o.box.periodic = periodic;
        o.radii = RadiusDistribution::mono(1.0);
        o.max_failures = 1000000;
        Deposition d(o);
        d.compute();
        const double eta = d.packing().packing_fraction();
        EXPECT_GT(eta, 0.50) << "2D periodic " << periodic;
        EXPECT_LT(eta, 0.547) << "2D periodic " << periodic;
    }
    for (bool periodic : {false, true}) {
        DepositionOptions o;
        o.method = Method::Rsa;
        o.box.dimension = 3;
        o.box.width = o.box.depth = o.box.height = 20.0;
        o.box.periodic = periodic;
        o.radii = RadiusDistribution::mono(1.0);
        o.max_failures = 100000;
        Deposition d(o);
        d.compute();
        const double eta = d.packing().packing_fraction();
        EXPECT_GT(eta, 0.30) << "3D periodic " << periodic;
        EXPECT_LT(eta, 0.385) << "3D periodic " << periodic;
    }
}

TEST(Rsa, AHugeBoxWithAFewParticlesNeedsNoHugeGrid) {
    DepositionOptions o;
    o.method = Method::Rsa;
    o.box = {1e12, 1e12};
    o.radii = RadiusDistribution::mono(1.0);
    o.count = 10;
    Deposition d(o);
    d.compute();
    EXPECT_EQ(d.packing().size(), 10u);
    EXPECT_EQ(d.stats().discards, 0u);
}

TEST(Rsa, CliWritesAValidFolderByteIdenticalForTheSameSeed) {
    for (const std::string& box : {std::string("--width 30 --height 25 --radius 0.5:1"),
                                   std::string("--dim 3 --width 8 --height 9 --mixture 0.5:0.5,1:0.5 --periodic")}) {
        const fs::path a = scratch("same-a"), b = scratch("same-b"), c = scratch("other");
        const std::string common = "generate --method rsa " + box + " --max-failures 2000 --format both --quiet";
        ASSERT_EQ(run(common + " --seed 4 --out " + a.string()).status, 0);
        ASSERT_EQ(run(common + " --seed 4 --out " + b.string()).status, 0);
        ASSERT_EQ(run(common + " --seed 5 --out " + c.string()).status, 0);
        for (const char* f : {"particles.csv", "contacts.mtx", "particles.npy", "contacts.npy"}) {
            ASSERT_TRUE(fs::exists(a / f)) << f;
            EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
        }
        EXPECT_NE(slurp(a / "particles.csv"), slurp(c / "particles.csv"));
        nlohmann::json sa = summary(a), sb = summary(b);
        sa.erase("timings");
        sb.erase("timings");
        EXPECT_EQ(sa, sb);
        EXPECT_EQ(sa["parameters"]["method"], "rsa");
        EXPECT_TRUE(sa["parameters"]["target_fraction"].is_null());
        const auto& rsa = sa["rsa"];
        EXPECT_EQ(rsa["stopped_by"], "max_failures");
        EXPECT_EQ(rsa["last_rejections"].get<std::uint64_t>(), 2000u);
        EXPECT_EQ(rsa["attempts"], sa["attempts"]);
        EXPECT_EQ(rsa["rejections"].get<std::uint64_t>() + sa["n"].get<std::uint64_t>(),
                  sa["attempts"].get<std::uint64_t>());
        EXPECT_EQ(rsa["reached_fraction"], sa["packing_fraction"]);

        const CliResult v = run("validate " + a.string());
        EXPECT_EQ(v.status, 0) << v.out;
        EXPECT_NE(v.out.find("--    stable: not applicable (rsa)"), std::string::npos) << v.out;
        for (const char* ok : {"ok    inside", "ok    overlap", "ok    matrix", "ok    radii"})
            EXPECT_NE(v.out.find(ok), std::string::npos) << ok << "\n" << v.out;
    }
}

TEST(Rsa, CliTargetReachedAndUnreachable) {
    const fs::path d = scratch("target");
    CliResult r = run("generate --method rsa --width 40 --height 40 --radius 1 --target-fraction 0.3 --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("target 0.3 reached"), std::string::npos) << r.out;
    nlohmann::json s = summary(d);
    EXPECT_EQ(s["rsa"]["stopped_by"], "target");
    EXPECT_EQ(s["rsa"]["target_reached"], true);
    EXPECT_EQ(s["parameters"]["target_fraction"].get<double>(), 0.3);
    EXPECT_GE(s["rsa"]["reached_fraction"].get<double>(), 0.3);
    EXPECT_LT(s["rsa"]["reached_fraction"].get<double>(), 0.3 + std::numbers::pi / 1600.0 + 1e-12);

    // Above the jamming limit: no error, the run stops at K and says so.
    const fs::path u = scratch("unreachable");
    r = run("generate --method rsa --width 40 --height 40 --radius 1 --target-fraction 0.6 --max-failures 5000 --out " +
            u.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("target 0.6 not reached"), std::string::npos) << r.out;
    s = summary(u);
    EXPECT_EQ(s["rsa"]["stopped_by"], "max_failures");
    EXPECT_EQ(s["rsa"]["target_reached"], false);
    EXPECT_LT(s["packing_fraction"].get<double>(), 0.6);

    // --count as a stopping rule.
    const fs::path c = scratch("count");
    r = run("generate --method rsa --dim 3 --width 10 --height 10 --radius 1 --count 40 --quiet --out " + c.string());
    ASSERT_EQ(r.status, 0) << r.err;
    s = summary(c);
    EXPECT_EQ(s["n"], 40);
    EXPECT_EQ(s["rsa"]["stopped_by"], "count");
}

TEST(Rsa, BadInputIsOneLineExitTwoAndNoFolder) {
    const fs::path out = scratch("bad");
    pourpack::testing::expect_bad_cli_cases(
        "rsa", "generate --height 40", "--out " + out.string(),
        {
            {"--width 40 --radius 1 --method rsa --target-fraction 0", "--target-fraction must be > 0 and < 1, got 0"},
            {"--width 40 --radius 1 --method rsa --target-fraction -0.2", "got -0.2"},
            {"--width 40 --radius 1 --method rsa --target-fraction 1", "got 1"},
            {"--width 40 --radius 1 --method rsa --target-fraction 1.5", "got 1.5"},
            {"--width 40 --radius 1 --method rsa --target-fraction nan", "'nan'"},
            {"--width 40 --radius 1 --method rsa --target-fraction inf", "'inf'"},
            {"--width 40 --radius 1 --method rsa --target-fraction half", "'half'"},
            {"--width 40 --radius 1 --method rsa --target-fraction ''", "target-fraction"},
            {"--width 40 --radius 1 --target-fraction 0.3", "needs --method rsa"},
            {"--width 40 --radius 1 --method step --target-fraction 0.3", "needs --method rsa"},
            {"--width 40 --radius 1 --method rsa --neck 0.1", "neck 0.1"},
            {"--width 40 --radius 1 --method rsa --trace 3", "disc 3"},
            {"--width 40 --radius 1 --method rsa --max-failures 0", "--max-failures"},
            {"--width 40 --radius 30 --method rsa", "radius 30"},
            {"--width 40 --radius 12 --method rsa --periodic", "4 Rmax"},
            {"--width 40 --radius 1 --method rsax", "'rsax'"},
        },
        out);
    // An open top has no area to fill.
    const CliResult r = run("generate --method rsa --width 40 --radius 1 --count 10 --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--height"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Rsa, LibraryRefusesATargetWithoutRsa) {
    DepositionOptions o;
    o.target_fraction = 0.3;
    pourpack::testing::expect_input_error([&] { Deposition d(o); }, {"target", "0.3", "exact"});
    o.method = Method::Rsa;
    o.target_fraction = std::numeric_limits<double>::quiet_NaN();
    pourpack::testing::expect_input_error([&] { Deposition d(o); }, {"target fraction", "nan"});
    o.target_fraction = 1.0;
    pourpack::testing::expect_input_error([&] { Deposition d(o); }, {"target fraction", "got 1"});
    GenerateOptions g;
    g.method = "rsa";
    g.target_fraction = "0.5";
    EXPECT_EQ(make_deposition_options(g).target_fraction, 0.5);
}
