#include "deposition/exact_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/circle_intersection.hpp"
#include "geometry/coordinate_rounding.hpp"
#include "geometry/support.hpp"
#include "pourpack/contacts.hpp"

namespace pourpack::detail {

namespace {
/// The start height of a drop from the top, above everything.
constexpr double kAboveEverything = std::numeric_limits<double>::infinity();

/// Tangent of the roll at contact normal n: clockwise (+1) moves towards +x.
Vec2 roll_tangent(Vec2 n, int dir) noexcept {
    return dir > 0 ? Vec2{n.y, -n.x} : Vec2{-n.y, n.x};
}
}  // namespace

// A run with a count needs no more columns than a few per disc; a run to the
// lid is bounded by the memory check of check_options (the columns are fewer
// than the discs that fit).
ExactEngine::ExactEngine(const Container& box, double rmax, const DepositionOptions& options)
    : box_(box),
      rmax_(rmax),
      tol_(1e-10 * rmax),
      neck_(options.neck),
      cos_rolling_(rolling_cosine(options.rolling_angle)),
      grid_(box.width, 2.0 * rmax, options.count ? 4.0 * static_cast<double>(options.count) + 64.0 : 1e15) {}

void ExactEngine::reserve(std::size_t n) {
    discs_.reserve(n);
    // Rows for n discs of the largest size at a packing fraction of 1/2 at
    // least: an upper estimate, reserved (not touched) up front so the cell
    // array is not copied as the pile grows.
    const double height = static_cast<double>(n) * std::numbers::pi * rmax_ * rmax_ / (0.5 * box_.width);
    const double rows = std::min(height, box_.height) / grid_.cell() + 2.0;
    grid_.reserve(n, static_cast<std::size_t>(std::min(rows, 1e12)));
}

void ExactEngine::insert(double x, double y, double r) {
    const auto id = static_cast<std::int32_t>(discs_.size());
    discs_.push_back({x, y, contact_radius(r, neck_)});
    grid_.insert(id, x, y);
    // A later disc's centre lies within 2 Rmax of the highest one so far.
    tol_ = tolerance_for_height(tol_, y + 2.0 * rmax_);
}

// Highest contact of a vertical fall at abscissa x from height from_y (a disc
// is only met if its centre is below from_y: side contacts are left behind).
// Rows are scanned from the column tops down; discs in row k have centres
// below (k+1)*cell, so once the best contact is above (k+1)*cell + r + Rmax no
// lower row can beat it: O(1) rows per fall in a dense pile.
// Periodic: the window x +- reach (< 4 Rmax < L) meets each disc through one
// image at most.
template <bool Periodic>
ExactEngine::FallHit ExactEngine::fall(double x, double from_y, double r, double rho, Near& near) const {
    FallHit best{-1, r};
    const double reach = r + rmax_;
    const std::int64_t c0 = Periodic ? grid_.unwrapped_column(x - reach) : grid_.column_of(x - reach);
    const std::int64_t c1 = Periodic ? grid_.unwrapped_column(x + reach) : grid_.column_of(x + reach);
    std::int64_t row = Periodic ? grid_.top_row_wrapped(c0, c1) : grid_.top_row(c0, c1);
    if (row < 0) return best;
    // A fall from the top has from_y = +inf, for which every from_y test
    // below passes: one code path.
    if (from_y != kAboveEverything) row = std::min(row, grid_.row_of(from_y));
    const double cell = grid_.cell();
    const double below = from_y - tol_, cap = from_y + tol_;
    const Disc* const discs = discs_.origin();
    auto consider = [&](std::int32_t id, double shift) {
        const Disc& d = discs[id];
        const double dx = Periodic ? d.x + shift - x : d.x - x;
        const double s = rho + d.rho;
        // Out of reach of the fall line, or below the best landing so far
        // (which only rises): neither in the way nor touching the landing point.
        if ((std::abs(dx) > s + tol_) | (d.y + s + tol_ < best.y)) return;
        near.add(id);  // may touch the landing point, even side-on
        // Met from above: centre below the start, not side-on, and not
        // already overlapping at the start (h <= from_y). Branch-free.
        const double top = d.y + std::sqrt(std::max(s * s - dx * dx, 0.0));
        const double h = std::min(top, from_y);
        const bool hit = (std::abs(dx) < s) & (d.y < below) & (top <= cap) & (h > best.y);
        best.y = hit ? h : best.y;
        best.id = hit ? id : best.id;
    };
    for (; row >= 0; --row) {
        if (rows_below_cannot_matter(best.y, row, cell, reach)) break;
        if constexpr (Periodic)
            grid_.for_each_wrapped(c0, c1, row, box_.width, consider);
        else
            grid_.for_each(c0, c1, row, row, [&](std::int32_t id) { consider(id, 0.0); });
    }
    return best;
}

// First event of a roll around `pivot` from p0 in direction dir. Along the arc
// from p0 down to the pivot's height the centre's y decreases monotonically,
// so "first" is simply "highest".
// Periodic: everything in the frame of p0 (the pivot's image touching it, the
// others through the image shift of their grid column); no side walls. In a
// narrow box (L < 6 Rmax or so) the window can see one disc through two
// images, both genuine obstacles on the arc.
template <bool Periodic>
ExactEngine::RollEnd ExactEngine::roll(Vec2 p0, double r, double rho, std::int32_t pivot, int dir,
                                       Near& near) const {
    const Disc& pd = discs_.origin()[pivot];
    const Vec2 c = centre_near<Periodic>(pivot, p0.x);
    const double d = rho + pd.rho;
    if (p0.y <= c.y) return {RollEnd::Detach, pivot, p0};
    RollEnd best{RollEnd::Detach, pivot, {c.x + dir * d, c.y}};

    // Side wall in the direction of motion.
    const double xw = dir > 0 ? box_.width - r : r;
    if (!Periodic && dir * (c.x + dir * d - xw) > 0.0) {
        const double dxw = xw - c.x;
        const double yw = std::min(p0.y, c.y + std::sqrt(std::max(0.0, d * d - dxw * dxw)));
        if (yw > best.at.y) best = {RollEnd::Wall, dir > 0 ? kRightWall : kLeftWall, {xw, yw}};
    }
    // Floor: a disc larger than the pivot's height above the floor lands on it.
    if (c.y < r && r > best.at.y) {
        const double dyf = r - c.y;
        best = {RollEnd::Floor, -1, {c.x + dir * std::sqrt(std::max(0.0, d * d - dyf * dyf)), r}};
    }
    // Discs: search the arc's bounding box widened by the contact reach.
    const double reach = r + rmax_;
    const double xa = std::min(p0.x, c.x + dir * d), xb = std::max(p0.x, c.x + dir * d);
    const std::int64_t c0 = Periodic ? grid_.unwrapped_column(xa - reach) : grid_.column_of(xa - reach);
    const std::int64_t c1 = Periodic ? grid_.unwrapped_column(xb + reach) : grid_.column_of(xb + reach);
    // Rows above the column tops are empty: stop at the highest occupied one.
    const std::int64_t top = Periodic ? grid_.top_row_wrapped(c0, c1) : grid_.top_row(c0, c1);
    if (top < 0) return best;
    const std::int64_t r0 = grid_.row_of(c.y - reach), r1 = std::min(top, grid_.row_of(p0.y + reach));
    // Only a disc within rho + Rmax of the arc's bounding box can stop it
    // (one branch: the four tests are unpredictable), then only one in the
    // annulus around the pivot.
    const double bx0 = xa - rho - rmax_ - tol_, bx1 = xb + rho + rmax_ + tol_;
    const double by0 = c.y - rho - rmax_ - tol_, by1 = p0.y + rho + rmax_ + tol_;
    const Disc* const discs = discs_.origin();
    const double inv_d = 1.0 / d;
    const double y_cap = p0.y + tol_;
    double best_x = best.at.x, best_y = best.at.y;
    std::int32_t best_id = -1;
    auto consider = [&](std::int32_t id, double shift) {
        const Disc& qd = discs[id];
        const Vec2 q{Periodic ? qd.x + shift : qd.x, qd.y};
        const bool outside = (q.x < bx0) | (q.x > bx1) | (q.y < by0) | (q.y > by1) | (id == pivot);
        if (outside) return;
        const double dq = rho + qd.rho;
        const double reach_q = d + dq + tol_;
        if (norm2(q - c) > reach_q * reach_q) return;
        // q's entry point is no higher than q.y + dq, and the end point only
        // rises as better stops are found: once a stop higher than that is
        // known (the rows come top down, so soon), q can neither stop the
        // roll nor touch its end point.
        if (q.y + dq + tol_ < best_y) return;
        near.add(id);
        Vec2 at;
        const bool meets = entry_point(c, d, q, dq, dir, at);
        // The entry stops the roll if it is on the arc (below p0, on the side
        // of motion), earlier (higher) than the best so far, and not a grazing
        // touch. Evaluated without branches, like the update: the outcome is
        // unpredictable, and this way successive candidates overlap.
        const Vec2 n = inv_d * (at - c);
        const bool hit = meets & (at.y > best_y) & (at.y <= y_cap) & (dir * (at.x - c.x) >= 0.0) &
                         (dot(q - at, roll_tangent(n, dir)) > 1e-12 * dq);
        best_x = hit ? at.x : best_x;
        best_y = hit ? std::min(at.y, p0.y) : best_y;
        best_id = hit ? id : best_id;
    };
    // Rows from the top down, as in the fall: once the best stop is above
    // what row k can reach, no disc in it or below can stop the roll or touch
    // its end point.
    const double cell = grid_.cell();
    for (std::int64_t row = r1; row >= r0; --row) {
        if (rows_below_cannot_matter(best_y, row, cell, reach)) break;
        if constexpr (Periodic)
            grid_.for_each_wrapped(c0, c1, row, box_.width, consider);
        else
            grid_.for_each(c0, c1, row, row, [&](std::int32_t id) { consider(id, 0.0); });
    }
    if (best_id >= 0) best = {RollEnd::Disc, best_id, {best_x, best_y}};
    return best;
}

// Contacts of a disc at p: the walls, and the discs within tolerance among
// those the last segment looked at (or the grid, if that list overflowed).
// Periodic: no walls, and the minimum image (at most one image of a disc can
// touch p, since L > 4 Rmax).
template <bool Periodic>
ExactEngine::ContactSet ExactEngine::contacts_at(Vec2 p, double r, double rho, const Near& near) const {
    ContactSet cs;
    cs.floor = p.y - r <= tol_;
    if constexpr (!Periodic)
        for (const Wall w : {Wall::Left, Wall::Right})
            if (box_.gap(w, p.x, p.y, r) <= tol_) {
                const auto n = inward_normal(w, 2);
                cs.add(wall_partner(w), {n[0], n[1]});
            }
    auto consider = [&](std::int32_t id) {
        const Disc& d = discs_.origin()[id];
        const Vec2 v = Periodic ? Vec2{box_.min_image(0, p.x - d.x), p.y - d.y} : p - Vec2{d.x, d.y};
        const double s = rho + d.rho + tol_;
        const double v2 = norm2(v);
        // In contact |v| = rho + d.rho to within tol, so v / (rho + d.rho) is the
        // unit normal to 1e-10 (no square root): the stability rule and the
        // choice of roll only use its signs and its direction. Written before
        // the test decides whether it counts (the arrays have a spare slot).
        const Vec2 n = v2 > 0.0 ? (1.0 / (rho + d.rho)) * v : Vec2{0.0, 1.0};
        cs.ids[cs.count] = id;
        cs.normals[cs.count] = {n.x, n.y};
        bool counts = (v2 <= s * s) & (cs.count < kMaxContacts);
        if constexpr (Periodic)
            if (counts)  // the same disc seen through two images by one roll
                for (int k = 0; k < cs.count; ++k) counts &= cs.ids[k] != id;
        cs.count += counts;
    };
    if (!near.overflow) {
        for (int k = 0; k < near.count; ++k) consider(near.ids[k]);
        return cs;
    }
    const double reach = r + rmax_ + tol_;
    if constexpr (Periodic) {
        const std::int64_t c0 = grid_.unwrapped_column(p.x - reach), c1 = grid_.unwrapped_column(p.x + reach);
        if (grid_.top_row_wrapped(c0, c1) < 0) return cs;
        for (std::int64_t row = grid_.row_of(p.y - reach); row <= grid_.row_of(p.y + reach); ++row)
            grid_.for_each_wrapped(c0, c1, row, box_.width, [&](std::int32_t id, double) { consider(id); });
        return cs;
    }
    const std::int64_t c0 = grid_.column_of(p.x - reach), c1 = grid_.column_of(p.x + reach);
    if (grid_.top_row(c0, c1) < 0) return cs;
    grid_.for_each(c0, c1, grid_.row_of(p.y - reach), grid_.row_of(p.y + reach), consider);
    return cs;
}

bool ExactEngine::supported(const ContactSet& cs) const {
    const auto count = static_cast<std::size_t>(cs.count);
    return cs.floor || is_supported(cs.normals, count) ||
           (cos_rolling_ <= 1.0 && within_rolling_angle(cs.normals, count, cos_rolling_));
}

// The way an unsupported disc moves on: roll around the disc it just met if
// that does not push into another contact, else around another contact, else
// fall if nothing is below. A roll must lower the centre, so a pivot must be
// below the centre; a disc exactly on top of its pivot picks a side by coin.
ExactEngine::Motion ExactEngine::choose_motion(Vec2 p, const ContactSet& cs, std::int32_t preferred,
                                               SplitMix64& coins) const {
    auto free_of_others = [&](Vec2 t, int skip) {
        for (int k = 0; k < cs.count; ++k)
            if (k != skip && dot(t, cs.normal(k)) < -1e-12) return false;
        return true;
    };
    auto try_pivot = [&](int k, Motion& m) {
        const std::int32_t id = cs.ids[k];
        const Vec2 normal = cs.normal(k);
        if (id < 0 || normal.y <= 0.0) return false;
        int dirs[2];
        int nd = 1;
        if (normal.x > 0.0) {
            dirs[0] = 1;
        } else if (normal.x < 0.0) {
            dirs[0] = -1;
        } else {
            dirs[0] = coins.coin() ? 1 : -1;
            dirs[1] = -dirs[0];
            nd = 2;
        }
        for (int j = 0; j < nd; ++j) {
            if (free_of_others(roll_tangent(normal, dirs[j]), k)) {
                m = {Motion::Roll, id, dirs[j]};
                return true;
            }
        }
        return false;
    };
    Motion m;
    for (int k = 0; k < cs.count; ++k)
        if (cs.ids[k] == preferred && try_pivot(k, m)) return m;
    for (int k = cs.count - 1; k >= 0; --k)
        if (cs.ids[k] != preferred && try_pivot(k, m)) return m;
    bool nothing_below = true;
    for (int k = 0; k < cs.count; ++k)
        if (cs.ids[k] >= 0 && discs_.origin()[cs.ids[k]].y < p.y - tol_) nothing_below = false;
    if (nothing_below) m.kind = Motion::Fall;
    return m;
}

Placement ExactEngine::settle(double r, double x0, double y0, SplitMix64& coins) const {
    return box_.periodic ? drop_impl<false, true>(r, x0, coins, nullptr, y0)
                         : drop_impl<false, false>(r, x0, coins, nullptr, y0);
}

template <bool Periodic>
double ExactEngine::raise_until_free(double x, double y, double rho) const {
    const double reach = rho + rmax_ + tol_;
    // Each lift puts the centre on top of a disc it overlapped, strictly
    // higher: passes repeat until one lifts nothing (a finite set of discs).
    for (;;) {
        double lifted = y;
        auto consider = [&](std::int32_t id, double shift) {
            const Disc& d = discs_.origin()[id];
            const double dx = d.x + shift - x, dy = d.y - lifted;
            const double s = rho + d.rho, lim = s - tol_;
            if (dx * dx + dy * dy >= lim * lim) return;
            lifted = std::max(lifted, d.y + std::sqrt(std::max(s * s - dx * dx, 0.0)));
        };
        const std::int64_t r0 = grid_.row_of(y - reach), r1 = grid_.row_of(y + reach);
        if constexpr (Periodic) {
            const std::int64_t c0 = grid_.unwrapped_column(x - reach), c1 = grid_.unwrapped_column(x + reach);
            if (grid_.top_row_wrapped(c0, c1) < 0) return y;
            for (std::int64_t row = r0; row <= r1; ++row) grid_.for_each_wrapped(c0, c1, row, box_.width, consider);
        } else {
            const std::int64_t c0 = grid_.column_of(x - reach), c1 = grid_.column_of(x + reach);
            if (grid_.top_row(c0, c1) < 0) return y;
            grid_.for_each(c0, c1, r0, r1, [&](std::int32_t id) { consider(id, 0.0); });
        }
        if (!(lifted > y)) return y;
        y = lifted;
    }
}

// flatten: fall, roll, the contact set and the choice of motion are inlined
// into this loop (each is called from here only), which keeps the drop's state
// in registers across segments: 6 % fewer instructions, 7-11 % less time.
template <bool Trace, bool Periodic>
[[gnu::flatten]] Placement ExactEngine::drop_impl(double r, double x0, SplitMix64& coins,
                                                  std::vector<TraceSegment>* trace, double y0) const {
    const double rho = contact_radius(r, neck_);  // disc-disc contacts; walls and floor meet r
    if constexpr (Periodic) x0 = wrap_x(x0);
    Vec2 p{x0, kAboveEverything};
    double from_y = kAboveEverything;
    bool falling = true;
    std::int32_t pivot = -1;
    int dir = 0;
    bool raised = false;
    if (y0 != kAboveEverything) {
        // A start point (settle): free it, then its contacts there, found by
        // a grid search, decide the first motion as at the end of a segment.
        p.y = from_y = raise_until_free<Periodic>(x0, y0, rho);
        raised = p.y != y0;
        Near everything;
        everything.overflow = true;
        const ContactSet cs = contacts_at<Periodic>(p, r, rho, everything);
        if (supported(cs)) return {p.x, p.y, false, 0, raised};
        const Motion m = choose_motion(p, cs, -1, coins);
        if (m.kind == Motion::None) return {p.x, p.y, true, 0, raised};
        falling = m.kind == Motion::Fall;
        pivot = m.pivot;
        dir = m.dir;
    }
    for (std::uint32_t segment = 1; segment <= kMaxSegments; ++segment) {
        std::int32_t met;
        Near near;
        if (falling) {
            const FallHit hit = fall<Periodic>(p.x, from_y, r, rho, near);
            if constexpr (Trace) trace->push_back({TraceSegment::Kind::Fall, p.x, from_y, p.x, hit.id < 0 ? r : hit.y});
            if (hit.id < 0) return {p.x, r, false, segment, raised};
            p.y = hit.y;
            met = hit.id;
        } else {
            const RollEnd end = roll<Periodic>(p, r, rho, pivot, dir, near);
            if constexpr (Trace) {
                // Periodic: the arc in the frame of its start (the pivot's
                // image nearest it), so the end may lie outside [0, L).
                const Disc& pd = discs_.origin()[pivot];
                const Vec2 c = centre_near<Periodic>(pivot, p.x);
                trace->push_back({TraceSegment::Kind::Roll, p.x, p.y, end.at.x, end.at.y, pivot, c.x, c.y,
                                  rho + pd.rho, dir});
            }
            near.add(pivot);
            p = end.at;
            if constexpr (Periodic) p.x = wrap_x(p.x);
            if (end.kind == RollEnd::Floor) return {p.x, r, false, segment, raised};
            if (end.kind == RollEnd::Detach) {
                falling = true;
                from_y = p.y;
                continue;
            }
            met = end.kind == RollEnd::Disc ? end.id : pivot;
        }
        const ContactSet cs = contacts_at<Periodic>(p, r, rho, near);
        if (supported(cs)) return {p.x, p.y, false, segment, raised};
        const Motion m = choose_motion(p, cs, met, coins);
        switch (m.kind) {
            case Motion::None: return {p.x, p.y, true, segment, raised};
            case Motion::Fall:
                falling = true;
                from_y = p.y;
                break;
            case Motion::Roll:
                falling = false;
                pivot = m.pivot;
                dir = m.dir;
                break;
        }
    }
    return {p.x, p.y, true, kMaxSegments, raised};
}

template Placement ExactEngine::drop_impl<false, false>(double, double, SplitMix64&, std::vector<TraceSegment>*,
                                                        double) const;
template Placement ExactEngine::drop_impl<true, false>(double, double, SplitMix64&, std::vector<TraceSegment>*,
                                                       double) const;
template Placement ExactEngine::drop_impl<false, true>(double, double, SplitMix64&, std::vector<TraceSegment>*,
                                                       double) const;
template Placement ExactEngine::drop_impl<true, true>(double, double, SplitMix64&, std::vector<TraceSegment>*,
                                                      double) const;

}  // namespace pourpack::detail
