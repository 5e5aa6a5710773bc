// Small statistics for ensembles: mean, standard deviation and the Student-t
// 95 % confidence half-width of the mean.
#pragma once

#include <cstddef>
#include <vector>

namespace pourpack {

struct Estimate {
    std::size_t count = 0;
    double mean = 0.0;
    double std = 0.0;   ///< sample standard deviation (n - 1)
    double ci95 = 0.0;  ///< t_{0.975, n-1} * std / sqrt(n); 0 for fewer than 2 values
};

Estimate estimate(const std::vector<double>& values);

/// The 0.975 quantile of Student's t with df degrees of freedom (df >= 1).
double student_t_975(std::size_t df);

}  // namespace pourpack
