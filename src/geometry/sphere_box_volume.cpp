// The volume of a sphere cut by an axis-aligned box, and of the lens two
// spheres share. The box volume is the integral over z of the area of the
// disc cross-section (radius sqrt(r^2 - (z - cz)^2)) inside the rectangle,
// which is closed form (disc_rectangle_area). That area is smooth in z except
// where the cross-section's radius passes an edge's or a corner's distance
// from the centre (there it has a (z - z_k)^(3/2) kink); the integral is split
// at those heights and each piece integrated by tanh-sinh quadrature, which
// converges fast even with such end-point behaviour (relative error ~1e-13).

#include <algorithm>
#include <array>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <numbers>

#include "pourpack/analysis.hpp"

namespace pourpack {

double lens_volume(double a, double b, double d) noexcept {
    if (d >= a + b) return 0.0;
    if (d <= std::abs(a - b)) {
        const double s = std::min(a, b);
        return 4.0 / 3.0 * std::numbers::pi * s * s * s;
    }
    const double t = a + b - d;
    return std::numbers::pi * t * t * (d * d + 2.0 * d * (a + b) - 3.0 * (a - b) * (a - b)) / (12.0 * d);
}

double sphere_box_volume(const double c[3], double r, const double lo[3], const double hi[3]) {
    const double z0 = std::max(lo[2], c[2] - r), z1 = std::min(hi[2], c[2] + r);
    if (!(z1 > z0)) return 0.0;
    if (c[0] - r >= lo[0] && c[0] + r <= hi[0] && c[1] - r >= lo[1] && c[1] + r <= hi[1]) {
        // No side cut: spherical caps in closed form.
        const auto below = [&](double z) {  // volume of the sphere below height z
            const double h = std::clamp(z - (c[2] - r), 0.0, 2.0 * r);
            return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
        };
        return below(z1) - below(z0);
    }
    if (c[0] + r <= lo[0] || c[0] - r >= hi[0] || c[1] + r <= lo[1] || c[1] - r >= hi[1]) return 0.0;
    // Heights where the cross-section's radius equals the distance from the
    // centre to an edge line or a corner of the rectangle.
    const double dx[2] = {std::abs(c[0] - lo[0]), std::abs(c[0] - hi[0])};
    const double dy[2] = {std::abs(c[1] - lo[1]), std::abs(c[1] - hi[1])};
    std::array<double, 2 + 2 * 8> cuts{};
    std::size_t m = 0;
    cuts[m++] = z0;
    cuts[m++] = z1;
    auto add = [&](double d) {
        if (!(d < r)) return;
        const double h = std::sqrt((r - d) * (r + d));
        for (const double z : {c[2] - h, c[2] + h})
            if (z > z0 && z < z1) cuts[m++] = z;
    };
    for (const double d : dx) add(d);
    for (const double d : dy) add(d);
    for (const double a : dx)
        for (const double b : dy) add(std::hypot(a, b));
    std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(m));
    // One per thread: integrate() is not const (ensembles analyse on several threads).
    thread_local boost::math::quadrature::tanh_sinh<double> quadrature;
    const auto area = [&](double z) {
        const double u = z - c[2];
        const double rho = std::sqrt(std::max(0.0, (r - u) * (r + u)));
        return disc_rectangle_area(c[0], c[1], rho, lo[0], hi[0], lo[1], hi[1]);
    };
    double v = 0.0;
    for (std::size_t k = 0; k + 1 < m; ++k)
        if (cuts[k + 1] > cuts[k]) v += quadrature.integrate(area, cuts[k], cuts[k + 1], 1e-13);
    return v;
}

}  // namespace pourpack
