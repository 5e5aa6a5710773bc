#include "pourpack/coordination.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pourpack {

namespace {

// The top surface sampled in columns of side >= 2 Rmax over the base (x in
// 2D; x and y in 3D): the highest particle top whose centre lies in each
// column.
struct Surface {
    std::array<std::size_t, 2> count{1, 1};
    std::array<double, 2> side{1.0, 1.0};
    std::vector<double> height;
    std::size_t along(int a, double v) const noexcept {
        const auto k = static_cast<std::size_t>(a);
        return static_cast<std::size_t>(std::clamp(v / side[k], 0.0, static_cast<double>(count[k] - 1)));
    }
    double at(std::size_t cx, std::size_t cy) const noexcept { return height[cy * count[0] + cx]; }
};

// At most a few columns per particle, so that a sparse packing in a very wide
// box does not get a surface array that grows with the box.
Surface top_surface(const Packing& p) {
    const int base_axes = p.dimension() - 1;
    const double cap = 4.0 * static_cast<double>(p.size()) + 16.0;
    std::array<double, 2> fit{1.0, 1.0};
    for (int a = 0; a < base_axes; ++a)
        fit[static_cast<std::size_t>(a)] = std::clamp(std::floor(p.box.extent(a) / (2.0 * p.max_radius())), 1.0, cap);
    while (fit[0] * fit[1] > cap) {
        double& larger = fit[0] >= fit[1] ? fit[0] : fit[1];
        larger = std::max(1.0, std::floor(larger / 2.0));
    }
    Surface s;
    for (int a = 0; a < base_axes; ++a) {
        const auto k = static_cast<std::size_t>(a);
        s.count[k] = static_cast<std::size_t>(fit[k]);
        s.side[k] = p.box.extent(a) / fit[k];
    }
    s.height.assign(s.count[0] * s.count[1], 0.0);
    const std::vector<double>& h = p.height();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::size_t cy = base_axes == 2 ? s.along(1, p.y[i]) : 0;
        double& top = s.height[cy * s.count[0] + s.along(0, p.x[i])];
        top = std::max(top, h[i] + p.r[i]);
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
    const int up = p.dimension() - 1;
    const double band = zone * p.max_radius();
    const Surface surface = top_surface(p);
    const double lid = p.box.has_lid() ? p.box.height : std::numeric_limits<double>::infinity();
    const std::vector<double>& h = p.height();
    // The columns within the band of a base coordinate along axis a: a range,
    // wrapping around a periodic axis (all columns when the band is that wide).
    auto columns = [&](int a, double v, std::vector<std::size_t>& out) {
        out.clear();
        const auto k = static_cast<std::size_t>(a);
        const std::size_t m = surface.count[k];
        if (a >= up) {
            out.push_back(0);
            return;
        }
        if (!p.box.wraps(a)) {
            for (std::size_t c = surface.along(a, v - band); c <= surface.along(a, v + band); ++c) out.push_back(c);
            return;
        }
        const double reach = std::ceil(band / surface.side[k]);
        if (2.0 * reach + 1.0 >= static_cast<double>(m)) {
            for (std::size_t c = 0; c < m; ++c) out.push_back(c);
            return;
        }
        const std::size_t c0 = surface.along(a, v), r = static_cast<std::size_t>(reach);
        for (std::size_t q = 0; q <= 2 * r; ++q) out.push_back((c0 + m - r + q) % m);
    };
    // Below the lowest point of the surface by the band, a particle is
    // below every column's (the same test, decided without the columns: the
    // many particles deep in the pile cost one comparison).
    const double lowest = *std::min_element(surface.height.begin(), surface.height.end());
    std::vector<std::size_t> cxs, cys;
    for (std::size_t i = 0; i < n; ++i) {
        double c[3];
        p.centre(i, c);
        bool near_wall = h[i] < band || h[i] > lid - band;
        for (int a = 0; a < up; ++a)
            if (!p.box.wraps(a)) near_wall = near_wall || c[a] < band || c[a] > p.box.extent(a) - band;
        if (near_wall) continue;
        if (h[i] <= lowest - band) {
            mask[i] = 1;
            continue;
        }
        columns(0, c[0], cxs);
        columns(1, up == 2 ? c[1] : 0.0, cys);
        double top = std::numeric_limits<double>::infinity();
        for (std::size_t cy : cys)
            for (std::size_t cx : cxs) top = std::min(top, surface.at(cx, cy));
        if (h[i] <= top - band) mask[i] = 1;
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
