#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "pourpack/analysis.hpp"
#include "pourpack/error.hpp"
#include "pourpack/coordination.hpp"

namespace pourpack {

namespace {

CoordinationSummary summarize(const std::vector<std::uint32_t>& f, const std::vector<std::uint8_t>& mask) {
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

// Classes of radius: one per distinct radius when there are few (a mixture),
// else equal bins of [rmin, rmax].
std::vector<RadiusClass> radius_classes(const Packing& p, const std::vector<std::uint32_t>& f,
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
        sum[k] += f[i];
    }
    for (std::size_t k = 0; k < classes.size(); ++k)
        classes[k].mean_coordination = classes[k].count ? sum[k] / static_cast<double>(classes[k].count) : 0.0;
    return classes;
}

// Profiles against d = distance to the nearest of floor, left and right wall,
// in the region below y_top. Region(d) = [d, L - d] x [d, y_top]: the band
// [d_k, d_k+1) is Region(d_k) minus Region(d_k+1), so its disc area is the
// difference of the exact disc areas inside the two rectangles. A disc is
// wholly inside Region(d) up to d_full and wholly outside from d_none on, so
// only the O(r / bin) edges in between need the exact area.
std::vector<ProfileBin> profiles(const Packing& p, const std::vector<std::uint32_t>& f, double bin, double y_top) {
    const double L = p.box.width;
    // No bins past the farthest reach of a disc (they would all be empty):
    // the bins stay bounded by the discs, not by the box.
    double reach = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        reach = std::max(reach, std::min({p.x[i] + p.r[i], L - p.x[i] + p.r[i], p.y[i] + p.r[i]}));
    const double d_max = std::min({0.5 * L, y_top, reach});
    if (!(d_max > 0.0) || !(bin > 0.0)) return {};
    constexpr double kMaxBins = 1e7;
    if (!(d_max / bin <= kMaxBins))
        throw InputError("profile bin " + std::to_string(bin) + " is too small: " + std::to_string(d_max / bin) +
                         " bins (at most 1e7)");
    const auto bins = static_cast<std::size_t>(std::ceil(d_max / bin));
    std::vector<double> edge(bins + 1);
    for (std::size_t k = 0; k <= bins; ++k) edge[k] = std::min(d_max, static_cast<double>(k) * bin);
    auto region = [&](double d) { return std::max(0.0, L - 2 * d) * std::max(0.0, y_top - d); };

    std::vector<double> full(bins + 2, 0.0);  // difference array of whole-disc areas
    std::vector<double> partial(bins + 1, 0.0);
    std::vector<double> fsum(bins, 0.0);
    std::vector<std::size_t> count(bins, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.x[i], y = p.y[i], r = p.r[i];
        if (y - r >= y_top) continue;
        const double d_none = std::min({x + r, L - x + r, y + r});
        std::size_t k = 0;
        if (y + r <= y_top) {
            const double d_full = std::min({x - r, L - x - r, y - r});
            if (d_full >= 0.0) {
                const auto k_full = std::min(bins, static_cast<std::size_t>(std::floor(d_full / bin)));
                full[0] += std::numbers::pi * r * r;
                full[k_full + 1] -= std::numbers::pi * r * r;
                k = k_full + 1;
            }
        }
        for (; k <= bins && edge[k] < d_none; ++k)
            partial[k] += disc_rectangle_area(x, y, r, edge[k], L - edge[k], edge[k], y_top);
        if (y <= y_top) {
            const double d = std::min({x, L - x, y});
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
        const double band = region(edge[k]) - region(edge[k + 1]);
        out[k] = {edge[k], edge[k + 1], band > 0 ? (inside[k] - inside[k + 1]) / band : 0.0, count[k],
                  count[k] ? fsum[k] / static_cast<double>(count[k]) : 0.0};
    }
    return out;
}

}  // namespace

PackingAnalysis::PackingAnalysis(AnalysisOptions options) : options_(options) {}

void PackingAnalysis::compute(const Packing& p, const ContactGraph& g) {
    AnalysisResult& a = result_;
    a = AnalysisResult{};
    a.n = p.size();
    a.width = p.box.width;
    a.height = p.box.has_lid() ? p.box.height : p.top();
    a.rmin = p.min_radius();
    a.rmax = p.max_radius();
    a.polydisperse = a.rmin != a.rmax;
    a.packing_fraction = p.packing_fraction();
    double lenses = 0.0;
    for (const Edge& e : g.edges())
        if (e.row < a.n)
            lenses += lens_area(p.r[e.row], p.r[e.col], std::hypot(p.x[e.row] - p.x[e.col], p.y[e.row] - p.y[e.col]));
    a.packing_fraction_union = a.packing_fraction - (a.width * a.height > 0 ? lenses / (a.width * a.height) : 0.0);
    a.zone = options_.zone;
    a.dimension = p.box.dimension;
    a.wall_contacts = g.wall_contacts();
    if (a.n == 0) return;

    const double band = options_.zone * a.rmax;
    const double y_top = lowest_surface(p) - band;
    a.window = {band, a.width - band, band, y_top};
    const double window_area = std::max(0.0, a.window[1] - a.window[0]) * std::max(0.0, a.window[3] - a.window[2]);
    if (window_area > 0.0) {
        double area = 0.0;
        for (std::size_t i = 0; i < a.n; ++i)
            area += disc_rectangle_area(p.x[i], p.y[i], p.r[i], a.window[0], a.window[1], a.window[2], a.window[3]);
        a.packing_fraction_interior = area / window_area;
    }

    const std::vector<std::uint32_t> f = g.coordination();
    const std::vector<std::uint8_t> mask = interior_mask(p, options_.zone);
    a.coordination = summarize(f, mask);
    a.coordination_all = summarize(f, {});
    a.interior_n = a.coordination.count;
    if (a.polydisperse) a.by_radius = radius_classes(p, f, mask, options_.radius_classes);
    a.profiles = profiles(p, f, options_.profile_bin * a.rmax, y_top);
}

}  // namespace pourpack
