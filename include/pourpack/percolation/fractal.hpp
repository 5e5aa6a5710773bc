// The fractal dimension of a cluster: power laws fitted to the mass within a
// radius (sandbox, centre of mass) and to box counts, for one point set or
// averaged over the runs of a percolation sweep (newman_ziff.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace pourpack {

/// A power law fitted in log-log coordinates: value ~ scale^(+-exponent).
struct PowerLawFit {
    bool defined = false;
    /// The fit of the run-averaged curve, and the standard error of its slope.
    double exponent = std::numeric_limits<double>::quiet_NaN();
    double error = std::numeric_limits<double>::quiet_NaN();
    /// The same fit done on each run alone: mean and 95 % interval over runs.
    double runs_mean = std::numeric_limits<double>::quiet_NaN();
    double runs_ci95 = std::numeric_limits<double>::quiet_NaN();
    std::size_t runs_fitted = 0;
    std::vector<double> scale;  ///< r (mass-radius) or box side (box counting)
    std::vector<double> value;  ///< mean M(r) or mean N(box), over runs
};

/// Fractal dimension of the largest cluster at one occupation probability,
/// three ways (docs/percolation.md compares them):
///  - mass_radius, the sandbox method: M(r) = discs of the cluster within r
///    of a disc of the cluster, averaged over centres whose disc of radius r
///    lies inside the box; M ~ r^D;
///  - mass_radius_centre: M(r) about the cluster's centre of mass. Around a
///    point that is not on the cluster the mean mass grows like r^2 until r
///    nears the cluster's size, so this one is biased towards 2;
///  - box_counting: N(e) = boxes of side e holding a disc centre of the
///    cluster; N ~ e^-D.
struct FractalDimension {
    bool defined = false;
    double p = std::numeric_limits<double>::quiet_NaN();
    std::size_t occupied = 0;
    double spacing = std::numeric_limits<double>::quiet_NaN();  ///< mean centre distance of a contact
    double mean_mass = std::numeric_limits<double>::quiet_NaN();  ///< mean largest cluster, discs
    PowerLawFit mass_radius;
    PowerLawFit mass_radius_centre;
    PowerLawFit box_counting;
};

/// The region a point set lives in: [x0, x1] x [y0, y1].
struct FractalWindow {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// Fractal fits of one point set (one cluster), no averaging over runs
/// (runs_mean and runs_ci95 stay NaN). Scales run geometrically (ratio
/// 2^(1/4)) from rmin to rmax. Sandbox: `centres` distinct points drawn at
/// random (stream `seed`); box counting: boxes anchored at the origin.
PowerLawFit sandbox_dimension(std::span<const double> x, std::span<const double> y, const FractalWindow& window,
                              double rmin, double rmax, std::size_t centres = 64, std::uint64_t seed = 1);
PowerLawFit mass_radius_dimension(std::span<const double> x, std::span<const double> y, double rmin, double rmax);
PowerLawFit box_counting_dimension(std::span<const double> x, std::span<const double> y, double origin_x,
                                   double origin_y, double emin, double emax);

}  // namespace pourpack
