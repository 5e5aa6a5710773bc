#include "pourpack/coordination.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace pourpack {

ParticleArrays ParticleArrays::of(const Packing& p) noexcept {
    return {p.size(), {p.x.data(), p.y.data(), p.dimension() == 3 ? p.z.data() : nullptr}, p.r.data()};
}

std::size_t TopSurface::along(int a, double v) const noexcept {
    const auto k = static_cast<std::size_t>(a);
    return static_cast<std::size_t>(std::clamp(v / side[k], 0.0, static_cast<double>(count[k] - 1)));
}

double TopSurface::lowest() const noexcept { return *std::min_element(height.begin(), height.end()); }

// In a cylinder the bounding box's columns near its corners hold no centre
// (nor, in part, those the wall crosses): they would read as holes down to
// the floor. Only the columns wholly inside the disc the centres can reach
// (radius Rc - Rmax) count; the others are set infinitely high, so neither
// the lowest point nor an interior test looks at them. When no column is
// wholly inside (a narrow cylinder), the columns that hold a centre count.
namespace {

void cylinder_columns(const Container& box, double max_radius, TopSurface& s) {
    const double reach = box.cyl_radius - max_radius;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> kept = s.height;
    bool any = false;
    for (std::size_t cy = 0; cy < s.count[1]; ++cy)
        for (std::size_t cx = 0; cx < s.count[0]; ++cx) {
            // The cell's farthest corner from the axis.
            const double x0 = static_cast<double>(cx) * s.side[0] - box.cyl_radius, x1 = x0 + s.side[0];
            const double y0 = static_cast<double>(cy) * s.side[1] - box.cyl_radius, y1 = y0 + s.side[1];
            const double far = std::hypot(std::max(std::abs(x0), std::abs(x1)), std::max(std::abs(y0), std::abs(y1)));
            double& h = s.height[cy * s.count[0] + cx];
            if (far <= reach) any = true;
            else h = inf;
        }
    if (any) return;
    for (std::size_t k = 0; k < kept.size(); ++k) s.height[k] = kept[k] > 0.0 ? kept[k] : inf;
}

}  // namespace

// At most a few columns per particle, so that a sparse packing in a very wide
// box does not get a surface array that grows with the box.
TopSurface top_surface(const Container& box, double max_radius, std::size_t n, const ParticleArrays& p) {
    const int base_axes = box.dimension - 1;
    const double cap = 4.0 * static_cast<double>(n) + 16.0;
    std::array<double, 2> fit{1.0, 1.0};
    for (int a = 0; a < base_axes; ++a)
        fit[static_cast<std::size_t>(a)] = std::clamp(std::floor(box.extent(a) / (2.0 * max_radius)), 1.0, cap);
    while (fit[0] * fit[1] > cap) {
        double& larger = fit[0] >= fit[1] ? fit[0] : fit[1];
        larger = std::max(1.0, std::floor(larger / 2.0));
    }
    TopSurface s;
    for (int a = 0; a < base_axes; ++a) {
        const auto k = static_cast<std::size_t>(a);
        s.count[k] = static_cast<std::size_t>(fit[k]);
        s.side[k] = box.extent(a) / fit[k];
    }
    s.height.assign(s.count[0] * s.count[1], 0.0);
    const double* h = p.coord[static_cast<std::size_t>(base_axes)];
    for (std::size_t i = 0; i < p.count; ++i) {
        const std::size_t cy = base_axes == 2 ? s.along(1, p.coord[1][i]) : 0;
        double& top = s.height[cy * s.count[0] + s.along(0, p.coord[0][i])];
        top = std::max(top, h[i] + p.r[i]);
    }
    if (box.cylinder) cylinder_columns(box, max_radius, s);
    return s;
}

double lowest_surface(const Packing& p) {
    if (p.size() == 0) return 0.0;
    const double low = top_surface(p.box, p.max_radius(), p.size(), ParticleArrays::of(p)).lowest();
    return p.box.has_lid() ? std::min(low, p.box.height) : low;
}

bool near_wall(const Container& box, double band, const double* c) noexcept {
    const int up = box.dimension - 1;
    const double lid = box.has_lid() ? box.height : std::numeric_limits<double>::infinity();
    bool near = c[up] < band || c[up] > lid - band;
    if (box.cylinder) return near || std::hypot(c[0] - box.cyl_radius, c[1] - box.cyl_radius) > box.cyl_radius - band;
    for (int a = 0; a < up; ++a)
        if (!box.wraps(a)) near = near || c[a] < band || c[a] > box.extent(a) - band;
    return near;
}

// Below the lowest point of the surface by the band, a particle is below
// every column's (the same test, decided without the columns: the many
// particles deep in the pile cost one comparison).
InteriorTest::InteriorTest(const Container& box, double band, const TopSurface& surface)
    : box_(box), band_(band), surface_(surface), lowest_(surface.lowest()) {}

// The columns within the band of a base coordinate along axis a: a range,
// wrapping around a periodic axis (all columns when the band is that wide).
void InteriorTest::columns(int a, double v, std::vector<std::size_t>& out) const {
    out.clear();
    const auto k = static_cast<std::size_t>(a);
    const std::size_t m = surface_.count[k];
    if (a >= box_.dimension - 1) {
        out.push_back(0);
        return;
    }
    if (!box_.wraps(a)) {
        for (std::size_t c = surface_.along(a, v - band_); c <= surface_.along(a, v + band_); ++c) out.push_back(c);
        return;
    }
    const double reach = std::ceil(band_ / surface_.side[k]);
    if (2.0 * reach + 1.0 >= static_cast<double>(m)) {
        for (std::size_t c = 0; c < m; ++c) out.push_back(c);
        return;
    }
    const std::size_t c0 = surface_.along(a, v), r = static_cast<std::size_t>(reach);
    for (std::size_t q = 0; q <= 2 * r; ++q) out.push_back((c0 + m - r + q) % m);
}

bool InteriorTest::operator()(const double* c) {
    if (near_wall(box_, band_, c)) return false;
    const double h = c[box_.dimension - 1];
    if (h <= lowest_ - band_) return true;
    columns(0, c[0], cxs_);
    columns(1, box_.dimension == 3 ? c[1] : 0.0, cys_);
    double top = std::numeric_limits<double>::infinity();
    for (std::size_t cy : cys_)
        for (std::size_t cx : cxs_) top = std::min(top, surface_.at(cx, cy));
    return h <= top - band_;
}

std::vector<std::uint8_t> interior_mask(const Packing& p, double zone) {
    const std::size_t n = p.size();
    std::vector<std::uint8_t> mask(n, 0);
    if (n == 0) return mask;
    const TopSurface surface = top_surface(p.box, p.max_radius(), n, ParticleArrays::of(p));
    InteriorTest interior(p.box, zone * p.max_radius(), surface);
    for (std::size_t i = 0; i < n; ++i) {
        double c[3];
        p.centre(i, c);
        mask[i] = interior(c) ? 1 : 0;
    }
    return mask;
}

CoordinationStats coordination_stats(std::span<const std::uint32_t> f, const std::vector<std::uint8_t>& mask) {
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
