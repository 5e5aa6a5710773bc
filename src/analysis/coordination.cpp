#include "pourpack/coordination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pourpack {

namespace {

// The top surface sampled in columns of width >= 2 Rmax: the highest disc top
// whose centre lies in each column.
struct Surface {
    double width;
    std::vector<double> height;
    std::size_t column_of(double x) const noexcept {
        return static_cast<std::size_t>(std::clamp(x / width, 0.0, static_cast<double>(height.size() - 1)));
    }
};

// At most a few columns per disc, so that a sparse packing in a very wide box
// does not get a surface array that grows with the box.
Surface top_surface(const Packing& p) {
    const double L = p.box.width;
    const double fit = std::clamp(std::floor(L / (2.0 * p.max_radius())), 1.0,
                                  4.0 * static_cast<double>(p.size()) + 16.0);
    const auto columns = static_cast<std::size_t>(fit);
    Surface s{L / static_cast<double>(columns), std::vector<double>(columns, 0.0)};
    for (std::size_t i = 0; i < p.size(); ++i) {
        double& h = s.height[s.column_of(p.x[i])];
        h = std::max(h, p.y[i] + p.r[i]);
    }
    return s;
}

}  // namespace

double lowest_surface(const Packing& p) {
    if (p.size() == 0) return 0.0;
    const Surface s = top_surface(p);
    const double low = *std::min_element(s.height.begin(), s.height.end());
    return p.box.has_lid() ? std::min(low, p.box.height) : low;
}

std::vector<std::uint8_t> interior_mask(const Packing& p, double zone) {
    const std::size_t n = p.size();
    std::vector<std::uint8_t> mask(n, 0);
    if (n == 0) return mask;
    const double band = zone * p.max_radius();
    const double L = p.box.width;
    const Surface surface = top_surface(p);
    const double lid = p.box.has_lid() ? p.box.height : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const double x = p.x[i], y = p.y[i];
        if (x < band || x > L - band || y < band || y > lid - band) continue;
        const std::size_t c0 = surface.column_of(x - band), c1 = surface.column_of(x + band);
        double top = std::numeric_limits<double>::infinity();
        for (std::size_t c = c0; c <= c1; ++c) top = std::min(top, surface.height[c]);
        if (y <= top - band) mask[i] = 1;
    }
    return mask;
}

CoordinationStats coordination_stats(const std::vector<std::uint32_t>& f, const std::vector<std::uint8_t>& mask) {
    CoordinationStats s;
    double sum = 0.0;
    s.min = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        ++s.count;
        sum += f[i];
        s.min = std::min(s.min, f[i]);
        s.max = std::max(s.max, f[i]);
    }
    if (s.count == 0) s.min = 0;
    else s.mean = sum / static_cast<double>(s.count);
    return s;
}

}  // namespace pourpack
