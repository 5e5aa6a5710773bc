// The radial profile of a cylindrical container (issue 16 item 5): packing
// fraction and mean coordination against the distance d from the curved wall,
// over a slab z0 <= z <= z1, in annuli [d_k, d_k+1) out to the axis. The
// annulus is the cylinder of radius Rc - d_k minus that of radius Rc - d_k+1,
// so its particle volume is the difference of the exact volumes inside the two
// (sphere_cylinder_volume); a sphere is wholly inside the cylinder of radius
// Rc - d while d <= its wall gap, wholly outside from Rc - e + r on, so only
// the O(r / bin) edges in between need the quadrature. Coordination is binned
// by the centre's distance, for centres in the slab.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "pourpack/analysis.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

std::vector<ProfileBin> radial_profile(const Packing& p, const std::vector<std::uint32_t>& f, double bin, double z0,
                                       double z1) {
    const double rc = p.box.cyl_radius;
    if (!p.box.cylinder || !(rc > 0.0) || !(bin > 0.0) || !(z1 > z0)) return {};
    constexpr double kMaxBins = 1e7;
    if (!(rc / bin <= kMaxBins))
        throw InputError("radial bin " + std::to_string(bin) + " is too small: " + std::to_string(rc / bin) +
                         " bins (at most 1e7)");
    const auto bins = static_cast<std::size_t>(std::ceil(rc / bin));
    std::vector<double> edge(bins + 1);
    for (std::size_t k = 0; k <= bins; ++k) edge[k] = std::min(rc, static_cast<double>(k) * bin);

    std::vector<double> full(bins + 2, 0.0);  // difference array of whole (slab-cut) sphere volumes
    std::vector<double> partial(bins + 1, 0.0);
    std::vector<double> fsum(bins, 0.0);
    std::vector<std::size_t> count(bins, 0);
    const std::vector<double>& h = p.height();
    double c[3];
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.r[i];
        if (h[i] + r <= z0 || h[i] - r >= z1) continue;
        p.centre(i, c);
        const double e = std::hypot(c[0] - rc, c[1] - rc);
        const double d_full = rc - e - r, d_none = rc - e + r;
        std::size_t k = 0;
        if (d_full >= 0.0) {
            // Inside every cylinder of radius >= e + r: the slab's cut of the
            // whole sphere (sphere_cylinder_volume's closed form).
            const double whole = sphere_cylinder_volume(c, r, rc, rc, rc, z0, z1);
            const auto k_full = std::min(bins, static_cast<std::size_t>(std::floor(d_full / bin)));
            full[0] += whole;
            full[k_full + 1] -= whole;
            k = k_full + 1;
        }
        for (; k <= bins && edge[k] < d_none; ++k) partial[k] += sphere_cylinder_volume(c, r, rc, rc, rc - edge[k], z0, z1);
        if (h[i] >= z0 && h[i] <= z1) {
            // A sphere touching the wall has its centre r from it; rounding
            // may put it a hair nearer, into the bin below: it belongs at r.
            double d = std::max(0.0, rc - e);
            if (d < r && d > r - 1e-9 * std::max(r, rc)) d = r;
            const auto b = std::min(bins - 1, static_cast<std::size_t>(d / bin));
            fsum[b] += f[i];
            ++count[b];
        }
    }
    std::vector<double> inside(bins + 1);
    double run = 0.0;
    for (std::size_t k = 0; k <= bins; ++k) {
        run += full[k];
        inside[k] = run + partial[k];
    }
    std::vector<ProfileBin> out(bins);
    for (std::size_t k = 0; k < bins; ++k) {
        const double a = rc - edge[k], b = rc - edge[k + 1];
        const double volume = std::numbers::pi * (a - b) * (a + b) * (z1 - z0);
        out[k] = {edge[k], edge[k + 1], volume > 0 ? (inside[k] - inside[k + 1]) / volume : 0.0, count[k],
                  count[k] ? fsum[k] / static_cast<double>(count[k]) : 0.0};
    }
    return out;
}

std::string radial_profile_csv(const std::vector<ProfileBin>& bins) {
    std::string out = "d_lo,d_hi,packing_fraction,mean_coordination,count\n";
    char line[160];
    for (const ProfileBin& b : bins) {
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%zu\n", b.d_lo, b.d_hi, b.packing_fraction,
                      b.mean_coordination, b.count);
        out += line;
    }
    return out;
}

}  // namespace pourpack
