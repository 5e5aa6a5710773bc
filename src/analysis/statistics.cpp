#include "pourpack/statistics.hpp"

#include <cmath>
#include <limits>

namespace pourpack {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the incomplete beta function, modified Lentz method
// (Numerical Recipes, section 6.4); converges fast for x < (a+1)/(a+b+2).
double beta_continued_fraction(double a, double b, double x) {
    constexpr double tiny = 1e-300;
    constexpr double eps = 1e-16;
    const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
    double c = 1.0;
    double d = 1.0 - qab * x / qap;
    if (std::fabs(d) < tiny) d = tiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= 10000; ++m) {
        const double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if (std::fabs(d) < tiny) d = tiny;
        c = 1.0 + aa / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::fabs(del - 1.0) < eps) break;
    }
    return h;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
    if (!(x > 0.0)) return 0.0;
    if (!(x < 1.0)) return 1.0;
    const double log_front =
        std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
    const double front = std::exp(log_front);
    // Use the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) where the fraction converges.
    if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
    return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
    if (std::isnan(t) || !(df > 0.0)) return kNaN;
    const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
    return t > 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double prob, double df) {
    if (!(prob > 0.0 && prob < 1.0) || !(df > 0.0)) return kNaN;
    if (prob == 0.5) return 0.0;
    if (prob < 0.5) return -student_t_quantile(1.0 - prob, df);
    // Bracket, then bisect: the CDF is monotone, and 200 halvings reach the
    // resolution of a double whatever the bracket.
    double lo = 0.0, hi = 1.0;
    while (student_t_cdf(hi, df) < prob && hi < 1e300) {
        lo = hi;
        hi *= 2.0;
    }
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        if (student_t_cdf(mid, df) < prob)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

double student_t_975(std::size_t df) { return df == 0 ? 0.0 : student_t_quantile(0.975, static_cast<double>(df)); }

Estimate estimate(std::span<const double> v) {
    Estimate e;
    e.count = v.size();
    if (v.empty()) return e;
    double sum = 0.0;
    for (double x : v) sum += x;
    e.mean = sum / static_cast<double>(v.size());
    if (v.size() < 2) return e;
    double ss = 0.0;
    for (double x : v) ss += (x - e.mean) * (x - e.mean);
    e.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
    e.ci95 = student_t_975(v.size() - 1) * e.std / std::sqrt(static_cast<double>(v.size()));
    return e;
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
    LineFit f{kNaN, kNaN, kNaN, x.size()};
    const std::size_t n = x.size();
    if (n < 2 || y.size() != n) return f;
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (!(sxx > 0.0)) return f;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    if (n < 3) return f;
    double rss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double e = y[i] - f.intercept - f.slope * x[i];
        rss += e * e;
    }
    f.error = std::sqrt(rss / static_cast<double>(n - 2) / sxx);
    return f;
}

}  // namespace pourpack
