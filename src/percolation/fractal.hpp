// Private: the profiles behind the fractal dimension, shared by the public
// one-cluster fits and the run-averaged measurement of Percolation, in 2D and
// 3D (distances over every axis; the minimum image along a periodic axis).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pourpack/statistics.hpp"

namespace pourpack::percolation_detail {

/// A point set: `dimension` coordinate arrays of one length, and the period
/// of each axis that wraps around (0: it does not).
struct Points {
    int dimension = 2;
    std::array<std::span<const double>, 3> c{};
    std::array<double, 3> period{0.0, 0.0, 0.0};

    std::size_t size() const noexcept { return c[0].size(); }
    /// Component of the displacement from point a to point b along axis
    /// (the minimum image when the axis wraps).
    double delta(int axis, double from, double to) const noexcept {
        double d = to - from;
        const double L = period[static_cast<std::size_t>(axis)];
        if (L > 0.0) d -= L * std::round(d / L);
        return d;
    }
};

/// The region a point set lives in: lo[a] <= coordinate a <= hi[a].
struct Window {
    std::array<double, 3> lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
};

/// rmin, rmin * 2^(1/4), ... up to rmax (empty if rmax < rmin or either is
/// not positive and finite).
std::vector<double> geometric_scales(double rmin, double rmax);

/// M(r_j): points within r_j of the centre of mass (plain coordinates).
void mass_profile(const Points& p, std::span<const double> radii, std::vector<double>& out);

/// Sandbox M(r_j): cluster points within r_j of a cluster point, summed over
/// the given centres (indices into the points); a centre counts for r_j only
/// when that ball of radius r_j lies inside the window along every axis that
/// does not wrap, so the box walls do not cut the sample. Adds to sum[j] and
/// count[j] (centres used).
void sandbox_profile(const Points& p, const Window& window, std::span<const double> radii,
                     std::span<const std::size_t> centres, std::vector<double>& sum, std::vector<double>& count);

/// `count` distinct indices out of 0..m-1 drawn uniformly (all of them when
/// count >= m), by a partial Fisher-Yates shuffle.
std::vector<std::size_t> sample_indices(std::size_t m, std::size_t count, std::uint64_t seed);

/// N(e_j): boxes of side e_j (anchored at `origin`) holding a point.
void box_profile(const Points& p, const std::array<double, 3>& origin, std::span<const double> sides,
                 std::vector<double>& out);

/// Least-squares line of log(value) against log(scale) over the positive
/// values.
LineFit fit_log_log(std::span<const double> scale, std::span<const double> value);

}  // namespace pourpack::percolation_detail
