// What every RadiusDistribution a parser returns must satisfy: a support
// [rmin, rmax] of finite positive radii, samples inside it and monotone in u,
// a CDF in [0, 1] that does not decrease, moments within the support.
#pragma once

#include <cmath>

#include "fuzz_support.hpp"
#include "pourpack/distribution.hpp"

namespace fuzz {

inline void check_distribution(const pourpack::RadiusDistribution& d) {
    const double lo = d.rmin(), hi = d.rmax();
    FUZZ_CHECK(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo <= hi);
    double last = 0.0;
    for (const double u : {0.0, 1e-300, 1e-9, 0.25, 0.5, 0.75, 0.999999, 0.9999999999999999}) {
        const double r = d.sample(u);
        FUZZ_CHECK(r >= lo && r <= hi);
        FUZZ_CHECK(r >= last);
        last = r;
    }
    double c_last = 0.0;
    for (int k = 0; k <= 8; ++k) {
        const double r = lo + (hi - lo) * (k / 8.0);
        const double c = d.cdf(r);
        FUZZ_CHECK(c >= 0.0 && c <= 1.0);
        FUZZ_CHECK(c >= c_last);
        c_last = c;
    }
    FUZZ_CHECK(d.cdf(hi) == 1.0);
    FUZZ_CHECK(d.cdf(lo * 0.5) == 0.0);
    // Moments: within the support, up to rounding (the normal ones are
    // integrated numerically).
    const double m = d.mean();
    FUZZ_CHECK(std::isfinite(m));
    FUZZ_CHECK(m >= lo * (1.0 - 1e-9) && m <= hi * (1.0 + 1e-9));
    const double m2 = d.mean_square();
    FUZZ_CHECK(!std::isnan(m2) && m2 >= 0.0);
    FUZZ_CHECK(!d.describe().empty());
}

}  // namespace fuzz
