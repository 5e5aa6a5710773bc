// The volume of a sphere inside a vertical cylinder and a slab z0 <= z <= z1
// (the interior window of a cylindrical container, and the annuli of its
// radial profile). No elementary closed form: it is the integral over z of
// the area the sphere's disc section (radius sqrt(r^2 - (z - cz)^2)) shares
// with the cylinder's disc, a circle-circle lens in closed form (lens_area).
// That area is smooth in z except where the section's radius passes
// |R - e| or R + e (e: the centre's distance from the axis), where one circle
// starts to contain the other or they stop meeting: a square-root kink. The
// integral is split at those heights and each piece integrated by tanh-sinh
// quadrature, which keeps its accuracy with such end-point behaviour.

#include <algorithm>
#include <array>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <numbers>
#include <utility>

#include "pourpack/analysis.hpp"

namespace pourpack {

double sphere_cylinder_volume(const double c[3], double r, double axis_x, double axis_y, double radius, double z0,
                              double z1) {
    const double lo = std::max(z0, c[2] - r), hi = std::min(z1, c[2] + r);
    if (!(lo < hi) || !(radius > 0.0) || !(r > 0.0)) return 0.0;
    const double e = std::hypot(c[0] - axis_x, c[1] - axis_y);
    if (e - r >= radius) return 0.0;
    if (e + r <= radius) {
        // Wholly inside the cylinder: the slab's cut in closed form (caps).
        const auto below = [&](double z) {
            const double h = std::clamp(z - (c[2] - r), 0.0, 2.0 * r);
            return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
        };
        return below(hi) - below(lo);
    }
    std::array<double, 6> cuts{lo, hi};
    std::size_t m = 2;
    for (const double rho : {std::abs(radius - e), radius + e}) {
        if (!(rho < r)) continue;
        const double h = std::sqrt((r - rho) * (r + rho));
        for (const double z : {c[2] - h, c[2] + h})
            if (z > lo && z < hi) cuts[m++] = z;
    }
    // At most six heights: an insertion sort (std::sort on so small an array
    // trips GCC's -Warray-bounds in its 16-element insertion threshold).
    for (std::size_t i = 1; i < m; ++i)
        for (std::size_t k = i; k > 0 && cuts[k] < cuts[k - 1]; --k) std::swap(cuts[k], cuts[k - 1]);
    // One per thread: integrate() is not const (ensembles analyse on several threads).
    thread_local boost::math::quadrature::tanh_sinh<double> quadrature;
    const auto area = [&](double z) {
        const double u = z - c[2];
        return lens_area(std::sqrt(std::max(0.0, (r - u) * (r + u))), radius, e);
    };
    double v = 0.0;
    for (std::size_t k = 0; k + 1 < m; ++k)
        if (cuts[k + 1] > cuts[k]) v += quadrature.integrate(area, cuts[k], cuts[k + 1], 1e-13);
    return v;
}

}  // namespace pourpack
