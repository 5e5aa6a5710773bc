// Private: the profiles behind the fractal dimension, shared by the public
// one-cluster fits and the run-averaged measurement of Percolation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pourpack/statistics.hpp"

namespace pourpack::percolation_detail {

/// rmin, rmin * 2^(1/4), ... up to rmax (empty if rmax < rmin or either is
/// not positive and finite).
std::vector<double> geometric_scales(double rmin, double rmax);

/// M(r_j): points within r_j of the centre of mass.
void mass_profile(std::span<const double> x, std::span<const double> y, std::span<const double> radii,
                  std::vector<double>& out);

/// Sandbox M(r_j): cluster points within r_j of a cluster point, summed over
/// the given centres (indices into x, y); a centre counts
/// for r_j only when that disc of radius r_j lies inside the window, so the
/// box walls do not cut the sample. Adds to sum[j] and count[j] (centres used).
void sandbox_profile(std::span<const double> x, std::span<const double> y, const double window[4],
                     std::span<const double> radii, std::span<const std::size_t> centres, std::vector<double>& sum,
                     std::vector<double>& count);

/// `count` distinct indices out of 0..m-1 drawn uniformly (all of them when
/// count >= m), by a partial Fisher-Yates shuffle.
std::vector<std::size_t> sample_indices(std::size_t m, std::size_t count, std::uint64_t seed);

/// N(e_j): boxes of side e_j (anchored at the origin) holding a point.
void box_profile(std::span<const double> x, std::span<const double> y, double origin_x, double origin_y,
                 std::span<const double> sides, std::vector<double>& out);

/// Least-squares line of log(value) against log(scale) over the positive
/// values.
LineFit fit_log_log(std::span<const double> scale, std::span<const double> value);

}  // namespace pourpack::percolation_detail
