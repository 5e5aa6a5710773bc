// Radius distributions and the normal quantile. Reference values marked
// "mpmath" were computed at 40 digits with mpmath (exact double inputs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include "distributions/normal_quantile.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"
#include "pourpack/random.hpp"
#include "test_support.hpp"

using pourpack::FractionBasis;
using pourpack::InputError;
using pourpack::RadiusDistribution;
using pourpack::SplitMix64;
using pourpack::detail::normal_ccdf;
using pourpack::detail::normal_cdf;
using pourpack::detail::normal_quantile;
using Kind = RadiusDistribution::Kind;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Helpers ------------------------------------------------------------------

// Phi^-1(p) refined by Newton's method in long double on erfcl: an
// independent reference (it only shares the starting point with AS241).
long double reference_quantile(double p) {
    const long double sqrt2 = std::sqrt(2.0L);
    const long double inv_sqrt_2pi = 0.398942280401432677939946059934381868L;
    const bool upper = p > 0.5;
    const long double target = upper ? 1.0L - static_cast<long double>(p) : static_cast<long double>(p);
    long double x = upper ? -static_cast<long double>(normal_quantile(p)) : normal_quantile(p);
    // Solve Phi(x) = target for the lower-tail x (x <= 0 up to rounding).
    for (int it = 0; it < 6; ++it) {
        const long double f = 0.5L * std::erfc(-x / sqrt2) - target;
        const long double d = inv_sqrt_2pi * std::exp(-0.5L * x * x);
        x -= f / d;
    }
    return upper ? -x : x;
}

// One sample per draw of a SplitMix64 stream.
std::vector<double> draw(const RadiusDistribution& d, std::uint64_t seed, int n) {
    SplitMix64 g(seed);
    std::vector<double> out(static_cast<std::size_t>(n));
    for (double& r : out) r = d.sample(g.uniform());
    return out;
}

// Kolmogorov-Smirnov distance between the samples and d.cdf(). Works for
// discrete distributions too: at each distinct value v it compares both
// F_n(v) with F(v) and F_n(v-) with F(v-).
double ks_distance(std::vector<double> x, const RadiusDistribution& d) {
    std::sort(x.begin(), x.end());
    const double n = static_cast<double>(x.size());
    double dist = 0.0;
    for (std::size_t i = 0; i < x.size();) {
        std::size_t j = i;
        while (j < x.size() && x[j] == x[i]) ++j;
        const double f = d.cdf(x[i]);
        const double f_below = d.cdf(std::nextafter(x[i], -kInf));
        dist = std::max({dist, std::fabs(static_cast<double>(j) / n - f),
                         std::fabs(static_cast<double>(i) / n - f_below)});
        i = j;
    }
    return dist;
}

struct Named {
    std::string name;
    RadiusDistribution dist;
};

// One or more of every kind, including the upper-tail (a > 0) paths of the
// normal and log-normal and curves with flat stretches.
std::vector<Named> all_kinds() {
    return {
        {"mono", RadiusDistribution::mono(7)},
        {"uniform", RadiusDistribution::uniform(3, 7)},
        {"mixture_number", RadiusDistribution::mixture({3.5, 7}, {0.7, 0.3})},
        {"mixture_area", RadiusDistribution::mixture({7, 3.5, 5}, {0.3, 0.5, 0.2}, FractionBasis::Area)},
        {"mixture_zero_fraction", RadiusDistribution::mixture({2, 3, 4, 6}, {0, 1, 0, 2})},
        {"normal", RadiusDistribution::normal(5, 1, 3, 7)},
        {"normal_upper_tail", RadiusDistribution::normal(5, 0.5, 8, 9)},
        {"normal_negative_mean", RadiusDistribution::normal(-1, 2, 0.5, 3)},
        {"lognormal", RadiusDistribution::lognormal(5, 0.3, 3, 7)},
        {"lognormal_upper_tail", RadiusDistribution::lognormal(5, 0.3, 8, 9)},
        {"lognormal_wide", RadiusDistribution::lognormal(1, 2, 0.01, 100)},
        {"tabulated_number", RadiusDistribution::tabulated({1, 2, 3, 5, 6}, {0, 0.2, 0.2, 1, 1})},
        {"tabulated_area",
         RadiusDistribution::tabulated({1, 2, 3, 5}, {10, 30, 30, 110}, FractionBasis::Area)},
    };
}

using pourpack::testing::expect_input_error;

class TempFile {
public:
    explicit TempFile(const std::string& content) {
        static int counter = 0;
        path_ = (std::filesystem::temp_directory_path() /
                 ("pourpack_sieve_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".csv"))
                    .string();
        std::ofstream(path_) << content;
    }
    ~TempFile() { std::remove(path_.c_str()); }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

}  // namespace

// ---- Normal quantile ----------------------------------------------------------

TEST(NormalQuantile, KnownValues) {
    struct Case {
        double p;
        double x;  // mpmath
    };
    const Case cases[] = {
        {0.975, 1.9599639845400538556},     {0.6, 0.25334710313579974132},
        {0.9, 1.2815515655446005935},       {0.1, -1.2815515655446004353},
        {0.025, -1.9599639845400542118},    {0.075, -1.4395314709384559349},
        {0.925, 1.4395314709384562291},     {1e-5, -4.2648907939228246102},
        {1e-10, -6.3613409024040561991},    {1.3e-11, -6.6676114565107408347},
        {1e-20, -9.2623400897984075796},    {1e-50, -14.933337534788488981},
        {1e-100, -21.273453560965324294},   {1e-300, -37.047096299361199237},
        {5e-324, -38.467405617144346251},   {0.999, 3.0902323061678132778},
        {1 - 1e-10, 6.3613408896974218642}, {1 - 0x1.0p-53, 8.2095361516013868556},
    };
    for (const auto& c : cases) EXPECT_NEAR(normal_quantile(c.p), c.x, 4e-16 * std::fabs(c.x)) << "p=" << c.p;
    EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-15);
    EXPECT_EQ(normal_quantile(0.5), 0.0);
}

TEST(NormalQuantile, EdgesAndSymmetry) {
    EXPECT_EQ(normal_quantile(0.0), -kInf);
    EXPECT_EQ(normal_quantile(-0.1), -kInf);
    EXPECT_EQ(normal_quantile(1.0), kInf);
    EXPECT_EQ(normal_quantile(1.5), kInf);
    EXPECT_TRUE(std::isnan(normal_quantile(kNaN)));
    for (double p = 0.001; p < 0.5; p += 0.00731)
        EXPECT_NEAR(normal_quantile(1 - p), -normal_quantile(p), 1e-15 * (1 + std::fabs(normal_quantile(p))));
}

TEST(NormalQuantile, MatchesNewtonReference) {
    // Lower half, log-spaced from 1e-300 to 0.5, and the upper half.
    double worst = 0.0;
    for (double lg = -300.0; lg < std::log10(0.5); lg += 0.0137) {
        const double p = std::pow(10.0, lg);
        for (const double q : {p, 1.0 - p}) {
            if (q <= 0.0 || q >= 1.0) continue;
            const long double ref = reference_quantile(q);
            const double err = static_cast<double>(std::fabs((normal_quantile(q) - ref) / ref));
            worst = std::max(worst, err);
        }
    }
    for (double p = 0.0005; p < 1.0; p += 0.000937) {
        const long double ref = reference_quantile(p);
        if (std::fabs(ref) < 1e-3L) continue;
        worst = std::max(worst, static_cast<double>(std::fabs((normal_quantile(p) - ref) / ref)));
    }
    EXPECT_LT(worst, 1.5e-15);  // AS241 reaches about 4 ulps near p = 1e-174
}

TEST(NormalQuantile, RoundTripThroughCdf) {
    // Phi(Phi^-1(p)) = p; the tolerance grows like x^2 because Phi amplifies
    // the relative error of its argument by x^2 in the tails.
    for (double lg = -300.0; lg <= -0.302; lg += 0.011) {
        const double p = std::pow(10.0, lg);
        const double x = normal_quantile(p);
        EXPECT_NEAR(normal_cdf(x), p, p * 2e-15 * (1 + x * x)) << "p=" << p;
        // Upper tail through the complementary side.
        EXPECT_NEAR(normal_ccdf(-x), p, p * 2e-15 * (1 + x * x)) << "q=" << p;
    }
    // Upper half down to the last double below 1 (1 - 1.1e-16).
    for (double tail = 0.5; tail >= 1e-16; tail /= 1.37) {
        const double p = 1 - tail;
        const double x = normal_quantile(p);
        EXPECT_NEAR(normal_cdf(x), p, 2e-16) << "p=" << p;
    }
}

TEST(NormalCdf, KnownValues) {
    // mpmath. Rounding x / sqrt(2) costs a relative error of about x^2 ulps
    // in the tails, hence the growing tolerance.
    const auto tol = [](double x, double p) { return 4e-16 * (1 + x * x) * p; };
    EXPECT_EQ(normal_cdf(0), 0.5);
    EXPECT_EQ(normal_ccdf(0), 0.5);
    EXPECT_NEAR(normal_cdf(-1), 0.15865525393145705141, tol(1, 0.159));
    EXPECT_NEAR(normal_cdf(1.96), 0.97500210485177956379, 2e-16);
    EXPECT_NEAR(normal_ccdf(10), 7.619853024160526066e-24, tol(10, 7.62e-24));
    EXPECT_NEAR(normal_cdf(-37.5), 4.6053530095819548438e-308, tol(37.5, 4.61e-308));
    EXPECT_NEAR(normal_ccdf(-1), 1 - 0.15865525393145705141, 2e-16);
}

// ---- Sampling -------------------------------------------------------------------

TEST(RadiusDistribution, SampleMonotoneAndInRangeForEveryKind) {
    for (const auto& [name, d] : all_kinds()) {
        SCOPED_TRACE(name);
        std::vector<double> us = {0.0, 1e-300, 1e-17, 0x1.0p-53, 1e-12};
        for (int i = 1; i < 200000; ++i) us.push_back(i / 200000.0);
        for (const double u : {1 - 1e-12, 1 - 0x1.0p-52, std::nextafter(1.0, 0.0)}) us.push_back(u);
        double prev = -kInf;
        for (const double u : us) {
            const double r = d.sample(u);
            ASSERT_GE(r, d.rmin()) << "u=" << u;
            ASSERT_LE(r, d.rmax()) << "u=" << u;
            ASSERT_GE(r, prev) << "u=" << u;
            prev = r;
        }
        // The ends of the range are reached.
        EXPECT_NEAR(d.sample(0.0), d.rmin(), 1e-9 * d.rmax());
        EXPECT_NEAR(d.sample(std::nextafter(1.0, 0.0)), d.rmax(), 1e-6 * d.rmax());
    }
}

TEST(RadiusDistribution, PiecewiseSampleIsExactlyMonotoneUlpByUlp) {
    // Mixtures and tabulated curves are exactly monotone, also across bins.
    const RadiusDistribution dists[] = {
        RadiusDistribution::uniform(3, 7),
        RadiusDistribution::mixture({3.5, 7}, {0.7, 0.3}),
        RadiusDistribution::tabulated({1, 2, 3, 5}, {0, 0.2, 0.2, 1}),
        RadiusDistribution::tabulated({1, 2, 3, 5}, {0, 0.2, 0.5, 1}, FractionBasis::Area),
    };
    for (const auto& d : dists) {
        SCOPED_TRACE(d.describe());
        for (const double centre : {0.2, 0.5, 0.7, d.cdf(2.0), d.cdf(3.0)}) {
            double u = centre;
            for (int i = 0; i < 5000; ++i) u = std::nextafter(u, 0.0);
            double prev = d.sample(u);
            for (int i = 0; i < 10000; ++i) {
                u = std::nextafter(u, 1.0);
                const double r = d.sample(u);
                ASSERT_GE(r, prev) << "u=" << u;
                prev = r;
            }
        }
    }
}

TEST(RadiusDistribution, NormalSampleMonotoneUpToRounding) {
    // AS241 is a rational approximation evaluated in floating point: for u a
    // few ulps apart the result may step back by rounding noise (an ulp or
    // two), never by more. Scan consecutive 53-bit grid points of u around
    // the places where the approximation switches branches.
    const auto d = RadiusDistribution::normal(5, 1, 1, 9);
    const double a = -4, b = 4;
    const double pa = normal_cdf(a), z = normal_cdf(b) - pa;
    for (const double p_switch : {0.075, 0.925, std::exp(-25.0)}) {
        const double centre = (p_switch - pa) / z;
        if (centre <= 0 || centre >= 1) continue;
        double prev = d.sample(centre - 2000 * 0x1.0p-53);
        for (int i = -1999; i < 2000; ++i) {
            const double r = d.sample(centre + i * 0x1.0p-53);
            ASSERT_GE(r, prev - 4 * std::numeric_limits<double>::epsilon() * prev);
            prev = std::max(prev, r);
        }
    }
}

TEST(RadiusDistribution, SampleIsDeterministicAndExact) {
    const auto u = RadiusDistribution::uniform(3, 7);
    EXPECT_EQ(u.sample(0.25), 4.0);
    EXPECT_EQ(u.sample(0.0), 3.0);
    const auto m = RadiusDistribution::mixture({3.5, 7}, {0.7, 0.3});
    EXPECT_EQ(m.sample(0.0), 3.5);
    EXPECT_EQ(m.sample(0.69), 3.5);
    EXPECT_EQ(m.sample(0.7), 7.0);  // first k with u < cum[k]
    EXPECT_EQ(m.sample(0.71), 7.0);
    EXPECT_EQ(m.sample(std::nextafter(1.0, 0.0)), 7.0);
    EXPECT_EQ(RadiusDistribution::mono(7).sample(0.123), 7.0);
    // Out-of-range u is pulled into [0, 1].
    EXPECT_EQ(u.sample(-0.5), 3.0);
    EXPECT_EQ(u.sample(kNaN), 3.0);
    EXPECT_EQ(u.sample(2.0), 7.0);
}

TEST(RadiusDistribution, TruncatedNormalTailIsAccurate) {
    // a = 6.5 standard deviations: Phi(a) = 1 - 4e-11 leaves only ~5 digits
    // on the lower side, so this fails unless the upper tail is used.
    const auto d = RadiusDistribution::normal(1, 0.1, 1.65, 2);
    const double ref[][2] = {// mpmath
                             {0.3, 1.6553446696099379532},
                             {0.5, 1.6603486066310303034},
                             {0.9, 1.6837975709107213526},
                             {0.999, 1.7469794736982016874}};
    for (const auto& [u, r] : ref) EXPECT_NEAR(d.sample(u), r, 1e-13 * r) << "u=" << u;
    EXPECT_NEAR(d.cdf(1.7), 0.96813216240500051012, 1e-12);

    const auto ln = RadiusDistribution::lognormal(1, 0.1, 1.9, 2.2);  // a = 6.42
    const double ref_ln[][2] = {// mpmath
                                {0.3, 1.9103047745046730297},
                                {0.5, 1.9200014095183334511},
                                {0.9, 1.966075471946506932}};
    for (const auto& [u, r] : ref_ln) EXPECT_NEAR(ln.sample(u), r, 1e-13 * r) << "u=" << u;
}

TEST(RadiusDistribution, NarrowTruncationIsMonotoneAndAccurate) {
    // A range 1.3e-10 sd wide, 2.6 sd into the upper tail (found by the
    // radius_option fuzzer): the erfc differences keep only ~6 digits there
    // and the quantile's rounding noise exceeded the spread, so sample(0.999999)
    // came out above sample(1 - 1e-16).
    const auto d = RadiusDistribution::lognormal(0.021396718554798078, 2.2357154077762784, 7.569021971531429,
                                                 7.569021973774645);
    // mpmath, 50 digits, the root of the exact truncated CDF, for the
    // doubles nearest the decimal parameters
    const double ref[][2] = {{0.25, 7.5690219720922329304}, {0.5, 7.5690219726530370002}, {0.9, 7.569021973550323512}};
    for (const auto& [u, r] : ref) EXPECT_NEAR(d.sample(u), r, 1e-14 * r) << "u=" << u;
    EXPECT_NEAR(d.cdf(7.5690219725), 0.43177780504468015299, 1e-9);
    double prev = d.rmin();
    for (const double u : {0.0, 1e-9, 0.5, 0.999999, 0.9999999999999999}) {
        EXPECT_GE(d.sample(u), prev) << "u=" << u;
        prev = d.sample(u);
    }
    // The mirror image (mass piling up towards rmax) and a range centred on
    // the mean (no tilt at all) as well.
    const auto below = RadiusDistribution::normal(10, 1, 7.0, 7.0 + 1e-9);
    const auto centred = RadiusDistribution::normal(10, 1, 10.0 - 1e-9, 10.0 + 1e-9);
    for (const auto* n : {&below, &centred}) {
        double last = n->rmin();
        for (int k = 0; k <= 1000; ++k) {
            const double r = n->sample(k / 1000.0 * 0.9999999999999999);
            ASSERT_GE(r, last);
            last = r;
        }
        const double mid = 0.5 * (n->rmin() + n->rmax());
        EXPECT_NEAR(n->sample(0.5), mid, 1e-6 * (n->rmax() - n->rmin()));
        EXPECT_NEAR(n->cdf(mid), 0.5, 1e-5);
    }
}

TEST(RadiusDistribution, KolmogorovSmirnovAgainstCdfForEveryKind) {
    const int n = 100000;
    // sqrt(n) D above 1.95 has probability 0.001 for a continuous law (less
    // for a discrete one).
    const double critical = 1.95 / std::sqrt(static_cast<double>(n));
    std::uint64_t seed = 12345;
    for (const auto& [name, d] : all_kinds()) {
        const double dist = ks_distance(draw(d, seed++, n), d);
        EXPECT_LT(dist, critical) << name;
    }
}

TEST(RadiusDistribution, KolmogorovSmirnovDetectsAWrongLaw) {
    // The test above can fail: samples of one law against another's CDF.
    const auto d = RadiusDistribution::normal(5, 1, 3, 7);
    const auto other = RadiusDistribution::normal(5.03, 1, 3, 7);
    EXPECT_GT(ks_distance(draw(other, 7, 100000), d), 1.95 / std::sqrt(100000.0));
}

// ---- CDF and moments -----------------------------------------------------------------

TEST(RadiusDistribution, CdfValues) {
    const auto mono = RadiusDistribution::mono(7);
    EXPECT_EQ(mono.cdf(6.999), 0.0);
    EXPECT_EQ(mono.cdf(7), 1.0);

    const auto u = RadiusDistribution::uniform(3, 7);
    EXPECT_EQ(u.cdf(2), 0.0);
    EXPECT_DOUBLE_EQ(u.cdf(4), 0.25);
    EXPECT_EQ(u.cdf(8), 1.0);

    // Area basis: number shares ~ f / r^2 = 0.5/12.25, 0.2/25, 0.3/49.
    const auto m = RadiusDistribution::mixture({7, 3.5, 5}, {0.3, 0.5, 0.2}, FractionBasis::Area);
    const double w1 = 0.5 / 12.25, w2 = 0.2 / 25, w3 = 0.3 / 49, t = w1 + w2 + w3;
    EXPECT_DOUBLE_EQ(m.cdf(3.5), w1 / t);
    EXPECT_DOUBLE_EQ(m.cdf(4.9), w1 / t);
    EXPECT_DOUBLE_EQ(m.cdf(5), (w1 + w2) / t);
    EXPECT_EQ(m.cdf(3.4), 0.0);
    EXPECT_EQ(m.cdf(7), 1.0);

    EXPECT_NEAR(RadiusDistribution::normal(5, 1, 3, 7).cdf(4), 0.14238361399454696203, 1e-15);  // mpmath
    EXPECT_NEAR(RadiusDistribution::lognormal(5, 0.3, 3, 7).cdf(4), 0.22334715959675827898, 1e-15);

    // Number curve: linear inside a bin.
    const auto tn = RadiusDistribution::tabulated({1, 2, 3, 5}, {0, 0.2, 0.2, 1});
    EXPECT_DOUBLE_EQ(tn.cdf(1.5), 0.1);
    EXPECT_DOUBLE_EQ(tn.cdf(2.5), 0.2);
    EXPECT_DOUBLE_EQ(tn.cdf(4), 0.6);

    // Area curve, bins [1,2] and [2,4] with area shares 0.5 and 0.5: number
    // masses ~ 0.5/2 and 0.5/8, i.e. 0.8 and 0.2; inside [2,4] the number CDF
    // goes as (1/2 - 1/R) / (1/2 - 1/4).
    const auto ta = RadiusDistribution::tabulated({1, 2, 4}, {0, 50, 100}, FractionBasis::Area);
    EXPECT_DOUBLE_EQ(ta.cdf(2), 0.8);
    EXPECT_DOUBLE_EQ(ta.cdf(3), 0.8 + 0.2 * (0.5 - 1.0 / 3) / 0.25);
    EXPECT_DOUBLE_EQ(ta.cdf(1.5), 0.8 * (1 - 1 / 1.5) / 0.5);
    EXPECT_DOUBLE_EQ(ta.sample(0.9), 1 / (0.5 - 0.5 * 0.25));
}

TEST(RadiusDistribution, MomentsMatchReferences) {
    struct Case {
        RadiusDistribution d;
        double mean, mean_square;
    };
    const double w1 = 0.5 / 12.25, w2 = 0.2 / 25, w3 = 0.3 / 49, t = w1 + w2 + w3;
    const Case cases[] = {
        {RadiusDistribution::mono(7), 7, 49},
        {RadiusDistribution::uniform(3, 7), 5, 79.0 / 3},
        {RadiusDistribution::mixture({3.5, 7}, {0.7, 0.3}), 0.7 * 3.5 + 0.3 * 7, 0.7 * 12.25 + 0.3 * 49},
        {RadiusDistribution::mixture({7, 3.5, 5}, {0.3, 0.5, 0.2}, FractionBasis::Area),
         (3.5 * w1 + 5 * w2 + 7 * w3) / t, (12.25 * w1 + 25 * w2 + 49 * w3) / t},
        // mpmath
        {RadiusDistribution::normal(5, 1, 3, 7), 5.0, 25.773741303549923247},
        {RadiusDistribution::normal(5, 1, 6, 9), 6.5245960921622644572, 42.768025923070105001},
        {RadiusDistribution::normal(5, 0.5, 8, 9), 8.0792406834199797337, 65.280126323980546131},
        {RadiusDistribution::normal(5, 100, 3, 7), 5.0, 26.333262223576755694},
        {RadiusDistribution::normal(-1, 2, 0.5, 3), 1.424463754429709129, 2.4636631933658064231},
        {RadiusDistribution::lognormal(5, 0.3, 3, 7), 4.8944358949403679037, 24.983560839998558657},
        {RadiusDistribution::lognormal(5, 0.3, 8, 9), 8.4333163565776827635, 71.201341306719345295},
        {RadiusDistribution::lognormal(1, 2, 0.01, 100), 4.6725373190874557708, 136.48146834090372172},
        {RadiusDistribution::lognormal(5, 1e-3, 5, 5.001), 5.000498319221952519, 25.004983523762187635},
        // Number bins: [1,2] mass 0.2, [3,5] mass 0.8 (uniform inside).
        {RadiusDistribution::tabulated({1, 2, 3, 5}, {0, 0.2, 0.2, 1}), 0.2 * 1.5 + 0.8 * 4,
         0.2 * 7.0 / 3 + 0.8 * 49.0 / 3},
        // Area bins [1,2], [2,4], number masses 0.8, 0.2; density ~ 1/R^2
        // gives bin mean a b ln(b/a) / (b - a) and mean square a b.
        {RadiusDistribution::tabulated({1, 2, 4}, {0, 0.5, 1}, FractionBasis::Area),
         0.8 * 2 * std::log(2.0) + 0.2 * 4 * std::log(2.0), 0.8 * 2 + 0.2 * 8},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.d.describe());
        EXPECT_NEAR(c.d.mean(), c.mean, 1e-12 * c.mean);
        EXPECT_NEAR(c.d.mean_square(), c.mean_square, 1e-12 * c.mean_square);
    }
}

TEST(RadiusDistribution, SampleMomentsMatchForEveryKind) {
    const int n = 100000;
    for (const auto& [name, d] : all_kinds()) {
        const auto x = draw(d, 777, n);
        double s = 0.0, s2 = 0.0;
        for (const double r : x) {
            s += r;
            s2 += r * r;
        }
        const double var = d.mean_square() - d.mean() * d.mean();
        EXPECT_GE(var, -1e-9 * d.mean_square()) << name;
        EXPECT_NEAR(s / n, d.mean(), 5 * std::sqrt(std::max(var, 0.0) / n) + 1e-12) << name;
    }
}

// ---- Mixtures ------------------------------------------------------------------------

TEST(Mixture, AreaBasisGivesRequestedAreaFractions) {
    const std::vector<double> radii = {3, 5, 7};
    const std::vector<double> area_share = {0.2, 0.3, 0.5};
    const auto d = RadiusDistribution::mixture(radii, area_share, FractionBasis::Area);
    std::vector<double> area(3, 0.0);
    double total = 0.0;
    for (const double r : draw(d, 2024, 100000)) {
        const auto k = static_cast<std::size_t>(std::find(radii.begin(), radii.end(), r) - radii.begin());
        ASSERT_LT(k, 3u) << "drew a radius not in the mixture: " << r;
        area[k] += r * r;
        total += r * r;
    }
    // The standard error of each share is below 0.003 here; a number-basis
    // mixture would give shares 0.04, 0.14, 0.82.
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(area[k] / total, area_share[k], 0.012) << radii[k];
}

TEST(Mixture, NumberBasisFractionsAndOrdering) {
    const auto d = RadiusDistribution::mixture({7, 3.5}, {3, 7});  // unnormalised, unsorted
    EXPECT_EQ(d.kind(), Kind::Mixture);
    EXPECT_EQ(d.rmin(), 3.5);
    EXPECT_EQ(d.rmax(), 7);
    EXPECT_FALSE(d.is_monodisperse());
    EXPECT_DOUBLE_EQ(d.cdf(3.5), 0.7);
    int small = 0;
    for (const double r : draw(d, 5, 100000)) small += r == 3.5;
    EXPECT_NEAR(small / 100000.0, 0.7, 5 * std::sqrt(0.21 / 100000));
}

TEST(Mixture, OneRadiusIsMonodisperseAndZeroFractionsAreNeverDrawn) {
    const auto one = RadiusDistribution::mixture({4}, {2});
    EXPECT_TRUE(one.is_monodisperse());
    EXPECT_EQ(one.sample(0.3), 4.0);
    EXPECT_EQ(one.mean(), 4.0);

    const auto d = RadiusDistribution::mixture({2, 3, 4, 6}, {0, 1, 0, 2});
    EXPECT_EQ(d.rmin(), 3);
    EXPECT_EQ(d.rmax(), 6);
    for (const double r : draw(d, 11, 20000)) ASSERT_TRUE(r == 3 || r == 6) << r;
    EXPECT_TRUE(RadiusDistribution::mixture({2, 5}, {0, 1}).is_monodisperse());
}

// ---- Tabulated curves ----------------------------------------------------------------

TEST(Tabulated, FlatEndsAreTrimmedAndNeverSampled) {
    const auto d = RadiusDistribution::tabulated({1, 2, 3, 5, 6}, {0.1, 0.1, 0.3, 0.5, 0.5});
    EXPECT_EQ(d.rmin(), 2);
    EXPECT_EQ(d.rmax(), 5);
    EXPECT_DOUBLE_EQ(d.cdf(3), 0.5);
    for (const double r : draw(d, 3, 20000)) {
        ASSERT_GE(r, 2);
        ASSERT_LE(r, 5);
    }
    EXPECT_EQ(d.describe(), "tabulated:5:number");
}

TEST(Tabulated, AreaBasisGivesRequestedAreaPerBin) {
    const std::vector<double> radii = {1, 2, 3, 5};
    const std::vector<double> cum = {0, 0.25, 0.25, 1};  // area shares 0.25, 0, 0.75
    const auto d = RadiusDistribution::tabulated(radii, cum, FractionBasis::Area);
    std::vector<double> area(3, 0.0);
    double total = 0.0;
    for (const double r : draw(d, 99, 200000)) {
        const std::size_t k = r < 2 ? 0 : (r < 3 ? 1 : 2);
        area[k] += r * r;
        total += r * r;
    }
    EXPECT_NEAR(area[0] / total, 0.25, 0.01);
    EXPECT_EQ(area[1], 0.0);
    EXPECT_NEAR(area[2] / total, 0.75, 0.01);
    // A number-basis reading of the same curve differs clearly.
    const auto n = RadiusDistribution::tabulated(radii, cum);
    EXPECT_GT(std::fabs(n.cdf(2) - d.cdf(2)), 0.2);
}

// ---- Sieve files -------------------------------------------------------------------

TEST(SieveFile, ParsesHeaderCommentsBlankLinesAndPercent) {
    const TempFile f(
        "radius (mm),passing %\n"
        "# from the lab sheet\n"
        "\n"
        "1,10\r\n"
        "  2 , 30\n"
        "   # indented comment\n"
        "3,30\n"
        "5,+100\n");
    const auto d = RadiusDistribution::from_sieve_file(f.path());
    const auto ref = RadiusDistribution::tabulated({1, 2, 3, 5}, {0.1, 0.3, 0.3, 1.0});
    EXPECT_EQ(d.kind(), Kind::Tabulated);
    EXPECT_EQ(d.describe(), "tabulated:4:number");
    EXPECT_EQ(d.rmin(), 1);
    EXPECT_EQ(d.rmax(), 5);
    // (C - C0) / (Clast - C0): 1 -> 0, 2 -> 20/90, 3 -> 20/90.
    for (const double r : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0}) {
        EXPECT_DOUBLE_EQ(d.cdf(r), ref.cdf(r)) << r;
    }
    EXPECT_DOUBLE_EQ(d.cdf(2), 20.0 / 90);
}

TEST(SieveFile, FractionsWithoutHeaderAndOtherSeparators) {
    const TempFile f("0.5;0\n1.0;0.25\n2\t1\n");
    const auto d = RadiusDistribution::from_sieve_file(f.path(), FractionBasis::Area);
    EXPECT_EQ(d.describe(), "tabulated:3:area");
    const auto ref = RadiusDistribution::tabulated({0.5, 1, 2}, {0, 0.25, 1}, FractionBasis::Area);
    for (const double r : {0.6, 1.0, 1.5}) EXPECT_DOUBLE_EQ(d.cdf(r), ref.cdf(r));
    EXPECT_DOUBLE_EQ(d.mean(), ref.mean());
}

TEST(SieveFile, BadFilesAreRejectedWithPathAndLine) {
    {
        const TempFile f("radius,cum\n1,0\n3,0.5\n2.5,0.7\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); },
                           {"sieve file '" + f.path() + "' line 4: radius not increasing (2.5 after 3)"});
    }
    {
        const TempFile f("1,0\n2,0.5\n3,0.4\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); },
                           {f.path(), "line 3", "0.4 after 0.5"});
    }
    {
        const TempFile f("r,c\n1,0\n2,abc\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); },
                           {f.path(), "line 3", "abc"});
    }
    {
        const TempFile f("1,0\nxyz,0.5\n");  // a header only on the first line
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); }, {"line 2", "xyz"});
    }
    {
        const TempFile f("1,0,7\n2,1\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); }, {"line 1", "got 3"});
    }
    {
        const TempFile f("1,0\n-2,1\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); }, {"line 2", "-2"});
    }
    {
        const TempFile f("1,0\n2,nan\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); }, {"line 2", "nan"});
    }
    {
        const TempFile f("1,0\n2,120\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); }, {f.path(), "120"});
    }
    {
        const TempFile f("# only a comment\nradius,cumulative\n3,0.5\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); },
                           {f.path(), "at least 2 points, got 1"});
    }
    {
        const TempFile f("1,0.5\n2,0.5\n");
        expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(f.path()); },
                           {f.path(), "end above its start (0.5 to 0.5)"});
    }
    const std::string missing = "/nonexistent/dir/sieve.csv";
    expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(missing); }, {"'" + missing + "'"});
    const std::string dir = std::filesystem::temp_directory_path().string();
    expect_input_error([&] { (void)RadiusDistribution::from_sieve_file(dir); }, {dir, "directory"});
}

// ---- Rejections --------------------------------------------------------------------

TEST(RadiusDistribution, RejectsBadParametersNamingTheValue) {
    using D = RadiusDistribution;
    // mono
    expect_input_error([] { (void)D::mono(-3); }, {"radius must be > 0, got -3"});
    expect_input_error([] { (void)D::mono(0); }, {"radius", "got 0"});
    expect_input_error([] { (void)D::mono(kNaN); }, {"radius", "nan"});
    expect_input_error([] { (void)D::mono(kInf); }, {"radius", "inf"});
    // uniform
    expect_input_error([] { (void)D::uniform(7, 3); }, {"Rmin > Rmax: 7 > 3"});
    expect_input_error([] { (void)D::uniform(-1, 3); }, {"Rmin", "-1"});
    expect_input_error([] { (void)D::uniform(1, kInf); }, {"Rmax", "inf"});
    expect_input_error([] { (void)D::uniform(kNaN, 3); }, {"Rmin", "nan"});
    // mixture
    expect_input_error([] { (void)D::mixture({}, {}); }, {"empty"});
    expect_input_error([] { (void)D::mixture({3}, {0.5, 0.5}); }, {"1 radii but 2 fractions"});
    expect_input_error([] { (void)D::mixture({3, 7}, {0.5, -0.2}); }, {"mixture fraction must be >= 0, got -0.2"});
    expect_input_error([] { (void)D::mixture({3, 7}, {0, 0}); }, {"all zero"});
    expect_input_error([] { (void)D::mixture({3, 7, 3}, {1, 1, 1}); }, {"radius 3 given twice"});
    expect_input_error([] { (void)D::mixture({-3, 7}, {1, 1}); }, {"-3"});
    expect_input_error([] { (void)D::mixture({3, kNaN}, {1, 1}); }, {"nan"});
    expect_input_error([] { (void)D::mixture({3, 7}, {1, kInf}); }, {"fraction", "inf"});
    // normal
    expect_input_error([] { (void)D::normal(5, 0, 3, 7); }, {"sd must be > 0, got 0"});
    expect_input_error([] { (void)D::normal(5, -1, 3, 7); }, {"sd", "-1"});
    expect_input_error([] { (void)D::normal(kNaN, 1, 3, 7); }, {"mean", "nan"});
    expect_input_error([] { (void)D::normal(5, 1, 7, 3); }, {"Rmin > Rmax: 7 > 3"});
    expect_input_error([] { (void)D::normal(5, 1, -1, 7); }, {"Rmin", "-1"});
    expect_input_error([] { (void)D::normal(5, 1, 3, kInf); }, {"Rmax", "inf"});
    expect_input_error([] { (void)D::normal(5, 0.1, 7, 8); }, {"[7, 8]", "almost no probability"});
    expect_input_error([] { (void)D::normal(5, 1, 5, 5); }, {"[5, 5]"});
    // lognormal
    expect_input_error([] { (void)D::lognormal(-5, 0.3, 3, 7); }, {"median", "-5"});
    expect_input_error([] { (void)D::lognormal(5, 0, 3, 7); }, {"sigma must be > 0, got 0"});
    expect_input_error([] { (void)D::lognormal(5, 0.3, 0, 7); }, {"Rmin", "got 0"});
    expect_input_error([] { (void)D::lognormal(5, 0.3, 9, 8); }, {"9 > 8"});
    expect_input_error([] { (void)D::lognormal(5, 0.01, 8, 9); }, {"[8, 9]", "almost no probability"});
    // tabulated
    expect_input_error([] { (void)D::tabulated({1}, {0}); }, {"at least 2 points, got 1"});
    expect_input_error([] { (void)D::tabulated({1, 2}, {0}); }, {"2 radii but 1 cumulative"});
    expect_input_error([] { (void)D::tabulated({1, 1}, {0, 1}); }, {"not increasing (1 after 1)"});
    expect_input_error([] { (void)D::tabulated({2, 1}, {0, 1}); }, {"not increasing (1 after 2)"});
    expect_input_error([] { (void)D::tabulated({1, 2, 3}, {0, 0.5, 0.4}); }, {"decreasing (0.4 after 0.5)"});
    expect_input_error([] { (void)D::tabulated({1, 2}, {0.5, 0.5}); }, {"end above its start (0.5 to 0.5)"});
    expect_input_error([] { (void)D::tabulated({1, 2}, {0, kNaN}); }, {"nan"});
    expect_input_error([] { (void)D::tabulated({-1, 2}, {0, 1}); }, {"-1"});
    expect_input_error([] { (void)D::tabulated({1, 2}, {-0.1, 1}); }, {"-0.1"});
}

// ---- Descriptions ------------------------------------------------------------------

TEST(RadiusDistribution, DescribeAndKinds) {
    EXPECT_EQ(RadiusDistribution::mono(7).describe(), "mono:7");
    EXPECT_EQ(RadiusDistribution::uniform(3, 7).describe(), "uniform:3:7");
    EXPECT_EQ(RadiusDistribution::uniform(2.5, 7.25).describe(), "uniform:2.5:7.25");
    EXPECT_EQ(RadiusDistribution::mixture({3.5, 7}, {0.7, 0.3}).describe(), "mixture:3.5:0.7,7:0.3:number");
    EXPECT_EQ(RadiusDistribution::mixture({7, 3.5}, {3, 7}, FractionBasis::Area).describe(),
              "mixture:3.5:7,7:3:area");
    EXPECT_EQ(RadiusDistribution::normal(5, 1, 3, 7).describe(), "normal:5:1:3:7");
    EXPECT_EQ(RadiusDistribution::lognormal(5, 0.3, 3, 7).describe(), "lognormal:5:0.3:3:7");
    EXPECT_EQ(RadiusDistribution::tabulated({1, 2, 3}, {0, 0.5, 1}, FractionBasis::Area).describe(),
              "tabulated:3:area");
    EXPECT_EQ(RadiusDistribution::mono(0.1).describe(), "mono:0.1");  // shortest round trip

    const auto same = RadiusDistribution::uniform(4, 4);  // degenerate range: monodisperse
    EXPECT_EQ(same.kind(), Kind::Mono);
    EXPECT_TRUE(same.is_monodisperse());
    EXPECT_EQ(same.sample(0.7), 4.0);
    EXPECT_EQ(same.describe(), "mono:4");

    EXPECT_EQ(RadiusDistribution::uniform(3, 7).kind(), Kind::Uniform);
    EXPECT_EQ(RadiusDistribution::normal(5, 1, 3, 7).kind(), Kind::Normal);
    EXPECT_EQ(RadiusDistribution::lognormal(5, 1, 3, 7).kind(), Kind::LogNormal);
    EXPECT_FALSE(RadiusDistribution::normal(5, 1, 3, 7).is_monodisperse());
}

// Found by the radius_option fuzzer: parameters near the limits of double made
// the moments overflow (a normal sd of 1e308) or the log-normal's ratio
// range / median overflow (median 1e-259, range up to 2e104).
TEST(RadiusDistribution, MomentsStayFiniteAtTheLimitsOfDouble) {
    const auto normal = RadiusDistribution::normal(1.0, 1e308, 1.0, 1e308);
    EXPECT_TRUE(std::isfinite(normal.mean()));
    EXPECT_GE(normal.mean(), 1.0);
    EXPECT_LE(normal.mean(), 1e308);
    // Z = (R - 1) / 1e308 is a standard normal truncated to [0, 1]:
    // E[Z] = (phi(0) - phi(1)) / (Phi(1) - Phi(0)) = 0.4598622...
    EXPECT_NEAR(normal.mean() / 1e308, 0.45986222, 1e-7);

    // Subnormal mean and sd (found by the fuzzer with a fixed seed): the mean
    // stays inside the support.
    const auto tiny = RadiusDistribution::normal(0.0, 5.9e-323, 9e-324, 7.0);
    EXPECT_GE(tiny.mean(), tiny.rmin());
    EXPECT_LE(tiny.mean(), tiny.rmax());

    const auto wide = RadiusDistribution::lognormal(1.1e-259, 1.1e13, 1.0, 2.1e104);
    EXPECT_TRUE(std::isfinite(wide.mean()));
    EXPECT_GE(wide.mean(), 1.0);
    EXPECT_LE(wide.mean(), 2.1e104);
    EXPECT_GE(wide.cdf(1e50), 0.0);
    EXPECT_LE(wide.cdf(1e50), 1.0);
    const double r = wide.sample(0.5);
    EXPECT_GE(r, 1.0);
    EXPECT_LE(r, 2.1e104);
}
