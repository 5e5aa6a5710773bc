#include "pourpack/coordination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pourpack {

std::vector<std::uint8_t> interior_mask(const Packing& p, double zone) {
    const std::size_t n = p.size();
    std::vector<std::uint8_t> mask(n, 0);
    if (n == 0) return mask;
    const double rmax = p.max_radius();
    const double band = zone * rmax;
    const double L = p.box.width;
    const auto columns = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(L / (2.0 * rmax))));
    const double w = L / static_cast<double>(columns);
    auto column_of = [&](double x) {
        return std::min(columns - 1, static_cast<std::size_t>(std::max(0.0, x / w)));
    };
    // Surface height per column: the highest disc top whose centre is in it.
    std::vector<double> surface(columns, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double& s = surface[column_of(p.x[i])];
        s = std::max(s, p.y[i] + p.r[i]);
    }
    const double lid = p.box.has_lid() ? p.box.height : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const double x = p.x[i], y = p.y[i];
        if (x < band || x > L - band || y < band || y > lid - band) continue;
        const std::size_t c0 = column_of(x - band), c1 = column_of(x + band);
        double top = std::numeric_limits<double>::infinity();
        for (std::size_t c = c0; c <= c1; ++c) top = std::min(top, surface[c]);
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
