#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "pourpack/analysis.hpp"
#include "pourpack/bond_order.hpp"
#include "pourpack/error.hpp"
#include "pourpack/coordination.hpp"

namespace pourpack {

namespace {

// The boundary geometry both dimensions share: distances to the floor and
// the side walls that exist (a periodic axis has none), and the measure
// (area in 2D, volume in 3D) of a particle inside the region Region(d, top)
// of the points at least d from them and below `top`. In a cylinder the side
// walls are its one curved wall: Region(d, top) is the coaxial cylinder of
// radius Rc - d from d to top.
struct Boundary {
    const Packing& p;
    int up;  // the axis of gravity

    explicit Boundary(const Packing& packing) : p(packing), up(packing.dimension() - 1) {}

    double full(double r) const noexcept {
        return up == 2 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
    }
    /// Each distance of centre c to the floor and the side walls, in turn.
    template <class F>
    void distances(const double* c, F&& f) const {
        if (p.box.cylinder) {
            f(p.box.cyl_radius - std::hypot(c[0] - p.box.cyl_radius, c[1] - p.box.cyl_radius));
            f(c[up]);
            return;
        }
        for (int a = 0; a < up; ++a)
            if (!p.box.wraps(a)) {
                f(c[a]);
                f(p.box.extent(a) - c[a]);
            }
        f(c[up]);
    }
    double region(double d, double top) const noexcept {
        if (p.box.cylinder) {
            const double rho = std::max(0.0, p.box.cyl_radius - d);
            return std::numbers::pi * rho * rho * std::max(0.0, top - d);
        }
        double m = 1.0;
        for (int a = 0; a < up; ++a) m *= p.box.wraps(a) ? p.box.extent(a) : std::max(0.0, p.box.extent(a) - 2 * d);
        return m * std::max(0.0, top - d);
    }
    double inside(std::size_t i, double d, double top) const {
        if (up == 1) return disc_rectangle_area(p.x[i], p.y[i], p.r[i], d, p.box.width - d, d, top);
        constexpr double kInf = std::numeric_limits<double>::infinity();
        double c[3], lo[3], hi[3];
        p.centre(i, c);
        if (p.box.cylinder)
            return sphere_cylinder_volume(c, p.r[i], p.box.cyl_radius, p.box.cyl_radius, p.box.cyl_radius - d, d, top);
        for (int a = 0; a < 2; ++a) {
            lo[a] = p.box.wraps(a) ? -kInf : d;
            hi[a] = p.box.wraps(a) ? kInf : p.box.extent(a) - d;
        }
        lo[2] = d;
        hi[2] = top;
        return sphere_box_volume(c, p.r[i], lo, hi);
    }
};

// Profiles against d = distance to the nearest of floor and side walls, in
// the region below `top`. In 2D Region(d) = [d, L - d] x [d, top] (3D: also
// [d, W - d] along y): the band [d_k, d_k+1) is Region(d_k) minus
// Region(d_k+1), so its particle measure is the difference of the exact
// measures inside the two regions. A particle is wholly inside Region(d) up
// to d_full and wholly outside from d_none on, so only the O(r / bin) edges
// in between need the exact measure.
std::vector<ProfileBin> profiles(const Packing& p, const std::vector<std::uint32_t>& f, double bin, double y_top) {
    const Boundary boundary(p);
    const std::vector<double>& h = p.height();
    // No bins past the farthest reach of a particle (they would all be
    // empty): the bins stay bounded by the particles, not by the box.
    double reach = 0.0;
    double c[3];
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.centre(i, c);
        double d_none = std::numeric_limits<double>::infinity();
        boundary.distances(c, [&](double d) { d_none = std::min(d_none, d + p.r[i]); });
        reach = std::max(reach, d_none);
    }
    double d_max = std::min(y_top, reach);
    for (int a = 0; a < boundary.up; ++a)
        if (!p.box.wraps(a)) d_max = std::min(d_max, 0.5 * p.box.extent(a));
    if (!(d_max > 0.0) || !(bin > 0.0)) return {};
    constexpr double kMaxBins = 1e7;
    if (!(d_max / bin <= kMaxBins))
        throw InputError("profile bin " + std::to_string(bin) + " is too small: " + std::to_string(d_max / bin) +
                         " bins (at most 1e7)");
    const auto bins = static_cast<std::size_t>(std::ceil(d_max / bin));
    std::vector<double> edge(bins + 1);
    for (std::size_t k = 0; k <= bins; ++k) edge[k] = std::min(d_max, static_cast<double>(k) * bin);

    std::vector<double> full(bins + 2, 0.0);  // difference array of whole-particle measures
    std::vector<double> partial(bins + 1, 0.0);
    std::vector<double> fsum(bins, 0.0);
    std::vector<std::size_t> count(bins, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.r[i], y = h[i];
        if (y - r >= y_top) continue;
        p.centre(i, c);
        double d_none = std::numeric_limits<double>::infinity(), d_full = d_none, d_centre = d_none;
        boundary.distances(c, [&](double d) {
            d_none = std::min(d_none, d + r);
            d_full = std::min(d_full, d - r);
            d_centre = std::min(d_centre, d);
        });
        std::size_t k = 0;
        if (y + r <= y_top && d_full >= 0.0) {
            const auto k_full = std::min(bins, static_cast<std::size_t>(std::floor(d_full / bin)));
            full[0] += boundary.full(r);
            full[k_full + 1] -= boundary.full(r);
            k = k_full + 1;
        }
        for (; k <= bins && edge[k] < d_none; ++k) partial[k] += boundary.inside(i, edge[k], y_top);
        if (y <= y_top) {
            // A sphere touching the curved wall may come out a hair nearer
            // than r by rounding (radial_profile.cpp): it belongs at r.
            if (p.box.cylinder && d_centre < r && d_centre > r - 1e-9 * std::max(r, p.box.cyl_radius)) d_centre = r;
            const auto b = std::min(bins - 1, static_cast<std::size_t>(d_centre / bin));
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
        const double band = boundary.region(edge[k], y_top) - boundary.region(edge[k + 1], y_top);
        out[k] = {edge[k], edge[k + 1], band > 0 ? (inside[k] - inside[k + 1]) / band : 0.0, count[k],
                  count[k] ? fsum[k] / static_cast<double>(count[k]) : 0.0};
    }
    return out;
}

}  // namespace

CoordinationSummary summarize_counts(const std::vector<std::uint32_t>& f, const std::vector<std::uint8_t>& mask) {
    CoordinationSummary s;
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        if (s.count == 0) s.min = s.max = f[i];
        ++s.count;
        sum += f[i];
        sum2 += static_cast<double>(f[i]) * f[i];
        s.min = std::min(s.min, f[i]);
        s.max = std::max(s.max, f[i]);
        ++s.histogram[f[i]];
    }
    if (s.count) {
        const double c = static_cast<double>(s.count);
        s.mean = sum / c;
        s.std = std::sqrt(std::max(0.0, sum2 / c - s.mean * s.mean));
    }
    return s;
}

std::vector<RadiusClass> radius_class_means(const Packing& p, const std::vector<double>& value,
                                            const std::vector<std::uint8_t>& mask, int bins) {
    std::set<double> distinct;
    for (double r : p.r) {
        distinct.insert(r);
        if (distinct.size() > static_cast<std::size_t>(bins)) break;
    }
    std::vector<RadiusClass> classes;
    std::vector<double> sum;
    if (distinct.size() <= static_cast<std::size_t>(bins)) {
        for (double r : distinct) classes.push_back({r, r, 0, 0.0});
    } else {
        const double lo = p.min_radius(), hi = p.max_radius(), w = (hi - lo) / bins;
        for (int k = 0; k < bins; ++k) classes.push_back({lo + k * w, k + 1 == bins ? hi : lo + (k + 1) * w, 0, 0.0});
    }
    sum.assign(classes.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!mask[i]) continue;
        // Last class whose lower bound is <= r.
        auto it = std::upper_bound(classes.begin(), classes.end(), p.r[i],
                                   [](double r, const RadiusClass& c) { return r < c.r_lo; });
        const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - classes.begin() - 1));
        ++classes[k].count;
        sum[k] += value[i];
    }
    for (std::size_t k = 0; k < classes.size(); ++k)
        classes[k].mean_coordination = classes[k].count ? sum[k] / static_cast<double>(classes[k].count) : 0.0;
    return classes;
}

PackingAnalysis::PackingAnalysis(AnalysisOptions options) : options_(options) {}

void PackingAnalysis::compute(const Packing& p, const ContactGraph& g) {
    AnalysisResult& a = result_;
    a = AnalysisResult{};
    const bool spheres = p.dimension() == 3;
    a.n = p.size();
    a.width = p.box.width;
    a.depth = spheres ? p.box.depth : 0.0;
    a.periodic = p.box.periodic;
    a.height = p.box.has_lid() ? p.box.height : p.top();
    a.rmin = p.min_radius();
    a.rmax = p.max_radius();
    a.polydisperse = a.rmin != a.rmax;
    a.packing_fraction = p.packing_fraction();
    a.cylinder = spheres && p.box.cylinder;
    a.cyl_radius = a.cylinder ? p.box.cyl_radius : 0.0;
    // The container's measure: a cylinder's own volume, not its bounding box's.
    const double box_measure = a.cylinder ? std::numbers::pi * a.cyl_radius * a.cyl_radius * a.height
                                          : a.width * a.height * (spheres ? a.depth : 1.0);
    double lenses = 0.0;
    for (const Edge& e : g.edges()) {
        if (e.row >= a.n) continue;
        const double dx = p.box.min_image(0, p.x[e.row] - p.x[e.col]);
        const double dy = p.box.min_image(1, p.y[e.row] - p.y[e.col]);
        if (spheres)
            lenses += lens_volume(p.r[e.row], p.r[e.col], std::sqrt(dx * dx + dy * dy + (p.z[e.row] - p.z[e.col]) * (p.z[e.row] - p.z[e.col])));
        else
            lenses += lens_area(p.r[e.row], p.r[e.col], std::hypot(dx, dy));
    }
    a.packing_fraction_union = a.packing_fraction - (box_measure > 0 ? lenses / box_measure : 0.0);
    a.zone = options_.zone;
    a.dimension = p.box.dimension;
    a.wall_contacts = g.wall_contacts();
    if (a.n == 0) return;

    const double band = options_.zone * a.rmax;
    const double y_top = lowest_surface(p) - band;
    const Boundary boundary(p);
    // The window: band away from the floor and each side wall (a periodic
    // axis is kept whole), up to band below the lowest point of the surface.
    double window_measure = std::max(0.0, y_top - band);
    for (int ax = 0; ax < boundary.up; ++ax) {
        const double lo = p.box.wraps(ax) ? 0.0 : band, hi = p.box.wraps(ax) ? p.box.extent(ax) : p.box.extent(ax) - band;
        a.window[static_cast<std::size_t>(2 * ax)] = lo;
        a.window[static_cast<std::size_t>(2 * ax + 1)] = hi;
        window_measure *= std::max(0.0, hi - lo);
    }
    a.window[static_cast<std::size_t>(2 * boundary.up)] = band;
    a.window[static_cast<std::size_t>(2 * boundary.up + 1)] = y_top;
    if (a.cylinder) {
        // The coaxial cylinder of radius Rc - band; window[0..3] its bounding square.
        const double rc = a.cyl_radius, rw = std::max(0.0, rc - band);
        a.window_radius = rw;
        a.window[0] = a.window[2] = rc - rw;
        a.window[1] = a.window[3] = rc + rw;
        window_measure = std::numbers::pi * rw * rw * std::max(0.0, y_top - band);
    }
    if (window_measure > 0.0) {
        double measure = 0.0;
        if (a.cylinder) {
            double c[3];
            for (std::size_t i = 0; i < a.n; ++i) {
                p.centre(i, c);
                measure += sphere_cylinder_volume(c, p.r[i], a.cyl_radius, a.cyl_radius, a.window_radius, band, y_top);
            }
        } else if (!spheres) {
            for (std::size_t i = 0; i < a.n; ++i)
                measure += disc_rectangle_area(p.x[i], p.y[i], p.r[i], a.window[0], a.window[1], a.window[2], a.window[3]);
        } else {
            double lo[3], hi[3], c[3];
            for (int ax = 0; ax < 3; ++ax) {
                const bool whole = p.box.wraps(ax);  // wrapped parts of a sphere come back inside
                lo[ax] = whole ? -std::numeric_limits<double>::infinity() : a.window[static_cast<std::size_t>(2 * ax)];
                hi[ax] = whole ? std::numeric_limits<double>::infinity() : a.window[static_cast<std::size_t>(2 * ax + 1)];
            }
            for (std::size_t i = 0; i < a.n; ++i) {
                p.centre(i, c);
                measure += sphere_box_volume(c, p.r[i], lo, hi);
            }
        }
        a.packing_fraction_interior = measure / window_measure;
    }

    const std::vector<std::uint32_t> f = g.coordination();
    const std::vector<std::uint8_t> mask = interior_mask(p, options_.zone);
    a.coordination = summarize_counts(f, mask);
    a.coordination_all = summarize_counts(f, {});
    a.interior_n = a.coordination.count;
    if (a.polydisperse)
        a.by_radius = radius_class_means(p, std::vector<double>(f.begin(), f.end()), mask, options_.radius_classes);
    if (options_.profiles) a.profiles = profiles(p, f, options_.profile_bin * a.rmax, y_top);
    if (options_.profiles && a.cylinder) a.radial_profile = radial_profile(p, f, options_.radial_bin * a.rmax, band, y_top);
    if (options_.bond_order) {
        BondOrder order(6);
        order.compute(p, g);
        a.bond_order_mean = order.mean(mask);
    }
}

}  // namespace pourpack
