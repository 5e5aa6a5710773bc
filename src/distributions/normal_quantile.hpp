// The standard normal distribution: CDF, upper tail and quantile function.
// Private to the library (used by the truncated normal and log-normal radius
// distributions).
#pragma once

namespace pourpack::detail {

/// Phi^-1(p): Wichura's AS241 (PPND16), relative accuracy about 1e-16.
/// p <= 0 gives -inf, p >= 1 gives +inf, NaN gives NaN. For p close to 1,
/// pass the upper tail q = 1 - p instead and negate: -normal_quantile(q).
double normal_quantile(double p);

/// Phi(x) = P(Z <= x), full relative accuracy in the lower tail.
double normal_cdf(double x);

/// 1 - Phi(x) = P(Z > x), full relative accuracy in the upper tail.
double normal_ccdf(double x);

}  // namespace pourpack::detail
