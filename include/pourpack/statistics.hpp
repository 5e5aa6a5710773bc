// Small statistics for ensembles and fits: mean, standard deviation and the
// Student-t 95 % confidence half-width of the mean (the t quantile from
// Boost.Math); a least-squares line.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace pourpack {

struct Estimate {
    std::size_t count = 0;
    double mean = 0.0;
    double std = 0.0;   ///< sample standard deviation (n - 1)
    double ci95 = 0.0;  ///< t_{0.975, n-1} * std / sqrt(n); 0 for fewer than 2 values
};

Estimate estimate(std::span<const double> values);

/// y = intercept + slope * x by least squares; error is the standard error of
/// the slope from the residuals (NaN with fewer than 3 points; slope and
/// intercept NaN with fewer than 2 distinct x).
struct LineFit {
    double slope;
    double intercept;
    double error;
    std::size_t points;
};
LineFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace pourpack
