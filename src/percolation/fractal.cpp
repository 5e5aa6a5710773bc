// Fractal dimension of a point set: mass-radius and box counting.
#include "percolation/fractal.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "percolation/random_order.hpp"
#include "pourpack/error.hpp"
#include "pourpack/percolation/fractal.hpp"

namespace pourpack {

namespace percolation_detail {

std::vector<double> geometric_scales(double rmin, double rmax) {
    std::vector<double> s;
    if (!(rmin > 0.0) || !std::isfinite(rmin) || !std::isfinite(rmax) || rmax < rmin) return s;
    const double ratio = std::pow(2.0, 0.25);
    // Scale by index rather than by repeated multiplication, so the values do
    // not drift; the small slack keeps rmax itself when it is on the grid.
    for (int j = 0;; ++j) {
        const double r = rmin * std::pow(ratio, j);
        if (r > rmax * (1.0 + 1e-12)) break;
        s.push_back(r);
    }
    return s;
}

void mass_profile(const Points& p, std::span<const double> radii, std::vector<double>& out) {
    out.assign(radii.size(), 0.0);
    const std::size_t m = p.size();
    if (m == 0) return;
    const int D = p.dimension;
    std::array<double, 3> centre{0.0, 0.0, 0.0};
    for (int a = 0; a < D; ++a) {
        double sum = 0.0;
        for (std::size_t i = 0; i < m; ++i) sum += p.c[static_cast<std::size_t>(a)][i];
        centre[static_cast<std::size_t>(a)] = sum / static_cast<double>(m);
    }
    std::vector<double> d2(m);
    for (std::size_t i = 0; i < m; ++i) {
        double s2 = 0.0;
        for (int a = 0; a < D; ++a) {
            const double d = p.c[static_cast<std::size_t>(a)][i] - centre[static_cast<std::size_t>(a)];
            s2 += d * d;
        }
        d2[i] = s2;
    }
    std::sort(d2.begin(), d2.end());
    for (std::size_t j = 0; j < radii.size(); ++j) {
        const double r2 = radii[j] * radii[j];
        out[j] = static_cast<double>(std::upper_bound(d2.begin(), d2.end(), r2) - d2.begin());
    }
}

void sandbox_profile(const Points& p, const Window& window, std::span<const double> radii,
                     std::span<const std::size_t> centres, std::vector<double>& sum, std::vector<double>& count) {
    sum.resize(radii.size(), 0.0);
    count.resize(radii.size(), 0.0);
    const std::size_t m = p.size();
    if (m == 0 || radii.empty()) return;
    const int D = p.dimension;
    std::vector<double> r2(radii.size());
    for (std::size_t j = 0; j < radii.size(); ++j) r2[j] = radii[j] * radii[j];
    std::vector<double> hist(radii.size());
    for (const std::size_t k : centres) {
        double reach = std::numeric_limits<double>::infinity();
        for (int a = 0; a < D; ++a) {
            const auto ua = static_cast<std::size_t>(a);
            if (p.period[ua] > 0.0) continue;  // no wall along a wrapping axis
            const double ca = p.c[ua][k];
            reach = std::min(reach, std::min(ca - window.lo[ua], window.hi[ua] - ca));
        }
        const auto usable = static_cast<std::size_t>(std::upper_bound(radii.begin(), radii.end(), reach) - radii.begin());
        if (usable == 0) continue;
        const double far = r2[usable - 1];
        std::fill(hist.begin(), hist.begin() + static_cast<std::ptrdiff_t>(usable), 0.0);
        for (std::size_t i = 0; i < m; ++i) {
            double d2 = 0.0;
            for (int a = 0; a < D; ++a) {
                const auto ua = static_cast<std::size_t>(a);
                const double d = p.delta(a, p.c[ua][k], p.c[ua][i]);
                d2 += d * d;
            }
            if (d2 > far) continue;
            // First radius with r^2 >= d2: the point counts from there on.
            ++hist[static_cast<std::size_t>(std::lower_bound(r2.begin(), r2.begin() + static_cast<std::ptrdiff_t>(usable), d2) - r2.begin())];
        }
        double cumulative = 0.0;
        for (std::size_t j = 0; j < usable; ++j) {
            cumulative += hist[j];
            sum[j] += cumulative;
            count[j] += 1.0;
        }
    }
}

std::vector<std::size_t> sample_indices(std::size_t m, std::size_t count, std::uint64_t seed) {
    std::vector<std::size_t> idx(m);
    for (std::size_t i = 0; i < m; ++i) idx[i] = i;
    if (count >= m) return idx;
    SplitMix64 rng(seed);
    for (std::size_t i = 0; i < count; ++i) std::swap(idx[i], idx[i + static_cast<std::size_t>(bounded(rng, m - i))]);
    idx.resize(count);
    return idx;
}

void box_profile(const Points& p, const std::array<double, 3>& origin, std::span<const double> sides,
                 std::vector<double>& out) {
    out.assign(sides.size(), 0.0);
    const std::size_t m = p.size();
    if (m == 0) return;
    const int D = p.dimension;
    // Box indices packed in one word: 32 bits per axis in 2D, 21 in 3D.
    const unsigned bits = D == 3 ? 21u : 32u;
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
    std::vector<std::uint64_t> keys(m);
    for (std::size_t j = 0; j < sides.size(); ++j) {
        const double e = sides[j];
        for (std::size_t i = 0; i < m; ++i) {
            // Points left of or below the origin go to box 0 (they cannot be
            // far: the origin is the minimum minus half a spacing).
            std::uint64_t key = 0;
            for (int a = 0; a < D; ++a) {
                const auto ua = static_cast<std::size_t>(a);
                const auto b = static_cast<std::uint64_t>(std::max(0.0, std::floor((p.c[ua][i] - origin[ua]) / e)));
                key = (key << bits) | (b & mask);
            }
            keys[i] = key;
        }
        std::sort(keys.begin(), keys.end());
        out[j] = static_cast<double>(std::unique(keys.begin(), keys.end()) - keys.begin());
    }
}

LineFit fit_log_log(std::span<const double> scale, std::span<const double> value) {
    std::vector<double> lx, ly;
    for (std::size_t j = 0; j < scale.size() && j < value.size(); ++j) {
        if (value[j] > 0.0 && scale[j] > 0.0) {
            lx.push_back(std::log(scale[j]));
            ly.push_back(std::log(value[j]));
        }
    }
    return fit_line(lx, ly);
}

}  // namespace percolation_detail

namespace {

void check_sizes(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size())
        throw InputError("fractal dimension: " + std::to_string(x.size()) + " abscissae but " +
                         std::to_string(y.size()) + " ordinates");
}

percolation_detail::Points plane(std::span<const double> x, std::span<const double> y) {
    percolation_detail::Points p;
    p.c = {x, y, {}};
    return p;
}

PowerLawFit one_fit(std::vector<double> scales, std::vector<double> values, double sign) {
    PowerLawFit f;
    const LineFit line = percolation_detail::fit_log_log(scales, values);
    f.defined = std::isfinite(line.slope);
    f.exponent = sign * line.slope;
    f.error = line.error;
    f.scale = std::move(scales);
    f.value = std::move(values);
    return f;
}

}  // namespace

PowerLawFit mass_radius_dimension(std::span<const double> x, std::span<const double> y, double rmin, double rmax) {
    check_sizes(x, y);
    std::vector<double> scales = percolation_detail::geometric_scales(rmin, rmax);
    std::vector<double> values;
    percolation_detail::mass_profile(plane(x, y), scales, values);
    return one_fit(std::move(scales), std::move(values), 1.0);
}

PowerLawFit sandbox_dimension(std::span<const double> x, std::span<const double> y, const FractalWindow& window,
                              double rmin, double rmax, std::size_t centres, std::uint64_t seed) {
    check_sizes(x, y);
    std::vector<double> scales = percolation_detail::geometric_scales(rmin, rmax);
    std::vector<double> sum, count;
    percolation_detail::Window w;
    w.lo = {window.x0, window.y0, 0.0};
    w.hi = {window.x1, window.y1, 0.0};
    const std::vector<std::size_t> picked = percolation_detail::sample_indices(x.size(), centres, seed);
    percolation_detail::sandbox_profile(plane(x, y), w, scales, picked, sum, count);
    for (std::size_t j = 0; j < scales.size(); ++j) sum[j] = count[j] > 0.0 ? sum[j] / count[j] : 0.0;
    return one_fit(std::move(scales), std::move(sum), 1.0);
}

PowerLawFit box_counting_dimension(std::span<const double> x, std::span<const double> y, double origin_x,
                                   double origin_y, double emin, double emax) {
    check_sizes(x, y);
    std::vector<double> scales = percolation_detail::geometric_scales(emin, emax);
    std::vector<double> values;
    percolation_detail::box_profile(plane(x, y), {origin_x, origin_y, 0.0}, scales, values);
    return one_fit(std::move(scales), std::move(values), -1.0);
}

}  // namespace pourpack
