// Radius distributions: construction (with input checks), inverse-CDF
// sampling, number CDF and moments.
//
// Sampling uses only arithmetic, std::log, std::exp, std::sqrt and std::erfc,
// so a given u gives the same radius wherever those are correctly rounded (or
// at least identical), independent of any std::*_distribution.
#include "pourpack/distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "distributions/normal_quantile.hpp"
#include "pourpack/error.hpp"
#include "io/number_text.hpp"

namespace pourpack {

namespace {

using detail::normal_ccdf;
using detail::normal_cdf;
using detail::normal_quantile;

// A truncation that keeps less than this share of a normal (or log-normal)
// distribution is treated as a mistake: the user almost surely meant other
// parameters, and the radii would pile up at one end of the range.
constexpr double kMinTruncatedMass = 1e-12;

void require_finite(const char* what, double v) {
    if (!std::isfinite(v)) throw InputError(std::string(what) + " must be finite, got " + detail::shortest_text(v));
}

void require_positive(const char* what, double v) {
    require_finite(what, v);
    if (!(v > 0.0)) throw InputError(std::string(what) + " must be > 0, got " + detail::shortest_text(v));
}

void require_ordered(double rmin, double rmax) {
    if (rmin > rmax) throw InputError("Rmin > Rmax: " + detail::shortest_text(rmin) + " > " + detail::shortest_text(rmax));
}

// u is documented to lie in [0, 1); anything else (NaN included) is pulled to
// the nearest end so that sample() stays inside [rmin, rmax].
double clamp_unit(double u) {
    if (!(u > 0.0)) return 0.0;
    return u < 1.0 ? u : 1.0;
}

// ln(x / m) for positive x, m; when the ratio overflows or underflows (a range
// and median far apart near the limits of double), ln x - ln m instead.
double log_of_ratio(double x, double m) {
    const double q = x / m;
    return std::isfinite(q) && q >= std::numeric_limits<double>::min() ? std::log(q) : std::log(x) - std::log(m);
}

// ---- Truncated standard normal on [a, b] ------------------------------------

// Probability mass of [a, b] under N(0, 1), taken on the side where the tail
// probabilities keep their relative accuracy.
double normal_mass(double a, double b) {
    if (a > 0.0) return normal_ccdf(a) - normal_ccdf(b);
    return normal_cdf(b) - normal_cdf(a);
}

// The truncation range in sd units, [a, b], with its width h taken from the
// radii directly: b - a would keep only the digits the two ends do not share.
struct SdRange {
    double a, b, h;
};

// A range narrower than this is sampled through its exponential tilt: the
// density exp(-z^2/2) on [a, b] is exp(-m t) times a constant, t = z - a,
// m = (a + b)/2, up to a factor within exp(h^2/8) of 1 (1 + 1.3e-11 here).
// There the erfc differences below lose their digits (two nearly equal tail
// masses), and the quantile's rounding noise, larger than the spread of z,
// would make sample() decrease in u (found by the radius_option fuzzer); the
// tilt's formulas are compositions of monotone functions and keep every digit.
constexpr double kNarrowRange = 1e-5;

bool narrow(const SdRange& w) { return w.h <= kNarrowRange; }

SdRange normal_range(double rmin, double rmax, double mean, double sd) {
    return {(rmin - mean) / sd, (rmax - mean) / sd, (rmax - rmin) / sd};
}

// ln(x / m) for x within a factor 2 of m, every digit kept: x - m is exact
// there (Sterbenz), where the rounding of x / m would cost those of the log.
double log_of_near_ratio(double x, double m) { return std::log1p((x - m) / m); }

// The range of ln R for a log-normal law.
SdRange lognormal_range(double rmin, double rmax, double median, double sigma) {
    const double width = rmax <= 2.0 * rmin ? log_of_near_ratio(rmax, rmin) : log_of_ratio(rmax, rmin);
    return {log_of_ratio(rmin, median) / sigma, log_of_ratio(rmax, median) / sigma, width / sigma};
}

// t in [0, h] with (1 - exp(-m t)) / (1 - exp(-m h)) = u, for m >= 0.
double tilted_offset(double m, double h, double u) {
    if (!(u > 0.0)) return 0.0;
    const double mh = m * h;
    const double t = mh < 1e-300 ? u * h : -std::log1p(u * std::expm1(-mh)) / m;
    return std::clamp(t, 0.0, h);
}

// The inverse of tilted_offset: the tilted mass below t, as a fraction.
double tilted_fraction(double m, double h, double t) {
    const double mh = m * h;
    return mh < 1e-300 ? t / h : std::expm1(-m * t) / std::expm1(-mh);
}

// The offset from a (in sd units) of the u-quantile of a narrow range, and the
// fraction of its mass below the offset t. A negative slope is the mirror
// image: the mass piles up towards b.
double narrow_offset(const SdRange& w, double u) {
    if (w.h == 0.0) return 0.0;
    const double m = 0.5 * w.a + 0.5 * w.b;
    return m >= 0.0 ? tilted_offset(m, w.h, u) : w.h - tilted_offset(-m, w.h, 1.0 - u);
}

double narrow_fraction(const SdRange& w, double t) {
    const double m = 0.5 * w.a + 0.5 * w.b;
    const double f = m >= 0.0 ? tilted_fraction(m, w.h, t) : 1.0 - tilted_fraction(-m, w.h, w.h - t);
    return std::clamp(f, 0.0, 1.0);
}

// x in [a, b] with P(a < Z <= x) = u P(a < Z <= b).
double truncated_normal_quantile(double a, double b, double u) {
    if (a > 0.0) {
        // Upper tail: Phi(a) would be too close to 1 to resolve the range.
        const double qa = normal_ccdf(a);
        const double q = qa - u * (qa - normal_ccdf(b));
        return -normal_quantile(q);
    }
    const double pa = normal_cdf(a);
    return normal_quantile(pa + u * (normal_cdf(b) - pa));
}

// P(a < Z <= x) / P(a < Z <= b) for x in [a, b].
double truncated_normal_cdf(double a, double b, double x) {
    if (x <= a) return 0.0;
    if (x >= b) return 1.0;
    double f;
    if (a > 0.0) {
        const double qa = normal_ccdf(a);
        f = (qa - normal_ccdf(x)) / (qa - normal_ccdf(b));
    } else {
        const double pa = normal_cdf(a);
        f = (normal_cdf(x) - pa) / (normal_cdf(b) - pa);
    }
    return std::clamp(f, 0.0, 1.0);
}

// log of the integral of exp(log_f(x)) * g(x) over [lo, hi], where log_f is a
// concave quadratic with its maximum over [lo, hi] at x_peak and curvature 1
// (a unit Gaussian up to a factor) and g is smooth and positive. Composite
// 10-point Gauss-Legendre on panels of width <= 1/4 (relative error far below
// 1e-12 for such integrands); the part farther than 40 from the peak is below
// exp(-800) of the total and skipped. Working in logs avoids under/overflow.
template <class LogF, class G>
double log_gauss_integral(double lo, double hi, double x_peak, LogF log_f, G g) {
    static constexpr double kNodes[5] = {0.1488743389816312108848260, 0.4333953941292471907992659,
                                         0.6794095682990244062343274, 0.8650633666889845107320967,
                                         0.9739065285171717200779640};
    static constexpr double kWeights[5] = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                           0.2190863625159820439955349, 0.1494513491505805931457763,
                                           0.0666713443086881375935688};
    lo = std::max(lo, x_peak - 40.0);
    hi = std::min(hi, x_peak + 40.0);
    const double peak = log_f(x_peak);
    // hi - lo <= 80 (up to rounding) for a finite peak; a NaN or infinite one (no mass at
    // all) must not reach the integer conversion.
    const double span = hi - lo;
    const int panels = span > 0.25 && span < 1000.0 ? static_cast<int>(std::ceil(span / 0.25)) : 1;
    const double h = (hi - lo) / panels;
    double sum = 0.0;
    for (int i = 0; i < panels; ++i) {
        const double mid = lo + (i + 0.5) * h;
        for (int k = 0; k < 5; ++k) {
            for (const double sign : {-1.0, 1.0}) {
                const double x = mid + sign * 0.5 * h * kNodes[k];
                sum += kWeights[k] * std::exp(log_f(x) - peak) * g(x);
            }
        }
    }
    return peak + std::log(sum * 0.5 * h);
}

// E[R^k], k = 1 or 2, for R = mu + sd Z, Z standard normal truncated to [a, b].
// Integrated numerically in R itself (R > 0 throughout), so there is none of
// the cancellation the closed forms suffer for narrow or far-out ranges.
// R is integrated in units of max(|mu|, sd): the sums neither overflow (sd or
// the range near the largest double) nor lose their digits to subnormals (mu
// and sd near the smallest).
double truncated_normal_moment(double mu, double sd, double a, double b, int k) {
    const double x_peak = std::clamp(0.0, a, b);
    const auto log_phi = [](double x) { return -0.5 * x * x; };
    const auto one = [](double) { return 1.0; };
    const double unit = std::max(std::abs(mu), sd);
    const double m = mu / unit, s = sd / unit;
    const auto rk = [&](double x) {
        const double r = m + s * x;
        return k == 1 ? r : r * r;
    };
    return std::exp(k * std::log(unit) + log_gauss_integral(a, b, x_peak, log_phi, rk) -
                    log_gauss_integral(a, b, x_peak, log_phi, one));
}

// E[R^k] for R = median exp(sigma Z), Z standard normal truncated to [a, b]:
// the integrand exp(k sigma x) phi(x) is a unit Gaussian centred at k sigma.
double truncated_lognormal_moment(double median, double sigma, double a, double b, int k) {
    const double ks = k * sigma;
    const auto one = [](double) { return 1.0; };
    const double num = log_gauss_integral(
        a, b, std::clamp(ks, a, b), [ks](double x) { return ks * x - 0.5 * x * x; }, one);
    const double den = log_gauss_integral(
        a, b, std::clamp(0.0, a, b), [](double x) { return -0.5 * x * x; }, one);
    // In logs: median^k may underflow while exp(num - den) overflows.
    return std::exp(k * std::log(median) + (num - den));
}

void require_truncation_mass(const char* name, double a, double b, double rmin, double rmax,
                             const std::string& params) {
    const double mass = normal_mass(a, b);
    if (!(mass >= kMinTruncatedMass))
        throw InputError(std::string(name) + " truncated to [" + detail::shortest_text(rmin) + ", " + detail::shortest_text(rmax) +
                         "] keeps almost no probability (" + detail::shortest_text(mass) + ") for " + params);
}

// ---- Tabulated bins -----------------------------------------------------------

// Inside an area-weighted bin [a, b] the number density is ~ 1/R^2, so the
// number CDF runs as (1/a - 1/R) / (1/a - 1/b).
// (For a subnormal a, 1/a overflows: then the same expressions multiplied
// through by a, which stay finite.)
double area_bin_inverse(double a, double b, double t) {
    const double ia = 1.0 / a;
    if (std::isinf(ia)) return a / (1.0 - t * (1.0 - a / b));
    return 1.0 / (ia - t * (ia - 1.0 / b));
}

double area_bin_fraction(double a, double b, double r) {
    const double ia = 1.0 / a;
    if (std::isinf(ia)) return (1.0 - a / r) / (1.0 - a / b);
    return (ia - 1.0 / r) / (ia - 1.0 / b);
}

// Inside a volume-weighted bin [a, b] the number density is ~ 1/R^3, so the
// number CDF runs as (1 - (a/R)^2) / (1 - (a/b)^2) (written with ratios <= 1,
// which cannot overflow).
double volume_bin_inverse(double a, double b, double t) {
    const double q = a / b;
    return a / std::sqrt(1.0 - t * (1.0 - q * q));
}

double volume_bin_fraction(double a, double b, double r) {
    const double q = a / b, s = a / r;
    return (1.0 - s * s) / (1.0 - q * q);
}

// The number share of a bin [a, b] holding a share w of the curve, before
// normalisation: w itself, or w times the mean of R^-2 (area) or R^-3
// (volume) over the bin (so that mass ~ R^2 or R^3 is spread evenly in R).
double bin_number_share(FractionBasis basis, double w, double a, double b) {
    switch (basis) {
        case FractionBasis::Number:
            return w;
        case FractionBasis::Area:
            return w / (a * b);
        case FractionBasis::Volume:
            return w * ((a + b) / (2.0 * a * a * b * b));
    }
    return w;
}

}  // namespace

// ---- Construction -------------------------------------------------------------

RadiusDistribution RadiusDistribution::mono(double r) {
    require_positive("radius", r);
    RadiusDistribution d;
    d.kind_ = Kind::Mono;
    d.rmin_ = d.rmax_ = r;
    return d;
}

RadiusDistribution RadiusDistribution::uniform(double rmin, double rmax) {
    require_positive("Rmin", rmin);
    require_positive("Rmax", rmax);
    require_ordered(rmin, rmax);
    if (rmin == rmax) return mono(rmin);
    RadiusDistribution d;
    d.kind_ = Kind::Uniform;
    d.rmin_ = rmin;
    d.rmax_ = rmax;
    return d;
}

RadiusDistribution RadiusDistribution::mixture(std::vector<double> radii, std::vector<double> fractions,
                                               FractionBasis basis) {
    if (radii.empty()) throw InputError("mixture is empty: no radius given");
    if (radii.size() != fractions.size())
        throw InputError("mixture has " + std::to_string(radii.size()) + " radii but " +
                         std::to_string(fractions.size()) + " fractions");
    for (const double r : radii) require_positive("mixture radius", r);
    for (const double f : fractions) {
        require_finite("mixture fraction", f);
        if (f < 0.0) throw InputError("mixture fraction must be >= 0, got " + detail::shortest_text(f));
    }

    std::vector<std::size_t> order(radii.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return radii[i] < radii[j]; });

    RadiusDistribution d;
    d.kind_ = Kind::Mixture;
    d.basis_ = basis;
    double total = 0.0;
    bool any_positive = false;
    for (const std::size_t i : order) {
        if (!d.radii_.empty() && d.radii_.back() == radii[i])
            throw InputError("mixture radius " + detail::shortest_text(radii[i]) + " given twice");
        const double r = radii[i];
        const double f = fractions[i];
        if (f > 0.0) {
            if (!any_positive) d.rmin_ = r;
            d.rmax_ = r;
            any_positive = true;
        }
        // Area of a disc ~ r^2, volume of a sphere ~ r^3: an area share f
        // means a number share ~ f / r^2, a volume share ~ f / r^3.
        total += basis == FractionBasis::Area ? f / (r * r) : basis == FractionBasis::Volume ? f / (r * r * r) : f;
        d.radii_.push_back(r);
        d.cum_.push_back(total);
        d.input_fractions_.push_back(f);
    }
    if (!any_positive) throw InputError("mixture fractions are all zero");
    // Fractions near the largest double, or area shares of radii so small (or
    // large) that R^2 leaves the range of a double, do not normalise.
    if (!(total > 0.0) || !std::isfinite(total))
        throw InputError(basis != FractionBasis::Number
                             ? std::string("mixture: the number shares (") +
                                   (basis == FractionBasis::Area ? "area fraction / R^2" : "volume fraction / R^3") +
                                   ") overflow or underflow for radii " +
                                   detail::shortest_text(d.radii_.front()) + ".." + detail::shortest_text(d.radii_.back())
                             : "mixture: the fractions add up to more than the largest number");
    for (double& c : d.cum_) c /= total;
    // Exactly 1 from the last sampled radius on, so that every u < 1 finds a
    // radius; zero-fraction radii after it keep 1 and are never drawn.
    for (std::size_t k = d.radii_.size(); k-- > 0 && d.radii_[k] >= d.rmax_;) d.cum_[k] = 1.0;
    return d;
}

RadiusDistribution RadiusDistribution::normal(double mean, double sd, double rmin, double rmax) {
    require_finite("normal mean", mean);
    require_positive("normal sd", sd);
    require_positive("Rmin", rmin);
    require_positive("Rmax", rmax);
    require_ordered(rmin, rmax);
    const double a = (rmin - mean) / sd;
    const double b = (rmax - mean) / sd;
    require_truncation_mass("normal", a, b, rmin, rmax, "mean " + detail::shortest_text(mean) + ", sd " + detail::shortest_text(sd));
    RadiusDistribution d;
    d.kind_ = Kind::Normal;
    d.rmin_ = rmin;
    d.rmax_ = rmax;
    d.p1_ = mean;
    d.p2_ = sd;
    return d;
}

RadiusDistribution RadiusDistribution::lognormal(double median, double sigma, double rmin, double rmax) {
    require_positive("lognormal median", median);
    require_positive("lognormal sigma", sigma);
    require_positive("Rmin", rmin);
    require_positive("Rmax", rmax);
    require_ordered(rmin, rmax);
    const double a = log_of_ratio(rmin, median) / sigma;
    const double b = log_of_ratio(rmax, median) / sigma;
    require_truncation_mass("lognormal", a, b, rmin, rmax,
                            "median " + detail::shortest_text(median) + ", sigma " + detail::shortest_text(sigma));
    RadiusDistribution d;
    d.kind_ = Kind::LogNormal;
    d.rmin_ = rmin;
    d.rmax_ = rmax;
    d.p1_ = median;
    d.p2_ = sigma;
    return d;
}

RadiusDistribution RadiusDistribution::tabulated(std::vector<double> radii, std::vector<double> cumulative,
                                                 FractionBasis basis) {
    if (radii.size() != cumulative.size())
        throw InputError("tabulated curve has " + std::to_string(radii.size()) + " radii but " +
                         std::to_string(cumulative.size()) + " cumulative values");
    if (radii.size() < 2)
        throw InputError("tabulated curve needs at least 2 points, got " + std::to_string(radii.size()));
    for (std::size_t k = 0; k < radii.size(); ++k) {
        require_positive("tabulated radius", radii[k]);
        require_finite("tabulated cumulative", cumulative[k]);
        if (cumulative[k] < 0.0)
            throw InputError("tabulated cumulative must be >= 0, got " + detail::shortest_text(cumulative[k]));
        if (k == 0) continue;
        if (!(radii[k] > radii[k - 1]))
            throw InputError("tabulated radius not increasing (" + detail::shortest_text(radii[k]) + " after " +
                             detail::shortest_text(radii[k - 1]) + ")");
        if (cumulative[k] < cumulative[k - 1])
            throw InputError("tabulated cumulative decreasing (" + detail::shortest_text(cumulative[k]) + " after " +
                             detail::shortest_text(cumulative[k - 1]) + ")");
    }
    const double c0 = cumulative.front();
    const double c1 = cumulative.back();
    if (!(c1 > c0))
        throw InputError("tabulated cumulative must end above its start (" + detail::shortest_text(c0) + " to " + detail::shortest_text(c1) + ")");

    // Flat stretches at either end carry no discs: keep the support tight so
    // that rmin() and rmax() are radii that can actually be drawn.
    std::size_t lo = 0;
    while (cumulative[lo + 1] == c0) ++lo;
    std::size_t hi = cumulative.size() - 1;
    while (cumulative[hi - 1] == c1) --hi;

    RadiusDistribution d;
    d.kind_ = Kind::Tabulated;
    d.basis_ = basis;
    d.input_fractions_ = cumulative;
    d.radii_.assign(radii.begin() + static_cast<std::ptrdiff_t>(lo),
                    radii.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
    d.rmin_ = d.radii_.front();
    d.rmax_ = d.radii_.back();

    // Number mass of each bin before normalisation: the share of the curve
    // itself, or for an area curve w / (a b) (integral of w / ((b - a) R^2)).
    d.cum_.assign(d.radii_.size(), 0.0);
    double total = 0.0;
    for (std::size_t k = 1; k < d.radii_.size(); ++k) {
        const double w = cumulative[lo + k] - cumulative[lo + k - 1];
        total += bin_number_share(basis, w, d.radii_[k - 1], d.radii_[k]);
        d.cum_[k] = total;
    }
    if (!(total > 0.0) || !std::isfinite(total))
        throw InputError(basis != FractionBasis::Number
                             ? std::string("tabulated curve: the number shares (") +
                                   (basis == FractionBasis::Area ? "area fraction / R^2" : "volume fraction / R^3") +
                                   ") overflow or underflow for radii " + detail::shortest_text(d.rmin_) + ".." + detail::shortest_text(d.rmax_)
                                      : "tabulated curve: its total does not fit a double");
    for (double& c : d.cum_) c = std::min(c / total, 1.0);
    d.cum_.back() = 1.0;
    return d;
}

// ---- Sampling and CDF -------------------------------------------------------------

double RadiusDistribution::sample(double u) const {
    u = clamp_unit(u);
    switch (kind_) {
        case Kind::Mono:
            return rmin_;
        case Kind::Uniform:
            return std::clamp(rmin_ + (rmax_ - rmin_) * u, rmin_, rmax_);
        case Kind::Mixture: {
            // First k with u < cum[k]; zero-fraction radii repeat the previous
            // cum and so are never chosen.
            const auto it = std::upper_bound(cum_.begin(), cum_.end(), u);
            return it == cum_.end() ? rmax_ : radii_[static_cast<std::size_t>(it - cum_.begin())];
        }
        case Kind::Normal: {
            const SdRange w = normal_range(rmin_, rmax_, p1_, p2_);
            if (narrow(w)) return std::clamp(rmin_ + p2_ * narrow_offset(w, u), rmin_, rmax_);
            const double r = p1_ + p2_ * truncated_normal_quantile(w.a, w.b, u);
            // At u -> 1 the tail probability may round to 0 (x = inf); the
            // NaN guard only keeps std::clamp from passing a NaN through.
            return std::isnan(r) ? rmax_ : std::clamp(r, rmin_, rmax_);
        }
        case Kind::LogNormal: {
            const SdRange w = lognormal_range(rmin_, rmax_, p1_, p2_);
            if (narrow(w)) return std::clamp(rmin_ + rmin_ * std::expm1(p2_ * narrow_offset(w, u)), rmin_, rmax_);
            const double r = p1_ * std::exp(p2_ * truncated_normal_quantile(w.a, w.b, u));
            return std::isnan(r) ? rmax_ : std::clamp(r, rmin_, rmax_);
        }
        case Kind::Tabulated: {
            const auto it = std::upper_bound(cum_.begin(), cum_.end(), u);
            if (it == cum_.end()) return rmax_;
            // cum_[0] = 0 <= u, so k + 1 >= 1; bins of zero mass cannot hold u.
            const std::size_t k = static_cast<std::size_t>(it - cum_.begin()) - 1;
            const double a = radii_[k];
            const double b = radii_[k + 1];
            const double t = (u - cum_[k]) / (cum_[k + 1] - cum_[k]);
            const double r = basis_ == FractionBasis::Area     ? area_bin_inverse(a, b, t)
                             : basis_ == FractionBasis::Volume ? volume_bin_inverse(a, b, t)
                                                               : a + t * (b - a);
            // Clamping to the bin keeps sample() monotone across bin edges.
            return std::isnan(r) ? a : std::clamp(r, a, b);
        }
    }
    return rmin_;
}

double RadiusDistribution::cdf(double r) const {
    if (std::isnan(r)) return r;
    if (r < rmin_) return 0.0;
    if (r >= rmax_) return 1.0;
    switch (kind_) {
        case Kind::Mono:
            return 1.0;  // unreachable: r < rmin_ or r >= rmax_
        case Kind::Uniform:
            return std::clamp((r - rmin_) / (rmax_ - rmin_), 0.0, 1.0);
        case Kind::Mixture: {
            const auto it = std::upper_bound(radii_.begin(), radii_.end(), r);
            return it == radii_.begin() ? 0.0 : cum_[static_cast<std::size_t>(it - radii_.begin()) - 1];
        }
        case Kind::Normal: {
            const SdRange w = normal_range(rmin_, rmax_, p1_, p2_);
            if (narrow(w)) return narrow_fraction(w, (r - rmin_) / p2_);
            return truncated_normal_cdf(w.a, w.b, (r - p1_) / p2_);
        }
        case Kind::LogNormal: {
            const SdRange w = lognormal_range(rmin_, rmax_, p1_, p2_);
            if (narrow(w)) return narrow_fraction(w, log_of_near_ratio(r, rmin_) / p2_);
            return truncated_normal_cdf(w.a, w.b, log_of_ratio(r, p1_) / p2_);
        }
        case Kind::Tabulated: {
            const std::size_t k =
                static_cast<std::size_t>(std::upper_bound(radii_.begin(), radii_.end(), r) - radii_.begin()) - 1;
            const double a = radii_[k];
            const double b = radii_[k + 1];
            const double t = basis_ == FractionBasis::Area     ? area_bin_fraction(a, b, r)
                             : basis_ == FractionBasis::Volume ? volume_bin_fraction(a, b, r)
                                                               : (r - a) / (b - a);
            return std::clamp(cum_[k] + std::clamp(t, 0.0, 1.0) * (cum_[k + 1] - cum_[k]), 0.0, 1.0);
        }
    }
    return 0.0;
}

// ---- Moments -----------------------------------------------------------------------

// Number-weighted moment E[R^k], k = 1 or 2, in closed form where there is one.
double RadiusDistribution::moment(int k) const {
    auto power = [k](double r) { return k == 1 ? r : r * r; };
    switch (kind_) {
        case Kind::Mono:
            return power(rmin_);
        case Kind::Uniform:
            // 0.5 a + 0.5 b, not 0.5 (a + b): the same value, without overflow near the largest double.
            return k == 1 ? 0.5 * rmin_ + 0.5 * rmax_ : (rmin_ * rmin_ + rmin_ * rmax_ + rmax_ * rmax_) / 3.0;
        case Kind::Mixture: {
            double s = 0.0;
            for (std::size_t m = 0; m < radii_.size(); ++m) {
                const double w = cum_[m] - (m ? cum_[m - 1] : 0.0);
                if (w > 0.0) s += w * power(radii_[m]);  // a radius never drawn adds nothing, even if r^2 overflows
            }
            return s;
        }
        case Kind::Normal:
            return truncated_normal_moment(p1_, p2_, (rmin_ - p1_) / p2_, (rmax_ - p1_) / p2_, k);
        case Kind::LogNormal:
            return truncated_lognormal_moment(p1_, p2_, log_of_ratio(rmin_, p1_) / p2_, log_of_ratio(rmax_, p1_) / p2_, k);
        case Kind::Tabulated: {
            double s = 0.0;
            for (std::size_t m = 0; m + 1 < radii_.size(); ++m) {
                const double a = radii_[m];
                const double b = radii_[m + 1];
                // Bin moments for uniform number density: (a + b) / 2 and
                // (a^2 + a b + b^2) / 3; for density ~ 1/R^2 (area bins):
                // a b ln(b/a) / (b - a) and a b.
                // (Written so that no intermediate overflows when the result does not.)
                const double w = cum_[m + 1] - cum_[m];
                if (!(w > 0.0)) continue;  // an empty bin adds nothing, even if its moment overflows
                const double spread = (b - a) / a;  // ln(b / a) = log1p(spread), or log b - log a past overflow
                const double log_ratio = std::isfinite(spread) ? std::log1p(spread) : std::log(b) - std::log(a);
                double bin;
                if (basis_ == FractionBasis::Area) {
                    bin = k == 1 ? a * (b / (b - a)) * log_ratio : a * b;
                } else if (basis_ == FractionBasis::Volume) {
                    // Density ~ R^-3: E[R] = 2 a b / (a + b), E[R^2] = 2 a^2 ln(b/a) / (1 - (a/b)^2).
                    const double q = a / b;
                    bin = k == 1 ? 2.0 * a * (b / (a + b)) : 2.0 * a * a * log_ratio / (1.0 - q * q);
                } else {
                    bin = k == 1 ? 0.5 * a + 0.5 * b : (a * a + a * b + b * b) / 3.0;
                }
                s += w * bin;
            }
            return s;
        }
    }
    return power(rmin_);
}

// The mean lies in [rmin, rmax] exactly; the clamp keeps it there against
// the rounding of the numerical moments at the limits of double.
double RadiusDistribution::mean() const { return std::clamp(moment(1), rmin_, rmax_); }

double RadiusDistribution::mean_square() const { return moment(2); }

// ---- Description -------------------------------------------------------------------

std::string RadiusDistribution::describe() const {
    const auto basis_name = [this] {
        return basis_ == FractionBasis::Area ? "area" : basis_ == FractionBasis::Volume ? "volume" : "number";
    };
    switch (kind_) {
        case Kind::Mono:
            return "mono:" + detail::shortest_text(rmin_);
        case Kind::Uniform:
            return "uniform:" + detail::shortest_text(rmin_) + ":" + detail::shortest_text(rmax_);
        case Kind::Mixture: {
            // Sorted by radius, with the fractions as given (unnormalised).
            std::string s = "mixture:";
            for (std::size_t k = 0; k < radii_.size(); ++k) {
                if (k) s += ",";
                s += detail::shortest_text(radii_[k]) + ":" + detail::shortest_text(input_fractions_[k]);
            }
            return s + ":" + basis_name();
        }
        case Kind::Normal:
            return "normal:" + detail::shortest_text(p1_) + ":" + detail::shortest_text(p2_) + ":" + detail::shortest_text(rmin_) + ":" + detail::shortest_text(rmax_);
        case Kind::LogNormal:
            return "lognormal:" + detail::shortest_text(p1_) + ":" + detail::shortest_text(p2_) + ":" + detail::shortest_text(rmin_) + ":" + detail::shortest_text(rmax_);
        case Kind::Tabulated:
            return "tabulated:" + std::to_string(input_fractions_.size()) + ":" + basis_name();
    }
    return "unknown";
}

}  // namespace pourpack
