#include "pourpack/statistics.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace pourpack {

namespace {
/// The fields of a line fit that has no value (fewer than 2 points, ...).
constexpr double kNoFit = std::numeric_limits<double>::quiet_NaN();
}  // namespace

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
    // t_{0.975, n-1}: Boost.Math's quantile of Student's t.
    const boost::math::students_t t(static_cast<double>(v.size() - 1));
    e.ci95 = boost::math::quantile(t, 0.975) * e.std / std::sqrt(static_cast<double>(v.size()));
    return e;
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
    LineFit f{kNoFit, kNoFit, kNoFit, x.size()};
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
