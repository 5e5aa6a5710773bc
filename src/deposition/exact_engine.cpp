#include "deposition/exact_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/circle_intersection.hpp"
#include "geometry/support.hpp"
#include "pourpack/contacts.hpp"

namespace pourpack::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Tangent of the roll at contact normal n: clockwise (+1) moves towards +x.
Vec2 roll_tangent(Vec2 n, int dir) noexcept {
    return dir > 0 ? Vec2{n.y, -n.x} : Vec2{-n.y, n.x};
}
}  // namespace

ExactEngine::ExactEngine(const Container& box, double rmax, const DepositionOptions& options)
    : box_(box), rmax_(rmax), tol_(1e-10 * rmax), neck_(options.neck), grid_(box.width, 2.0 * rmax) {}

void ExactEngine::reserve(std::size_t n) {
    discs_.reserve(n);
    grid_.reserve(n);
}

void ExactEngine::insert(double x, double y, double r) {
    const auto id = static_cast<std::int32_t>(discs_.size());
    discs_.push_back({x, y, contact_radius(r, neck_)});
    grid_.insert(id, x, y);
}

// Highest contact of a vertical fall at abscissa x from height from_y (a disc
// is only met if its centre is below from_y: side contacts are left behind).
// Rows are scanned from the column tops down; discs in row k have centres
// below (k+1)*cell, so once the best contact is above (k+1)*cell + r + Rmax no
// lower row can beat it: O(1) rows per fall in a dense pile.
ExactEngine::FallHit ExactEngine::fall(double x, double from_y, double r, double rho, Near& near) const {
    FallHit best{-1, r};
    const double reach = r + rmax_;
    const std::int64_t c0 = grid_.column_of(x - reach);
    const std::int64_t c1 = grid_.column_of(x + reach);
    std::int64_t row = grid_.top_row(c0, c1);
    if (row < 0) return best;
    const bool from_top = from_y == kInf;
    if (!from_top) row = std::min(row, grid_.row_of(from_y));
    const double cell = grid_.cell();
    for (; row >= 0; --row) {
        if (best.y >= static_cast<double>(row + 1) * cell + reach + tol_) break;
        grid_.for_each(c0, c1, row, row, [&](std::int32_t id) {
            const Disc& d = discs_[static_cast<std::size_t>(id)];
            const double dx = d.x - x;
            const double s = rho + d.rho;
            if (std::abs(dx) > s + tol_) return;
            near.add(id);  // may touch the landing point, even side-on
            if (std::abs(dx) >= s) return;
            if (!from_top && d.y >= from_y - tol_) return;
            double h = d.y + std::sqrt(s * s - dx * dx);
            if (!from_top) {
                if (h > from_y + tol_) return;  // would already overlap: not in the way
                h = std::min(h, from_y);
            }
            if (h > best.y) best = {id, h};
        });
    }
    return best;
}

// First event of a roll around `pivot` from p0 in direction dir. Along the arc
// from p0 down to the pivot's height the centre's y decreases monotonically,
// so "first" is simply "highest".
ExactEngine::RollEnd ExactEngine::roll(Vec2 p0, double r, double rho, std::int32_t pivot, int dir,
                                       Near& near) const {
    const Disc& pd = discs_[static_cast<std::size_t>(pivot)];
    const Vec2 c{pd.x, pd.y};
    const double d = rho + pd.rho;
    if (p0.y <= c.y) return {RollEnd::Detach, pivot, p0};
    RollEnd best{RollEnd::Detach, pivot, {c.x + dir * d, c.y}};

    // Side wall in the direction of motion.
    const double xw = dir > 0 ? box_.width - r : r;
    if (dir * (c.x + dir * d - xw) > 0.0) {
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
    const std::int64_t c0 = grid_.column_of(xa - reach), c1 = grid_.column_of(xb + reach);
    if (grid_.top_row(c0, c1) < 0) return best;
    const std::int64_t r0 = grid_.row_of(c.y - reach), r1 = grid_.row_of(p0.y + reach);
    const double ya = c.y, yb = p0.y;
    grid_.for_each(c0, c1, r0, r1, [&](std::int32_t id) {
        if (id == pivot) return;
        const Disc& qd = discs_[static_cast<std::size_t>(id)];
        const Vec2 q{qd.x, qd.y};
        const double dq = rho + qd.rho;
        // Only a disc within dq of the arc can stop it: the arc's bounding box
        // widened by dq, then the annulus around the pivot.
        if (q.x < xa - dq - tol_ || q.x > xb + dq + tol_ || q.y < ya - dq - tol_ || q.y > yb + dq + tol_) return;
        const double reach_q = d + dq + tol_;
        if (norm2(q - c) > reach_q * reach_q) return;
        near.add(id);
        Vec2 pts[2];
        const int k = intersect_circles(c, d, q, dq, pts);
        for (int j = 0; j < k; ++j) {
            const Vec2 at = pts[j];
            if (at.y <= best.at.y || at.y > p0.y + tol_ || dir * (at.x - c.x) < 0.0) continue;
            const Vec2 n = (1.0 / d) * (at - c);
            // Only a crossing where the motion enters q's contact circle stops the roll.
            if (dot(q - at, roll_tangent(n, dir)) <= 1e-12 * dq) continue;
            best = {RollEnd::Disc, id, {at.x, std::min(at.y, p0.y)}};
        }
    });
    return best;
}

// Contacts of a disc at p: the walls, and the discs within tolerance among
// those the last segment looked at (or the grid, if that list overflowed).
ExactEngine::ContactSet ExactEngine::contacts_at(Vec2 p, double r, double rho, const Near& near) const {
    ContactSet cs;
    cs.floor = p.y - r <= tol_;
    if (p.x - r <= tol_) cs.items[cs.count++] = {kLeftWall, {1.0, 0.0}};
    if (box_.width - p.x - r <= tol_) cs.items[cs.count++] = {kRightWall, {-1.0, 0.0}};
    auto consider = [&](std::int32_t id) {
        const Disc& d = discs_[static_cast<std::size_t>(id)];
        const Vec2 v = p - Vec2{d.x, d.y};
        const double s = rho + d.rho + tol_;
        const double v2 = norm2(v);
        if (v2 > s * s || cs.count >= kMaxContacts) return;
        const double len = std::sqrt(v2);
        cs.items[cs.count++] = {id, len > 0.0 ? (1.0 / len) * v : Vec2{0.0, 1.0}};
    };
    if (!near.overflow) {
        for (int k = 0; k < near.count; ++k) consider(near.ids[k]);
        return cs;
    }
    const double reach = r + rmax_ + tol_;
    const std::int64_t c0 = grid_.column_of(p.x - reach), c1 = grid_.column_of(p.x + reach);
    if (grid_.top_row(c0, c1) < 0) return cs;
    grid_.for_each(c0, c1, grid_.row_of(p.y - reach), grid_.row_of(p.y + reach), consider);
    return cs;
}

bool ExactEngine::supported(const ContactSet& cs) const {
    if (cs.floor) return true;
    Normal normals[kMaxContacts];
    for (int i = 0; i < cs.count; ++i) normals[i] = {cs.items[i].normal.x, cs.items[i].normal.y};
    return is_supported(normals, static_cast<std::size_t>(cs.count));
}

// The way an unsupported disc moves on: roll around the disc it just met if
// that does not push into another contact, else around another contact, else
// fall if nothing is below. A roll must lower the centre, so a pivot must be
// below the centre; a disc exactly on top of its pivot picks a side by coin.
ExactEngine::Motion ExactEngine::choose_motion(Vec2 p, const ContactSet& cs, std::int32_t preferred,
                                               SplitMix64& coins) const {
    auto free_of_others = [&](Vec2 t, int skip) {
        for (int k = 0; k < cs.count; ++k)
            if (k != skip && dot(t, cs.items[k].normal) < -1e-12) return false;
        return true;
    };
    auto try_pivot = [&](int k, Motion& m) {
        const Contact& c = cs.items[k];
        if (c.id < 0 || c.normal.y <= 0.0) return false;
        int dirs[2];
        int nd = 1;
        if (c.normal.x > 0.0) {
            dirs[0] = 1;
        } else if (c.normal.x < 0.0) {
            dirs[0] = -1;
        } else {
            dirs[0] = coins.coin() ? 1 : -1;
            dirs[1] = -dirs[0];
            nd = 2;
        }
        for (int j = 0; j < nd; ++j) {
            if (free_of_others(roll_tangent(c.normal, dirs[j]), k)) {
                m = {Motion::Roll, c.id, dirs[j]};
                return true;
            }
        }
        return false;
    };
    Motion m;
    for (int k = 0; k < cs.count; ++k)
        if (cs.items[k].id == preferred && try_pivot(k, m)) return m;
    for (int k = cs.count - 1; k >= 0; --k)
        if (cs.items[k].id != preferred && try_pivot(k, m)) return m;
    bool nothing_below = true;
    for (int k = 0; k < cs.count; ++k)
        if (cs.items[k].id >= 0 && discs_[static_cast<std::size_t>(cs.items[k].id)].y < p.y - tol_) nothing_below = false;
    if (nothing_below) m.kind = Motion::Fall;
    return m;
}

Placement ExactEngine::drop(double r, double x0, SplitMix64& coins) const {
    const double rho = contact_radius(r, neck_);  // disc-disc contacts; walls and floor meet r
    Vec2 p{x0, kInf};
    double from_y = kInf;
    bool falling = true;
    std::int32_t pivot = -1;
    int dir = 0;
    for (std::uint32_t segment = 1; segment <= kMaxSegments; ++segment) {
        std::int32_t met;
        Near near;
        if (falling) {
            const FallHit hit = fall(p.x, from_y, r, rho, near);
            if (hit.id < 0) return {p.x, r, false, segment};
            p.y = hit.y;
            met = hit.id;
        } else {
            const RollEnd end = roll(p, r, rho, pivot, dir, near);
            near.add(pivot);
            p = end.at;
            if (end.kind == RollEnd::Floor) return {p.x, r, false, segment};
            if (end.kind == RollEnd::Detach) {
                falling = true;
                from_y = p.y;
                continue;
            }
            met = end.kind == RollEnd::Disc ? end.id : pivot;
        }
        const ContactSet cs = contacts_at(p, r, rho, near);
        if (supported(cs)) return {p.x, p.y, false, segment};
        const Motion m = choose_motion(p, cs, met, coins);
        switch (m.kind) {
            case Motion::None: return {p.x, p.y, true, segment};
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
    return {p.x, p.y, true, kMaxSegments};
}

}  // namespace pourpack::detail
