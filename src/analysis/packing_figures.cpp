// Why StreamedFigures gives packing_figures' values exactly (h: a centre's
// height, the last axis; "top" of a particle: h + r):
// - n, top (max of tops from 0), the sum of fraction_term in id order (arrive
//   comes in id order), the largest radius: running values. The coordination
//   count and sum (integer-valued doubles, exact: order-free), min, max.
// - interior_mask (coordination.cpp): band = zone * Rmax (final); not
//   near_wall(band), and h <= the lowest column top within band - band, at
//   once when h <= the lowest of all columns - band. The columns have side
//   s_a = extent_a / fit_a, fit_a <= floor(extent_a / (2 Rmax)) or fit_a = 1
//   (the cap 4 n + 16 and the 3D halving only make s larger): s_a >= 2 Rmax,
//   or one column along a.
// - bound_ is <= the final lowest column top at all times, as the larger of
//   two lower bounds (each -inf while it has none):
//   (a) Sub-cells of the base of side delta_a = span_a / ceil(span_a / d),
//   over the centres' range [lo_a, extent_a - lo_a] (lo_a = rmin by a wall,
//   else 0), d = (1 - 1e-6) r0, r0 the first radius (<= Rmax): with several
//   columns, the inner ones are >= 2 Rmax >= 2 delta_a (1 + 1e-6) long and
//   the end ones >= 2 Rmax - rmin >= delta_a (1 + 1e-6) inside the range, so
//   every column holds a whole sub-cell (the end sub-cells reach out past the
//   range, as do the end columns) with a margin of 1e-6 delta_a, far above
//   the rounding of the cell indices (a few ulps of the extent, at most 2^22
//   sub-cells). A column's final top is >= the running maximum of that
//   sub-cell's tops, so their minimum cells_.low is a lower bound.
//   (b) The candidate final layouts. The final one is top_surface's with the
//   final Rmax and n: fit_a = clamp(floor(e_a / (2 Rmax)), 1, 4 n + 16), then
//   (3D) the larger halved while fit_0 fit_1 > 4 n + 16. Rmax lies in [m, M],
//   m = the largest radius so far, M = max(rmax, m); the rounded division and
//   floor are monotone, so before the cap fit_a lies in [lo_a, hi_a] =
//   [max(1, floor(e_a / (2 M))), max(1, floor(e_a / (2 m)))] (2D: fit_1 = 1).
//   When hi_0 hi_1 <= 4 n + 16 with n so far, every candidate pair has
//   f_0 f_1 <= hi_0 hi_1 <= the final 4 n + 16 (rounded products, monotone
//   too): the cap and the halving never act, and the final layout is one of
//   the pairs [lo_0, hi_0] x [lo_1, hi_1]. That set depends on m alone and
//   only shrinks as m grows (M = rmax >= m; were a radius above rmax, M = m
//   and the new pairs are tracked from then on), and the condition, once
//   met, stays met. While it is met and there are at most kMaxLayouts pairs,
//   every pair is tracked: running maxima of the tops over its columns, with
//   TopSurface::along's arithmetic (side = e_a / f_a, column clamp(v / side,
//   0, f_a - 1)), of the particles arriving since it was first a candidate
//   (it stays one until it leaves the set for good). For the final layout,
//   each column's running maximum is over a subset of that final column's
//   particles, <= its final top: that layout's minimum, and so the least
//   minimum over the tracked layouts, is a lower bound. Otherwise
//   (condition not met, too many pairs) no layout is tracked.
// - can_finalise: top < bound_ - zone * max(rmax, Rmax so far), zone >= 0. A
//   finalised particle's top is below every final column top, each of which
//   is a top of a particle never finalised (it is >= every later bound_):
//   the final surface is the surface of the particles left at finish(), laid
//   out with the final Rmax and n.
// - finalise: band_lo = zone * (Rmax so far) <= band <= band_hi = zone *
//   max(rmax, Rmax so far). near_wall(band_lo): not interior. Not
//   near_wall(band_hi) and h <= bound_ - band_hi (<= lowest - band):
//   interior, interior_mask's fast path. Otherwise kept for finish(), which
//   tests it, and the particles left, as interior_mask does with the final
//   surface.
#include "pourpack/packing_figures.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pourpack {

namespace {

// The candidate layouts tracked at most, and their columns in all (like the
// sub-cells: 2^22).
constexpr double kMaxLayouts = 4.0, kMaxColumns = 4194304.0;

}  // namespace

PackingFigures packing_figures(const Packing& packing, const ContactGraph& graph, double zone) {
    const std::vector<std::uint32_t> f = graph.coordination();
    return packing_figures(packing, f, graph.edges().size(), graph.wall_contacts(), zone);
}

PackingFigures packing_figures(const Packing& packing, std::span<const std::uint32_t> coordination,
                               std::size_t contacts, const WallCounts& walls, double zone) {
    if (coordination.size() != packing.size())
        throw std::invalid_argument("packing_figures: one coordination per particle");
    PackingFigures out;
    out.n = packing.size();
    out.top = packing.top();
    out.packing_fraction = packing.packing_fraction();
    out.contacts = contacts;
    out.walls = walls;
    out.all = coordination_stats(coordination, {});
    out.interior = coordination_stats(coordination, interior_mask(packing, zone));
    return out;
}

void StreamedFigures::Tally::add(std::uint32_t f) noexcept {
    ++count;
    sum += f;
    min = std::min(min, f);
    max = std::max(max, f);
}

CoordinationStats StreamedFigures::Tally::stats() const noexcept {
    CoordinationStats s;
    s.count = count;
    if (count == 0) return s;
    s.mean = sum / static_cast<double>(count);
    s.min = min;
    s.max = max;
    return s;
}

StreamedFigures::StreamedFigures(const Container& box, double zone, double rmin, double rmax)
    : box_(box), zone_(zone), rmin_(rmin), rmax_(rmax) {
    if (!(zone >= 0.0) || !(rmin > 0.0) || !(rmax >= rmin)) throw std::invalid_argument("StreamedFigures: bad zone or radii");
}

void StreamedFigures::Maxima::reset(std::size_t cells) {
    top.assign(cells, -std::numeric_limits<double>::infinity());
    low = -std::numeric_limits<double>::infinity();
    at_low = cells;
}

void StreamedFigures::Maxima::raise(std::size_t k, double t) {
    double& cell = top[k];
    if (!(t > cell)) return;
    if (cell == low) --at_low;
    cell = t;
    if (at_low > 0) return;
    low = *std::min_element(top.begin(), top.end());
    at_low = static_cast<std::size_t>(std::count(top.begin(), top.end(), low));
}

void StreamedFigures::set_up_cells(double d) {
    cells_set_ = true;
    const int base_axes = box_.dimension - 1;
    double total = 1.0;
    for (int a = 0; a < base_axes; ++a) {
        cell_from_[a] = box_.wraps(a) ? 0.0 : rmin_;
        const double span = box_.extent(a) - 2.0 * cell_from_[a];
        const double m = span > 0.0 ? std::max(1.0, std::ceil(span / d)) : 1.0;
        if (!(m <= kMaxColumns)) return;
        cell_count_[a] = static_cast<std::size_t>(m);
        cell_side_[a] = span > 0.0 ? span / m : 1.0;
        total *= m;
    }
    if (total > kMaxColumns) return;  // no bound from sub-cells
    cells_.reset(cell_count_[0] * cell_count_[1]);
}

// The candidate final layouts (the proof at the top, (b)): kept, new ones
// tracked from now, the others dropped; none when they give no bound.
void StreamedFigures::update_layouts() {
    if (!layouts_on_) return;
    if (!layouts_.empty() && max_radius_ == layouts_radius_) return;  // the same pairs, the cap still met
    const int base_axes = box_.dimension - 1;
    const double r_hi = std::max(rmax_, max_radius_);
    double lo[2] = {1.0, 1.0}, hi[2] = {1.0, 1.0};
    for (int a = 0; a < base_axes; ++a) {
        lo[a] = std::max(1.0, std::floor(box_.extent(a) / (2.0 * r_hi)));
        hi[a] = std::max(1.0, std::floor(box_.extent(a) / (2.0 * max_radius_)));
    }
    const double pairs = (hi[0] - lo[0] + 1.0) * (hi[1] - lo[1] + 1.0);
    if (!(hi[0] * hi[1] <= 4.0 * static_cast<double>(n_) + 16.0) || !(pairs <= kMaxLayouts) ||
        !(pairs * hi[0] * hi[1] <= kMaxColumns)) {
        layouts_.clear();
        return;
    }
    std::vector<Layout> next;
    for (double f1 = lo[1]; f1 <= hi[1]; ++f1)
        for (double f0 = lo[0]; f0 <= hi[0]; ++f0) {
            const auto same = std::find_if(layouts_.begin(), layouts_.end(),
                                           [&](const Layout& l) { return l.fit[0] == f0 && l.fit[1] == f1; });
            if (same != layouts_.end()) {
                next.push_back(std::move(*same));
                continue;
            }
            Layout l;
            l.fit[0] = f0;
            l.fit[1] = f1;
            for (int a = 0; a < base_axes; ++a) l.side[a] = box_.extent(a) / l.fit[a];
            l.columns.reset(static_cast<std::size_t>(f0) * static_cast<std::size_t>(f1));
            next.push_back(std::move(l));
        }
    layouts_ = std::move(next);
    layouts_radius_ = max_radius_;
}

void StreamedFigures::arrive(const double* c, double r) {
    const int up = box_.dimension - 1;
    const double t = c[up] + r;
    ++n_;
    top_ = std::max(top_, t);
    sum_ += fraction_term(r, box_.dimension);
    max_radius_ = std::max(max_radius_, r);
    if (!cells_set_) set_up_cells((1.0 - 1e-6) * r);
    if (!cells_.top.empty()) {
        std::size_t k = 0;
        for (int a = up - 1; a >= 0; --a) {
            const double m = static_cast<double>(cell_count_[a] - 1);
            k = k * cell_count_[a] +
                static_cast<std::size_t>(std::clamp((c[a] - cell_from_[a]) / cell_side_[a], 0.0, m));
        }
        cells_.raise(k, t);
    }
    update_layouts();
    double lowest = std::numeric_limits<double>::infinity();
    for (Layout& l : layouts_) {
        // TopSurface::along's column, row-major like top_surface's heights.
        std::size_t k = 0;
        for (int a = up - 1; a >= 0; --a)
            k = k * static_cast<std::size_t>(l.fit[a]) +
                static_cast<std::size_t>(std::clamp(c[a] / l.side[a], 0.0, l.fit[a] - 1.0));
        l.columns.raise(k, t);
        lowest = std::min(lowest, l.columns.low);
    }
    bound_ = layouts_.empty() ? cells_.low : std::max(cells_.low, lowest);
}

bool StreamedFigures::can_finalise(const double* c, double r) const noexcept {
    return c[box_.dimension - 1] + r < bound_ - band_hi();
}

void StreamedFigures::finalise(const double* c, double /*r*/, std::uint32_t f) {
    ++finalised_;
    all_.add(f);
    if (near_wall(box_, zone_ * max_radius_, c)) return;
    if (!near_wall(box_, band_hi(), c) && c[box_.dimension - 1] <= bound_ - band_hi()) {
        interior_.add(f);
        return;
    }
    Pending p{{c[0], c[1], box_.dimension == 3 ? c[2] : 0.0}, f};
    pending_.push_back(p);
}

PackingFigures StreamedFigures::finish(std::size_t count, const double* x, const double* y, const double* z,
                                       const double* r, const std::uint32_t* f, std::size_t contacts,
                                       const WallCounts& walls) {
    if (finalised_ + count != n_) throw std::invalid_argument("StreamedFigures::finish: wrong particle count");
    PackingFigures out;
    out.n = n_;
    out.top = top_;
    out.packing_fraction = packing_fraction_of(box_, sum_, top_);
    out.contacts = contacts;
    out.walls = walls;
    if (n_ > 0) {
        const TopSurface surface = top_surface(box_, max_radius_, n_, ParticleArrays{count, {x, y, z}, r});
        InteriorTest interior(box_, zone_ * max_radius_, surface);
        for (std::size_t i = 0; i < count; ++i) {
            const double c[3] = {x[i], y[i], z ? z[i] : 0.0};
            all_.add(f[i]);
            if (interior(c)) interior_.add(f[i]);
        }
        for (const Pending& p : pending_)
            if (interior(p.c)) interior_.add(p.f);
    }
    out.all = all_.stats();
    out.interior = interior_.stats();
    return out;
}

}  // namespace pourpack
