#include "deposition/sphere_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geometry/coordinate_rounding.hpp"
#include "geometry/support.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/error.hpp"

namespace pourpack::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// A horizontal direction drawn from a free arc narrower than this (radians)
/// is the arc's centre: such an arc is a single direction widened by the
/// tolerance (a balance on two supports in a vertical plane, say).
constexpr double kSnap = 1e-6;
/// A contact is tangent to a roll-off direction w when |w . n| <= kTangent:
/// it stays touching (at first order) and guides the roll-off.
constexpr double kTangent = 1e-7;
/// Cap of t = tan(s/2) on a circle: s < pi (an arc is less than a half turn).
constexpr double kMaxT = 1e8;

constexpr std::int32_t kLeft = wall_partner(Wall::Left);
constexpr std::int32_t kRight = wall_partner(Wall::Right);
constexpr std::int32_t kFront = wall_partner(Wall::Front);
constexpr std::int32_t kBack = wall_partner(Wall::Back);

Vec3 wall_normal(std::int32_t partner) noexcept {
    const auto n = inward_normal(partner_wall(partner), 3);
    return {n[0], n[1], n[2]};
}

}  // namespace

// (Outside the anonymous namespace: roll()'s lambdas capture one, and a
// member template's closure must not hold a type of internal linkage.)
/// An axis-aligned box of centres, centre m and half-widths h: the first
/// filter of a roll's scan, applied to every candidate without branches
/// (most fail it; their loads then overlap instead of waiting behind
/// mispredicted branches). A point is outside when |q - m| > h on any axis.
class CentreBox {
public:
    CentreBox(Vec3 m, Vec3 h) noexcept : m_(m), h_(h) {
#if defined(__SSE2__)
        mxy_ = _mm_set_pd(m.y, m.x), hxy_ = _mm_set_pd(h.y, h.x);
        mz_ = _mm_set_sd(m.z), hz_ = _mm_set_sd(h.z);
#endif
    }
    /// 1 inside, 0 outside.
    int inside(double x, double y, double z) const noexcept {
        // int, not bool: | on purpose (no branches), as clang wants it spelt.
        return 1 - (int(std::abs(x - m_.x) > h_.x) | int(std::abs(y - m_.y) > h_.y) | int(std::abs(z - m_.z) > h_.z));
    }
    /// The same for the point (xy[0], xy[1], *z), x and y as one SSE2 pair
    /// (the same operations lane by lane, so the same answer).
    int inside(const double* xy, const double* z) const noexcept {
#if defined(__SSE2__)
        const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
        const __m128d dxy = _mm_and_pd(_mm_sub_pd(_mm_loadu_pd(xy), mxy_), magnitude);
        // z in the lower lane; the upper lanes are 0 (not > 0: inside).
        const __m128d dz = _mm_and_pd(_mm_sub_pd(_mm_load_sd(z), mz_), magnitude);
        return _mm_movemask_pd(_mm_or_pd(_mm_cmpgt_pd(dxy, hxy_), _mm_cmpgt_pd(dz, hz_))) == 0 ? 1 : 0;
#else
        return inside(xy[0], xy[1], *z);
#endif
    }

private:
    Vec3 m_, h_;
#if defined(__SSE2__)
    __m128d mxy_, hxy_, mz_, hz_;
#endif
};

namespace {

/// The bounding box in x and y of the arc C + rad (cos s e1 + sin s e2) from
/// p0 (s = 0) to p1 (t = tan(s/2) = t_end, less than a half turn): its end
/// points, and an extreme of x or y if the arc passes one (at most one).
[[gnu::always_inline]] inline void arc_box_xy(Vec3 C, Vec3 e1, Vec3 e2, double rad, Vec3 p0, Vec3 p1, double t_end,
                                              double (&lo)[2], double (&hi)[2]) noexcept {
    lo[0] = std::min(p0.x, p1.x), lo[1] = std::min(p0.y, p1.y);
    hi[0] = std::max(p0.x, p1.x), hi[1] = std::max(p0.y, p1.y);
    const double t = t_end, q = 1.0 / (1.0 + t * t);
    const double cs = (1.0 - t * t) * q, sn = 2.0 * t * q;
    const double u1[2] = {e1.x, e1.y}, u2[2] = {e2.x, e2.y}, c[2] = {C.x, C.y};
    for (int k = 0; k < 2; ++k) {
        const double d0 = u2[k], d1 = -sn * u1[k] + cs * u2[k];
        // The extreme's offset, only when the arc passes it (most do not).
        if (d0 > 0.0 && d1 < 0.0) hi[k] = c[k] + rad * std::sqrt(u1[k] * u1[k] + u2[k] * u2[k]);
        if (d0 < 0.0 && d1 > 0.0) lo[k] = c[k] - rad * std::sqrt(u1[k] * u1[k] + u2[k] * u2[k]);
    }
}

/// Whether up = la na + lb nb + lc nc with all three multipliers strictly
/// positive: the three contacts hold the sphere in exact arithmetic (though
/// perhaps by a margin below the tolerance). The multipliers and the triple
/// product det go to lambda and det.
bool held_by_three(Vec3 na, Vec3 nb, Vec3 nc, double (&lambda)[3], double& det) noexcept {
    const Vec3 ab = cross(na, nb);
    det = dot(ab, nc);
    if (!(std::abs(det) > 0.0)) return false;
    multipliers_of_three(na, nb, nc, ab, det, lambda);
    return lambda[0] > 0.0 && lambda[1] > 0.0 && lambda[2] > 0.0;
}
}  // namespace

SphereEngine::SphereEngine(const Container& box, double rmax, const DepositionOptions& options)
    : box_(box),
      rmax_(rmax),
      tol_(kEps * rmax),
      seam_(0.0),
      neck_(options.neck),
      cos_rolling_(rolling_cosine(options.rolling_angle)),
      grid_(box.width, box.depth > 0.0 ? box.depth : box.width, 2.0 * rmax,
            options.count ? 4.0 * static_cast<double>(options.count) + 64.0 : 1e15) {
    // SPEC section 6: the depth W defaults to the width L.
    if (!(box_.depth > 0.0)) box_.depth = box_.width;
    if (box_.cylinder) cyl_ = true, cax_ = cay_ = crad_ = box_.cyl_radius;
    seam_ = tol_ + 1e-14 * std::max(box_.width, box_.depth);
}

void SphereEngine::reserve(std::size_t n) {
    spheres_.reserve(n);
    // Rows for n spheres of the largest size at a packing fraction of 1/2:
    // an upper estimate (reserved, not touched), capped so that a wide
    // distribution does not reserve far more cells than spheres.
    const double base = box_.width * box_.depth;
    const double height = static_cast<double>(n) * (4.0 / 3.0) * std::numbers::pi * rmax_ * rmax_ * rmax_ / (0.5 * base);
    double rows = std::min(height, box_.height) / grid_.cell_z() + 2.0;
    const double columns = static_cast<double>(grid_.nx() * grid_.ny());
    rows = std::min(rows, (8.0 * static_cast<double>(n) + 4.0 * columns) / columns);
    grid_.reserve(n, static_cast<std::size_t>(std::max(rows, 1.0)));
}

void SphereEngine::insert(double x, double y, double z, double r) {
    const auto id = static_cast<std::int32_t>(spheres_.size());
    spheres_.push_back({x, y, z, contact_radius(r, neck_)});
    grid_.insert(id, x, y, z);
    // A later sphere's centre lies within 2 Rmax of the highest one so far.
    const double tol = tolerance_for_height(tol_, z + 2.0 * rmax_);
    if (tol != tol_) tol_ = tol, seam_ = tol_ + 1e-14 * std::max(box_.width, box_.depth);
}

void SphereEngine::wall_plane(std::int32_t partner, double r, int& axis, double& at) const noexcept {
    switch (partner) {
        case kLeft: axis = 0, at = r; return;
        case kRight: axis = 0, at = box_.width - r; return;
        case kFront: axis = 1, at = r; return;
        default: axis = 1, at = box_.depth - r; return;
    }
}

// The highest contact of a vertical fall from p (p.z = +inf: from above
// everything). A sphere touching the start point is left behind by the fall
// (the motion was chosen so): its contact height is the start itself, which
// the test top < p.z - tol excludes. Rows are scanned from the column tops
// down and stop once no lower row can reach the best landing (2D rule).
template <bool Periodic>
SphereEngine::FallHit SphereEngine::fall(Vec3 p, double r, double rho, Near& near) const {
    FallHit best{-1, r};
    const double reach = rho + rmax_;
    std::int64_t x0, x1, y0, y1, row;
    if constexpr (Periodic) {
        const double w = reach + seam_;
        x0 = grid_.unwrapped_x(p.x - w), x1 = grid_.unwrapped_x(p.x + w);
        y0 = grid_.unwrapped_y(p.y - w), y1 = grid_.unwrapped_y(p.y + w);
        row = grid_.top_row_wrapped(x0, x1, y0, y1);
    } else {
        x0 = grid_.column_x(p.x - reach), x1 = grid_.column_x(p.x + reach);
        y0 = grid_.column_y(p.y - reach), y1 = grid_.column_y(p.y + reach);
        row = grid_.top_row(x0, x1, y0, y1);
    }
    if (row < 0) return best;
    if (p.z != kInf) row = std::min(row, grid_.row_of(p.z));
    const double below = p.z - tol_;
    const Sphere* const s = spheres_.origin();
    // (sx, sy): the image shift of a periodic box (zero otherwise). Only one
    // image can be within reach horizontally (reach <= 2 Rmax < L / 2).
    // Each candidate met by the scan is filtered at once, without branches,
    // by the test that does not depend on the scan's progress (within reach
    // horizontally); the survivors are kept and taken in order at the end of
    // each row (or when the buffer is full): the same set in the same order
    // as one pass testing everything in turn.
    struct Kept {
        std::int32_t id;
        double d, d2, z;
    };
    Kept kept[kBatch];
    int m = 0;
    auto flush = [&] {
        for (int k = 0; k < m; ++k) {
            const Kept& c = kept[k];
            if (c.z + (c.d + tol_) < best.z) continue;
            near.add(c.id);
            const double top = c.z + std::sqrt(std::max(c.d * c.d - c.d2, 0.0));
            const bool hit = (c.d2 < c.d * c.d) & (top < below) & (top > best.z);
            best.z = hit ? top : best.z;
            best.id = hit ? c.id : best.id;
        }
        m = 0;
    };
    auto visit = [&](std::int32_t id, [[maybe_unused]] double sx, [[maybe_unused]] double sy) {
        const Sphere& q = s[id];
        double dx = q.x - p.x, dy = q.y - p.y;
        if constexpr (Periodic) dx = (q.x + sx) - p.x, dy = (q.y + sy) - p.y;
        const double d = rho + q.rho;
        const double d2 = dx * dx + dy * dy;
        const double dt = d + tol_;
        kept[m] = {id, d, d2, q.z};
        m += d2 > dt * dt ? 0 : 1;
    };
    for (; row >= 0; --row) {
        if (rows_below_cannot_matter(best.z, row, reach)) break;
        scan_row<Periodic>(x0, x1, y0, y1, row, visit, flush);
    }
    return best;
}

template <bool Periodic>
bool SphereEngine::make_arc(const Motion& m, Vec3 p, double r, double rho, Arc& arc) const {
    // The supports touch p: in a periodic box, through their images nearest p.
    auto centre = [&](std::int32_t id) {
        const Sphere& q = spheres_.origin()[id];
        if constexpr (Periodic) return Vec3{image_near(q.x, p.x, 0), image_near(q.y, p.y, 1), q.z};
        return Vec3{q.x, q.y, q.z};
    };
    const Sphere& sa = spheres_.origin()[m.a];
    const Vec3 ca = centre(m.a);
    const double da = rho + sa.rho;
    if (m.kind == Motion::Meridian) {
        // The great circle through p on |P - c_a| = D_a whose tangent at p is
        // the horizontal direction h projected on the tangent plane: for a
        // roll driven by gravity (h along the normal's horizontal part) the
        // vertical meridian, steepest descent; for a roll-off from a balance
        // (h drawn, the normal vertical to within the tolerance) the
        // meridian along h, passing through p exactly.
        const Vec3 h = m.dir;
        const Vec3 n = normalized(p - ca);
        const Vec3 e2 = normalized(h - dot(h, n) * n);
        if (!(norm2(e2) > 0.5) || !(n.z > 0.0)) return false;
        arc.C = ca;
        arc.rad = da;
        arc.e1 = n;
        arc.e2 = e2;
        // The force n_z(s) = cos s n_z + sin s e2_z reaching zero: the equator.
        arc.t_end = std::min(kMaxT, arc_entry(0.0, n.z, e2.z, kMaxT, 0.0));
        return true;
    }
    // Circle of a and b (a sphere, b a sphere or a side wall): centre C on
    // the axis u, radius rad, and cc = n_a . n_b, constant along it.
    Vec3 u;
    double cc;
    Vec3 cb{0.0, 0.0, 0.0};
    double db = 0.0;
    const bool wall = m.b < 0;
    if (!wall) {
        const Sphere& sb = spheres_.origin()[m.b];
        cb = centre(m.b);
        db = rho + sb.rho;
        const Vec3 dv = cb - ca;
        const double d2 = norm2(dv);
        const double d = std::sqrt(d2);
        if (!(d > 0.0)) return false;
        u = (1.0 / d) * dv;
        const double along = (da * da - db * db + d2) / (2.0 * d);
        const double rad2 = da * da - along * along;
        if (!(rad2 > 0.0)) return false;
        arc.C = ca + along * u;
        arc.rad = std::sqrt(rad2);
        cc = (da * da + db * db - d2) / (2.0 * da * db);
    } else {
        // The plane x = r, x = L - r, y = r or y = W - r (never periodic).
        if constexpr (Periodic) return false;
        int axis;
        double plane;
        wall_plane(m.b, r, axis, plane);
        u = wall_normal(m.b);
        Vec3 c = ca;
        (axis == 0 ? c.x : c.y) = plane;
        const double off = plane - component(ca, axis);
        const double rad2 = da * da - off * off;
        if (!(rad2 > 0.0)) return false;
        arc.C = c;
        arc.rad = std::sqrt(rad2);
        cc = dot(c - ca, u) / da;
    }
    Vec3 e1 = p - arc.C;
    e1 = e1 - dot(e1, u) * u;
    const double ne = norm(e1);
    if (!(ne > 0.0)) return false;
    e1 = (1.0 / ne) * e1;
    Vec3 e2 = cross(u, e1);
    if (dot(e2, m.dir) < 0.0) e2 = -e2;
    arc.e1 = e1;
    arc.e2 = e2;
    // The circle's lowest point bounds the arc (a force vanishes before it).
    double t_low = kMaxT;
    if (e2.z < 0.0) {
        const double nz = std::sqrt(e1.z * e1.z + e2.z * e2.z);
        t_low = e1.z > 0.0 ? (nz + e1.z) / -e2.z : -e2.z / (nz - e1.z);
        t_low = std::min(t_low, kMaxT);
    }
    // The forces: lambda_a det = n_az - cc n_bz, lambda_b det = n_bz - cc n_az,
    // with n_kz(s) = (C.z - c_kz + rad (cos s e1z + sin s e2z)) / D_k (0 for a wall).
    const double det = 1.0 - cc * cc;
    if (!(det > 0.0)) return false;
    const double a0 = (arc.C.z - ca.z) / da, a1 = 1.0 / da;
    const double b0 = wall ? 0.0 : (arc.C.z - cb.z) / db, b1 = wall ? 0.0 : 1.0 / db;
    double t_end = t_low;
    const double ka = a0 - cc * b0, ga = arc.rad * (a1 - cc * b1);
    const double kb = b0 - cc * a0, gb = arc.rad * (b1 - cc * a1);
    if (m.hold != m.a) t_end = std::min(t_end, arc_entry(ka, ga * e1.z, ga * e2.z, t_end, 0.0));
    if (m.hold != m.b) t_end = std::min(t_end, arc_entry(kb, gb * e1.z, gb * e2.z, t_end, 0.0));
    arc.t_end = t_end;
    return true;
}

// The first event along the arc. z decreases monotonically along it, so the
// first event is the highest: rows are scanned top-down with the 2D stopping
// rule, and a sphere whose highest touching point is below the best event so
// far can neither stop the arc nor touch its end point.
template <bool Periodic>
SphereEngine::ArcEnd SphereEngine::roll(const Arc& arc, const Motion& m, double r, double rho, Near& near) const {
    ArcEnd best{ArcEnd::Release, -1, arc.t_end, false};
    const Vec3 C = arc.C, e1 = arc.e1, e2 = arc.e2;
    const double rad = arc.rad;
    auto take = [&](double K, double A, double B, ArcEnd::Kind kind, std::int32_t id) {
        const double t = arc_entry(K, A, B, best.t, tol_);
        if (t < best.t) best = {kind, id, t, K + A <= tol_};
    };
    const Vec3 p0 = C + rad * e1;
    const Vec3 p1 = arc.at(arc.t_end);
    double lo[2], hi[2];
    arc_box_xy(C, e1, e2, rad, p0, p1, arc.t_end, lo, hi);
    // Side walls (none in a periodic box) and the floor (gaps linear in
    // cos s, sin s), when the box reaches them.
    if constexpr (!Periodic) {
      if (cyl_) {
        // The curved wall, when the arc's box reaches out to the cylinder rw.
        const double fx = std::max(std::abs(lo[0] - cax_), std::abs(hi[0] - cax_));
        const double fy = std::max(std::abs(lo[1] - cay_), std::abs(hi[1] - cay_));
        if (m.b != kLeft && std::hypot(fx, fy) >= crad_ - r - tol_) {
            bool touching = false;
            const double t = arc_meets_cylinder(arc, r, best.t, touching);
            if (t < best.t) best = {ArcEnd::Wall, kLeft, t, touching};
        }
      } else {
        if (m.b != kLeft && lo[0] - r <= tol_) take(C.x - r, rad * e1.x, rad * e2.x, ArcEnd::Wall, kLeft);
        if (m.b != kRight && box_.width - r - hi[0] <= tol_)
            take(box_.width - r - C.x, -rad * e1.x, -rad * e2.x, ArcEnd::Wall, kRight);
        if (m.b != kFront && lo[1] - r <= tol_) take(C.y - r, rad * e1.y, rad * e2.y, ArcEnd::Wall, kFront);
        if (m.b != kBack && box_.depth - r - hi[1] <= tol_)
            take(box_.depth - r - C.y, -rad * e1.y, -rad * e2.y, ArcEnd::Wall, kBack);
      }
    }
    if (std::min(p0.z, p1.z) - r <= tol_) take(C.z - r, rad * e1.z, rad * e2.z, ArcEnd::Floor, -1);

    const double reach = rho + rmax_;
    std::int64_t x0, x1, y0, y1, top;
    if constexpr (Periodic) {
        // The arc's box is in unwrapped coordinates near [0, L) x [0, W).
        const double w = reach + seam_;
        x0 = grid_.unwrapped_x(lo[0] - w), x1 = grid_.unwrapped_x(hi[0] + w);
        y0 = grid_.unwrapped_y(lo[1] - w), y1 = grid_.unwrapped_y(hi[1] + w);
        top = grid_.top_row_wrapped(x0, x1, y0, y1);
    } else {
        x0 = grid_.column_x(lo[0] - reach), x1 = grid_.column_x(hi[0] + reach);
        y0 = grid_.column_y(lo[1] - reach), y1 = grid_.column_y(hi[1] + reach);
        top = grid_.top_row(x0, x1, y0, y1);
    }
    if (top < 0) return best;
    const std::int64_t r1 = std::min(top, grid_.row_of(p0.z + reach));
    const std::int64_t r0 = grid_.row_of(p1.z - reach);
    // The box of centres that can reach the arc: its bounding box widened by
    // rho + Rmax, as a centre and half-widths.
    const CentreBox reach_box({0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (p0.z + p1.z)},
                              {0.5 * (hi[0] - lo[0]) + reach + tol_, 0.5 * (hi[1] - lo[1]) + reach + tol_,
                               0.5 * std::abs(p0.z - p1.z) + reach + tol_});
    const double rad2 = rad * rad;
    double z_best = best.t < arc.t_end ? arc.at(best.t).z : p1.z;
    const Sphere* const s = spheres_.origin();
    // The supports themselves need no exclusion: their gap is identically
    // zero along the arc (K = A = B = 0), never an entry (a periodic box
    // sees them through the same image shift as make_arc). A periodic box
    // may see a sphere through two images along one arc: each is a candidate.
    // As in fall: each candidate is filtered at once, without branches, by
    // the box (most candidates fail it; its loads then overlap instead of
    // waiting behind mispredicted branches), and the survivors are tested in
    // order at the end of each row: the same set, the same order, the same
    // arithmetic as one pass over everything. (Filtering by K - R as well,
    // for all of them, was slower: a division and a root.)
    std::int32_t kept[kBatch];
    [[maybe_unused]] double kept_x[Periodic ? kBatch : 1], kept_y[Periodic ? kBatch : 1];
    int n = 0;
    auto flush = [&] {
        for (int k = 0; k < n; ++k) {
            const std::int32_t id = kept[k];
            const Sphere& q = s[id];
            double qx = q.x, qy = q.y;
            if constexpr (Periodic) qx = kept_x[k], qy = kept_y[k];
            const double dq = rho + q.rho;
            if (q.z + dq + tol_ < z_best) continue;
            const Vec3 w{C.x - qx, C.y - qy, C.z - q.z};
            const double inv = 1.0 / dq;
            const double K = 0.5 * (norm2(w) + rad2 - dq * dq) * inv;
            const double A = rad * dot(e1, w) * inv;
            const double B = rad * dot(e2, w) * inv;
            // Its ball must reach the circle (within tol) to matter at all.
            const double R = std::sqrt(A * A + B * B);
            if (K - R > tol_) continue;
            near.add(id);
            const double t = arc_entry_r(K, A, B, R, best.t, tol_);
            if (t < best.t) {
                best = {ArcEnd::Sphere, id, t, K + A <= tol_};
                z_best = arc.at(t).z;
            }
        }
        n = 0;
    };
    auto visit = [&](std::int32_t id, [[maybe_unused]] double sx, [[maybe_unused]] double sy) {
        const Sphere& q = s[id];
        kept[n] = id;
        if constexpr (Periodic) {
            const double qx = q.x + sx, qy = q.y + sy;
            kept_x[n] = qx, kept_y[n] = qy;
            n += reach_box.inside(qx, qy, q.z);
        } else {
            n += reach_box.inside(&q.x, &q.z);
        }
    };
    for (std::int64_t row = r1; row >= r0; --row) {
        if (rows_below_cannot_matter(z_best, row, reach)) break;
        scan_row<Periodic>(x0, x1, y0, y1, row, visit, flush);
    }
    return best;
}

double SphereEngine::arc_meets_cylinder(const Arc& arc, double r, double t_end, bool& touching) const {
    const double rw = crad_ - r;
    const Polynomial q = arc_wall_quartic(arc.C, arc.rad, arc.e1, arc.e2, cax_, cay_, rw);
    auto gap = [&](double t) {
        const Vec3 p = arc.at(t);
        return rw - std::hypot(p.x - cax_, p.y - cay_);
    };
    touching = gap(0.0) <= tol_;
    double t = first_entry(q, t_end, tol_, gap);
    // An entry within the tolerance of the start is the touching wall, entered at once.
    if (touching && 2.0 * t * arc.rad <= tol_) t = 0.0;
    return t;
}

bool SphereEngine::make_wall_curve(const Motion& m, Vec3 p, double r, double rho, WallCurve& k) const {
    const Sphere& sa = spheres_.origin()[m.a];
    const double rw = crad_ - r;
    if (!(rw > 0.0) || m.a < 0) return false;
    k = WallCurve::through(p, {sa.x, sa.y, sa.z}, rho + sa.rho, cax_, cay_, rw, m.dir);
    // Its ends: the lowest point (du/ds = 0) and the support's equator
    // (u = D^2). The wall's force, proportional to rw + (u - Ku) / (2 rw),
    // grows with u along the way down: it never falls to zero there.
    const double t_low = std::min(kMaxT, arc_entry(0.0, k.Bu, -k.Au, kMaxT, 0.0));
    const double t_eq = arc_entry(k.D * k.D - k.Ku, -k.Au, -k.Bu, t_low, 0.0);
    k.equator = t_eq <= t_low;
    k.t_end = std::min(t_low, t_eq);
    return true;
}

// The first event along the curve: the floor (a support lower than the
// sphere's radius), or another sphere (the quartic's roots). z falls along it.
SphereEngine::ArcEnd SphereEngine::roll_wall_curve(const WallCurve& k, const Motion& m, double r, double rho,
                                                   Near& near) const {
    ArcEnd best{ArcEnd::Release, -1, k.t_end, false};
    if (k.c.z < r) {
        const double drop = r - k.c.z;
        const double t = arc_entry(k.D * k.D - k.Ku - drop * drop, -k.Au, -k.Bu, best.t, 0.0);
        if (t < best.t) best = {ArcEnd::Floor, -1, t, false};
    }
    // The curve's box: its horizontal arc (centre a, radius rw, less than a
    // half turn) and its heights at the two ends.
    const Vec3 p0 = k.at(0.0), p1 = k.at(best.t);
    double lo[2], hi[2];
    arc_box_xy({k.ax, k.ay, 0.0}, {k.e0x, k.e0y, 0.0}, {k.f0x, k.f0y, 0.0}, k.rw, p0, p1, best.t, lo, hi);
    const double reach = rho + rmax_ + tol_;
    near.add(m.a);
    const std::int64_t x0 = grid_.column_x(lo[0] - reach), x1 = grid_.column_x(hi[0] + reach);
    const std::int64_t y0 = grid_.column_y(lo[1] - reach), y1 = grid_.column_y(hi[1] + reach);
    if (grid_.top_row(x0, x1, y0, y1) < 0) return best;
    const std::int64_t r0 = grid_.row_of(p1.z - reach), r1 = grid_.row_of(p0.z + reach);
    const Sphere* const s = spheres_.origin();
    auto consider = [&](std::int32_t id) {
        if (id == m.a) return;
        const Sphere& q = s[id];
        const double dq = rho + q.rho, w = dq + tol_;
        if (q.x < lo[0] - w || q.x > hi[0] + w || q.y < lo[1] - w || q.y > hi[1] + w || q.z > p0.z + w ||
            q.z < p1.z - w)
            return;
        near.add(id);
        const Vec3 c{q.x, q.y, q.z};
        auto gap = [&](double t) { return norm(k.at(t) - c) - dq; };
        const double t = first_entry(k.sphere_quartic(c, dq), best.t, tol_, gap);
        if (t < best.t) {
            const bool touching = gap(0.0) <= tol_;
            best = {ArcEnd::Sphere, id, touching && 2.0 * t * k.rw <= tol_ ? 0.0 : t, touching};
        }
    };
    for (std::int64_t row = r1; row >= r0; --row) grid_.for_each(x0, x1, y0, y1, row, consider);
    return best;
}

template <bool Periodic>
void SphereEngine::contacts_at(Vec3 p, double r, double rho, const Near& near, Contacts& cs) const {
    cs.count = 0;
    cs.at = p;
    cs.floor = p.z - r <= tol_;
    auto add_wall = [&](std::int32_t partner, double gap) {
        if (gap <= tol_ && cs.count < kMaxContacts) {
            cs.ids[cs.count] = partner;
            cs.normals[cs.count] = wall_normal(partner);
            ++cs.count;
        }
    };
    if constexpr (!Periodic) {
        if (cyl_) {
            const double dx = cax_ - p.x, dy = cay_ - p.y, d = std::hypot(dx, dy);
            if (crad_ - r - d <= tol_ && cs.count < kMaxContacts) {
                cs.ids[cs.count] = kLeft;
                cs.normals[cs.count] = d > 0.0 ? Vec3{dx / d, dy / d, 0.0} : Vec3{1.0, 0.0, 0.0};
                ++cs.count;
            }
        } else {
            add_wall(kLeft, p.x - r);
            add_wall(kRight, box_.width - r - p.x);
            add_wall(kFront, p.y - r);
            add_wall(kBack, box_.depth - r - p.y);
        }
    }
    auto consider = [&](std::int32_t id) {
        const Sphere& q = spheres_.origin()[id];
        Vec3 v{p.x - q.x, p.y - q.y, p.z - q.z};
        if constexpr (Periodic) v.x = p.x - image_near(q.x, p.x, 0), v.y = p.y - image_near(q.y, p.y, 1);
        const double lim = rho + q.rho + tol_;
        const double v2 = norm2(v);
        if (v2 > lim * lim || cs.count >= kMaxContacts) return;
        if constexpr (Periodic) {
            // A sphere met through two images by one scan is one contact
            // (one image at most touches: L, W > 4 Rmax).
            for (int k = 0; k < cs.count; ++k)
                if (cs.ids[k] == id) return;
        }
        cs.ids[cs.count] = id;
        cs.normals[cs.count] = v2 > 0.0 ? (1.0 / std::sqrt(v2)) * v : Vec3{0.0, 0.0, 1.0};
        if (cyl_ && cs.count > 0 && cs.ids[0] == kLeft) {
            // Against the curved wall (found first), a partner met within the
            // tolerance of its equator (horizontally: D (1 - cos) <= tol) does
            // not hold against a fall, which passes it by no more than the
            // tolerance (as fall() leaves a sphere touching the start behind):
            // its normal is taken as horizontal. Else a sphere wedged just
            // above a support's equator against the wall has nearly opposite
            // normals, and an ill-conditioned projection. (Only there: in the
            // bulk the engine's own rules handle such a partner, as in a box.)
            Vec3& nn = cs.normals[cs.count];
            const double d = rho + q.rho;
            if (nn.z * nn.z * d <= 2.0 * tol_) nn = normalized(Vec3{nn.x, nn.y, 0.0});
        }
        ++cs.count;
    };
    if (!near.overflow) {
        for (int k = 0; k < near.count; ++k) consider(near.ids[k]);
        return;
    }
    const double reach = rho + rmax_ + tol_;
    const std::int64_t r0 = grid_.row_of(p.z - reach), r1 = grid_.row_of(p.z + reach);
    if constexpr (Periodic) {
        const double w = reach + seam_;
        const std::int64_t x0 = grid_.unwrapped_x(p.x - w), x1 = grid_.unwrapped_x(p.x + w);
        const std::int64_t y0 = grid_.unwrapped_y(p.y - w), y1 = grid_.unwrapped_y(p.y + w);
        if (grid_.top_row_wrapped(x0, x1, y0, y1) < 0) return;
        for (std::int64_t row = r0; row <= r1; ++row)
            grid_.for_each_wrapped(x0, x1, y0, y1, row, box_.width, box_.depth,
                                   [&](std::int32_t id, double, double) { consider(id); });
    } else {
        const std::int64_t x0 = grid_.column_x(p.x - reach), x1 = grid_.column_x(p.x + reach);
        const std::int64_t y0 = grid_.column_y(p.y - reach), y1 = grid_.column_y(p.y + reach);
        if (grid_.top_row(x0, x1, y0, y1) < 0) return;
        for (std::int64_t row = r0; row <= r1; ++row) grid_.for_each(x0, x1, y0, y1, row, consider);
    }
}

// Against the curved wall at the lowest point of its curve with a sphere it
// touches (or where that curve is level), every way along the wall climbs,
// out of that sphere or into it: the wall's tangent is blocked both ways at
// second order. With the tangent and its opposite added to the normals, the
// cone test decides: a rest on one support at the valley (which a flat wall
// never gives), or on a support below with a sphere beside it across the
// axis (a column two diameters wide).
bool SphereEngine::valley_rest(const Contacts& cs) const noexcept {
    if (cs.index_of(kLeft) < 0) return false;
    for (int k = 0; k < cs.count; ++k) {
        if (cs.ids[k] < 0) continue;
        const Sphere& q = spheres_.origin()[cs.ids[k]];
        if (!wall_curve_valley(cs.at, {q.x, q.y, q.z}, cax_, cay_, tol_, norm(cs.at - Vec3{q.x, q.y, q.z})))
            continue;
        Vec3 n[kMaxContacts + 3];
        for (int j = 0; j < cs.count; ++j) n[j] = cs.normals[j];
        const Vec3 t = wall_tangent(cs.at, cax_, cay_);
        n[cs.count] = t;
        n[cs.count + 1] = -t;
        return is_supported_3d(n, cs.count + 2, kEps);
    }
    return false;
}

SphereEngine::Motion SphereEngine::decide(const Contacts& cs, SplitMix64& coins, std::uint32_t& balances) const {
    Motion m;
    if (cyl_ && valley_rest(cs)) {
        m.kind = Motion::Rest;
        return m;
    }
    const GravityProjection g = project_gravity(cs.normals, cs.count, kEps);
    if (g.size < 0) {
        m.kind = Motion::Locked;
        // Cylinder: a sphere wedged between the wall and a support just above
        // its equator (their normals nearly opposite, the projection
        // ill-conditioned) slides down their curve to the equator or a valley.
        if (cyl_) {
            const int w = cs.index_of(kLeft);
            int best = -1;
            double most = -0.999;
            for (int k = 0; k < cs.count; ++k)
                if (cs.ids[k] >= 0 && w >= 0 && dot(cs.normals[k], cs.normals[w]) < most)
                    most = dot(cs.normals[k], cs.normals[w]), best = k;
            if (best >= 0) {
                m.kind = Motion::Circle;
                m.a = cs.ids[best];
                m.b = kLeft;
                m.dir = cross(cs.normals[w], Vec3{0.0, 0.0, 1.0});
            }
        }
        return m;
    }
    // Rolling friction: at rest where up lies within the angle of the cone
    // of the normals (the steepest free path is no steeper than the angle:
    // Moreau's |v| is the sine of up's angle to the cone), a balance included.
    // Only here, at a segment's end: along a roll the slope never falls
    // while every force holds (docs/containers.md), so no roll stops midway.
    if (cos_rolling_ <= 1.0 && (g.balanced || within_rolling_angle_3d(cs.normals, cs.count, cos_rolling_))) {
        m.kind = Motion::Rest;
        return m;
    }
    if (!g.balanced) {
        if (g.size == 0) {
            m.kind = Motion::Fall;
            return m;
        }
        if (g.size == 1) {
            const Vec3 n = cs.normals[g.active[0]];
            m.kind = Motion::Meridian;
            m.a = cs.ids[g.active[0]];
            m.dir = normalized(Vec3{n.x, n.y, 0.0});
            return m;
        }
        // Two: a sphere first (two walls never both hold a force).
        std::int32_t a = cs.ids[g.active[0]], b = cs.ids[g.active[1]];
        if (a < 0) std::swap(a, b);
        if (a < 0) {
            m.kind = Motion::Locked;
            return m;
        }
        m.kind = Motion::Circle;
        m.a = a;
        m.b = b;
        m.dir = g.v;
        return m;
    }
    return balance(cs, g, coins, balances);
}

// Balanced: at rest if no horizontal direction is free, else an exact
// balance to roll off from along a free direction drawn at random.
SphereEngine::Motion SphereEngine::balance(const Contacts& cs, const GravityProjection& g, SplitMix64& coins,
                                           std::uint32_t& balances) const {
    Motion m;
    // With rolling friction a balance is a rest: the way off it starts level.
    if (cos_rolling_ <= 1.0 || strictly_held_by_three(g, kEps)) {
        m.kind = Motion::Rest;
        return m;
    }
    const FreeDirections f = free_directions(cs.normals, cs.count, kEps);
    if (f.empty()) {
        m.kind = Motion::Rest;
        return m;
    }
    double u = coins.uniform() * f.total;
    int k = 0;
    for (; k + 1 < f.count && u > f.width[k]; ++k) u -= f.width[k];
    const double angle = f.width[k] < kSnap ? f.start[k] + 0.5 * f.width[k] : f.start[k] + std::min(u, f.width[k]);
    ++balances;
    const Vec3 w = horizontal(angle);
    const Motion off = roll_off(cs, w);
    if (off.kind != Motion::Locked) return off;
    // No contact set tangent to w guides the roll-off. The contacts that
    // carry the weight at the balance (positive multipliers) keep touching as
    // it starts (a force does not jump): two spheres, the top of their common
    // circle, roll along it on the side of w. This is the balance on a support
    // just above its equator (a small force) and a sphere nearly dead-centre
    // under the moving one, all normals in one vertical plane: the free arc
    // lies around the plane's normal, widened by tol / |h| of the nearly
    // vertical contact, and w drawn in it misses the tangency of the other by
    // more than kTangent (|w . n| up to tol + width). Only a roll-off that
    // would lock takes this path: every other motion is unchanged.
    int held[3], nheld = 0;
    for (int j = 0; j < g.size; ++j)
        if (g.lambda[j] > kEps) held[nheld++] = g.active[j];
    if (nheld == 2 && cs.ids[held[0]] >= 0 && cs.ids[held[1]] >= 0) {
        Motion m2;
        m2.kind = Motion::Circle;
        m2.a = cs.ids[held[0]];
        m2.b = cs.ids[held[1]];
        m2.dir = w;
        return m2;
    }
    return off;
}

// The motion that rolls off an exact balance along the horizontal direction
// w: the contacts tangent to w (w . n = 0) stay and guide it: one sphere
// with a vertical normal (a dead-centre landing), its meridian along w; two
// contacts (the top of their common circle), that circle along w.
SphereEngine::Motion SphereEngine::roll_off(const Contacts& cs, Vec3 w) const {
    int spheres[3], nsph = 0;
    int walls[4], nwall = 0;
    for (int k = 0; k < cs.count; ++k) {
        if (std::abs(dot(w, cs.normals[k])) > kTangent) continue;
        if (cs.ids[k] >= 0) {
            if (nsph < 3) spheres[nsph] = k;
            ++nsph;
        } else if (nwall < 4) {
            walls[nwall++] = k;
        }
    }
    Motion m;
    m.kind = Motion::Locked;
    m.dir = w;
    if (nsph == 1) {
        const Vec3 n = cs.normals[spheres[0]];
        m.a = cs.ids[spheres[0]];
        if (std::sqrt(n.x * n.x + n.y * n.y) <= kTangent) {
            m.kind = Motion::Meridian;
            return m;
        }
        int found = -1, nfound = 0;
        for (int j = 0; j < nwall; ++j)
            if (std::abs(dot(cs.normals[walls[j]], n)) > kTangent) found = walls[j], ++nfound;
        if (nfound == 1) {
            m.kind = Motion::Circle;
            m.b = cs.ids[found];
        }
        return m;
    }
    if (nsph == 2) {
        m.kind = Motion::Circle;
        m.a = cs.ids[spheres[0]];
        m.b = cs.ids[spheres[1]];
    }
    return m;
}

std::int32_t SphereEngine::held_against(const Contacts& cs, const Motion& m) noexcept {
    const int ia = cs.index_of(m.a), ib = cs.index_of(m.b);
    if (ia < 0 || ib < 0) return kNoPartner;
    for (int k = 0; k < cs.count; ++k) {
        if (k == ia || k == ib || !(dot(m.dir, cs.normals[k]) > kTangent)) continue;
        double lambda[3], det;
        if (held_by_three(cs.normals[ia], cs.normals[ib], cs.normals[k], lambda, det)) return cs.ids[k];
    }
    return kNoPartner;
}

template <bool Periodic>
void SphereEngine::gap_along(const Arc& arc, std::int32_t id, Vec3 near_to, double r, double rho, double& K, double& A,
                             double& B) const {
    const Vec3 C = arc.C, e1 = arc.e1, e2 = arc.e2;
    const double rad = arc.rad;
    if (id < 0) {
        // A side wall: the gap to its plane, linear in cos s, sin s (as roll).
        int axis;
        double at;
        wall_plane(id, r, axis, at);
        const double sign = component(wall_normal(id), axis);
        K = sign * (component(C, axis) - at);
        A = sign * rad * component(e1, axis);
        B = sign * rad * component(e2, axis);
        return;
    }
    const Sphere& q = spheres_.origin()[id];
    double qx = q.x, qy = q.y;
    if constexpr (Periodic) qx = image_near(q.x, near_to.x, 0), qy = image_near(q.y, near_to.y, 1);
    const double dq = rho + q.rho, inv = 1.0 / dq;
    const Vec3 w{C.x - qx, C.y - qy, C.z - q.z};
    K = 0.5 * (norm2(w) + rad * rad - dq * dq) * inv;
    A = rad * dot(e1, w) * inv;
    B = rad * dot(e2, w) * inv;
}

bool SphereEngine::balance_on(const Contacts& cs, std::int32_t a, std::int32_t b, std::int32_t c,
                              GravityProjection& g) noexcept {
    const int idx[3] = {cs.index_of(a), cs.index_of(b), cs.index_of(c)};
    if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0) return false;
    if (!held_by_three(cs.normals[idx[0]], cs.normals[idx[1]], cs.normals[idx[2]], g.lambda, g.det)) return false;
    g.size = 3;
    for (int j = 0; j < 3; ++j) g.active[j] = idx[j];
    g.v = {0.0, 0.0, 0.0};
    g.balanced = true;
    return true;
}

SpherePlacement SphereEngine::drop(double r, double x0, double y0, SplitMix64& coins,
                                   std::vector<TraceSegment>* trace) const {
    if (trace)
        return box_.periodic ? drop_in<true, true>(r, x0, y0, coins, trace)
                             : drop_in<false, true>(r, x0, y0, coins, trace);
    return box_.periodic ? drop_in<true, false>(r, x0, y0, coins, nullptr)
                         : drop_in<false, false>(r, x0, y0, coins, nullptr);
}

SpherePlacement SphereEngine::settle(double r, double x0, double y0, double z0, SplitMix64& coins) const {
    return box_.periodic ? drop_in<true, false>(r, x0, y0, coins, nullptr, z0)
                         : drop_in<false, false>(r, x0, y0, coins, nullptr, z0);
}

template <bool Periodic>
double SphereEngine::raise_until_free(double x, double y, double z, double rho) const {
    const double reach = rho + rmax_ + tol_;
    // Each lift puts the centre on top of a sphere it overlapped, strictly
    // higher: passes repeat until one lifts nothing (a finite set of spheres).
    for (;;) {
        double lifted = z;
        auto consider = [&](std::int32_t id, double sx, double sy) {
            const Sphere& q = spheres_.origin()[id];
            const double dx = q.x + sx - x, dy = q.y + sy - y, dz = q.z - lifted;
            const double d = rho + q.rho, lim = d - tol_;
            const double h2 = dx * dx + dy * dy;
            if (h2 + dz * dz >= lim * lim) return;
            lifted = std::max(lifted, q.z + std::sqrt(std::max(d * d - h2, 0.0)));
        };
        const std::int64_t r0 = grid_.row_of(z - reach), r1 = grid_.row_of(z + reach);
        if constexpr (Periodic) {
            const double w = reach + seam_;
            const std::int64_t x0 = grid_.unwrapped_x(x - w), x1 = grid_.unwrapped_x(x + w);
            const std::int64_t y0 = grid_.unwrapped_y(y - w), y1 = grid_.unwrapped_y(y + w);
            if (grid_.top_row_wrapped(x0, x1, y0, y1) < 0) return z;
            for (std::int64_t row = r0; row <= r1; ++row)
                grid_.for_each_wrapped(x0, x1, y0, y1, row, box_.width, box_.depth, consider);
        } else {
            const std::int64_t x0 = grid_.column_x(x - reach), x1 = grid_.column_x(x + reach);
            const std::int64_t y0 = grid_.column_y(y - reach), y1 = grid_.column_y(y + reach);
            if (grid_.top_row(x0, x1, y0, y1) < 0) return z;
            for (std::int64_t row = r0; row <= r1; ++row)
                grid_.for_each(x0, x1, y0, y1, row, [&](std::int32_t id) { consider(id, 0.0, 0.0); });
        }
        if (!(lifted > z)) return z;
        z = lifted;
    }
}

template <bool Periodic, bool Trace>
SpherePlacement SphereEngine::drop_in(double r, double x0, double y0, SplitMix64& coins,
                                      [[maybe_unused]] std::vector<TraceSegment>* trace, double z0) const {
    if constexpr (Periodic) x0 = wrap_into(x0, box_.width), y0 = wrap_into(y0, box_.depth);
    const double rho = contact_radius(r, neck_);
    SpherePlacement out{x0, y0, r, false, 0, 0};
    Vec3 p{x0, y0, kInf};
    Motion m;
    Contacts cs;
    auto finish = [&](bool locked) {
        out.x = p.x;
        out.y = p.y;
        out.z = p.z;
        out.locked = locked;
        return out;
    };
    // Whether the motion to come leaves an exact balance (a roll-off).
    bool rolls_off = false;
    // Tracing a roll: the arc in the frame of its start p (periodic: the
    // supports' images nearest it), ending where the centre is put.
    [[maybe_unused]] auto trace_roll = [&](const Arc& arc, double t, Vec3 from, const Motion& mo, bool floor) {
        const Vec3 q = arc.at(t);
        TraceSegment s;
        s.kind = TraceSegment::Kind::Roll;
        s.x0 = from.x, s.y0 = from.y, s.z0 = from.z;
        s.x1 = q.x, s.y1 = q.y, s.z1 = floor ? r : q.z;
        s.pivot = mo.a;
        s.support2 = mo.kind == Motion::Circle ? mo.b : -1;
        s.cx = arc.C.x, s.cy = arc.C.y, s.cz = arc.C.z;
        s.radius = arc.rad;
        s.e1 = {arc.e1.x, arc.e1.y, arc.e1.z};
        s.e2 = {arc.e2.x, arc.e2.y, arc.e2.z};
        s.angle = 2.0 * std::atan(t);
        s.balance = rolls_off;
        trace->push_back(s);
        rolls_off = false;
    };
    if (z0 != kInf) {
        // A start point (settle): free it, then its contacts there, found by
        // a grid search, decide the first motion as at the end of a segment.
        p.z = raise_until_free<Periodic>(x0, y0, z0, rho);
        out.raised = p.z != z0;
        Near everything;
        everything.overflow = true;
        contacts_at<Periodic>(p, r, rho, everything, cs);
        if (cs.floor) return finish(false);
        m = decide(cs, coins, out.balances);
        if (m.kind == Motion::Rest) return finish(false);
        if (m.kind == Motion::Locked) return finish(true);
    }
    rolls_off = out.balances != 0;
    // A contact the motion on two supports enters at once: if the three hold
    // the sphere (all forces positive), a balance on them, decided as one.
    enum class Next { NotHeld, Continue, Rest, Locked };
    auto balance_with = [&](std::int32_t third) {
        GravityProjection g3;
        if (!balance_on(cs, m.a, m.b, third, g3)) return Next::NotHeld;
        const std::uint32_t before = out.balances;
        m = balance(cs, g3, coins, out.balances);
        rolls_off = out.balances != before;
        return m.kind == Motion::Rest ? Next::Rest : m.kind == Motion::Locked ? Next::Locked : Next::Continue;
    };
    for (std::uint32_t segment = 1; segment <= kMaxSegments; ++segment) {
        out.events = segment;
        Near near;
        if (m.kind == Motion::Fall) {
            const FallHit hit = fall<Periodic>(p, r, rho, near);
            if constexpr (Trace) {
                TraceSegment s;
                s.x0 = s.x1 = p.x;
                s.y0 = s.y1 = p.y;
                s.z0 = p.z;
                s.z1 = hit.z;
                trace->push_back(s);
            }
            p.z = hit.z;
            if (hit.id < 0) return finish(false);
        } else if (cyl_ && m.kind == Motion::Circle && m.b == kLeft) {
            // On one sphere against the cylinder wall: along their curve.
            WallCurve k;
            if (!make_wall_curve(m, p, r, rho, k)) return finish(true);
            const ArcEnd end = roll_wall_curve(k, m, r, rho, near);
            if (end.t == 0.0 && end.touching && end.kind == ArcEnd::Sphere) {
                // A touching sphere the curve enters at once: if the three
                // hold the sphere, a balance on them, decided as one.
                const Next next = balance_with(end.id);
                if (next == Next::Continue) continue;
                return finish(next != Next::Rest);
            }
            p = k.at(end.t);
            if (end.kind == ArcEnd::Floor) {
                p.z = r;
                return finish(false);
            }
            // At the support's equator z = c_z + sqrt(D^2 - u) has lost half
            // its digits (sqrt of a rounding): the equator's height exactly.
            if (end.kind == ArcEnd::Release && k.equator) p.z = k.c.z;
        } else {
            Arc arc;
            if (!make_arc<Periodic>(m, p, r, rho, arc)) return finish(true);
            // A roll-off that climbs: the balance was one by the tolerance
            // only, on the slope of the two supports' circle just short of
            // its top (|v| <= tol), and the direction drawn is free by the
            // tolerance only (both supports' normals point against it by less
            // than tol). When a third contact L blocks the way down (the
            // roll-off leaves it at first order) and the three hold the
            // sphere in exact arithmetic, the roll-off climbs over the top and
            // down the other side into the next contact E, where L is left by
            // more than tol: in a square pocket of four spheres whose fourth
            // is missed by about tol, that is the mirror image of this
            // balance, which rolls back (a cycle up to the segment guard).
            // So a roll-off of this kind that ends no lower than it starts (by
            // tol) and not at a rest stops where the gaps of L and E are
            // equal if that is a rest (the whole pocket within tol), else
            // leaves the sphere held where it is; any other one goes on as
            // before. Only a start more than tol / 4 along the arc from the
            // top takes this path (never the rounding of a roll-off from the
            // top itself).
            std::int32_t left = kNoPartner;
            if (rolls_off && m.kind == Motion::Circle && arc.e2.z > 0.0 &&
                arc.rad * std::atan2(arc.e2.z, arc.e1.z) > 0.25 * tol_)
                left = held_against(cs, m);
            // (The pocket's gaps are those of spheres and flat walls.)
            if (cyl_ && left < 0) left = kNoPartner;
            const ArcEnd end = roll<Periodic>(arc, m, r, rho, near);
            if (left != kNoPartner && (end.kind == ArcEnd::Sphere || (end.kind == ArcEnd::Wall && !cyl_)) &&
                !(arc.at(end.t).z < p.z - tol_)) {
                auto rests_at = [&](double t, Vec3& q) {
                    q = arc.at(t);
                    if constexpr (Periodic) q.x = wrap_into(q.x, box_.width), q.y = wrap_into(q.y, box_.depth);
                    Contacts there;
                    contacts_at<Periodic>(q, r, rho, near, there);
                    return there.floor || is_supported_3d(there.normals, there.count, kEps);
                };
                Vec3 q;
                if (!rests_at(end.t, q)) {
                    // f_L - f_E rises from -f_E(0) < 0 to f_L(end) > 0.
                    double kl, al, bl, ke, ae, be;
                    gap_along<Periodic>(arc, left, p, r, rho, kl, al, bl);
                    gap_along<Periodic>(arc, end.id, arc.at(end.t), r, rho, ke, ae, be);
                    const double t = arc_entry(ke - kl, ae - al, be - bl, end.t, 0.0);
                    if (t <= end.t && rests_at(t, q)) {
                        if constexpr (Trace) trace_roll(arc, t, p, m, false);
                        p = q;
                    }
                    return finish(false);
                }
            }
            if (end.t == 0.0 && end.touching && end.kind != ArcEnd::Floor) {
                // A touching contact the arc enters at once (at second
                // order): roll along the circle of the support and it.
                if (m.kind == Motion::Meridian && (end.kind == ArcEnd::Sphere || end.kind == ArcEnd::Wall)) {
                    m = {Motion::Circle, m.a, end.id, arc.e2, end.id};
                    continue;
                }
                // On two supports: gravity, projected within the tolerance,
                // pointed into a third contact (v . n >= -tol for it) that the
                // circle then enters at once. If the three hold the sphere
                // (all forces positive), it is a balance on them, decided as
                // one: a rest, or a roll-off.
                if (m.kind == Motion::Circle && (end.kind == ArcEnd::Sphere || end.kind == ArcEnd::Wall)) {
                    const Next next = balance_with(end.id);
                    if (next == Next::Continue) continue;
                    return finish(next != Next::Rest);
                }
                return finish(true);
            }
            if constexpr (Trace) trace_roll(arc, end.t, p, m, end.kind == ArcEnd::Floor);
            p = arc.at(end.t);
            if constexpr (Periodic) p.x = wrap_into(p.x, box_.width), p.y = wrap_into(p.y, box_.depth);
            if (end.kind == ArcEnd::Floor) {
                p.z = r;
                return finish(false);
            }
            // The supports are in `near`: they touch every point of the arc,
            // so the scan that found its end met them.
        }
        contacts_at<Periodic>(p, r, rho, near, cs);
        if (cs.floor) return finish(false);
        const std::uint32_t balances = out.balances;
        m = decide(cs, coins, out.balances);
        rolls_off = out.balances != balances;
        if (m.kind == Motion::Rest) return finish(false);
        if (m.kind == Motion::Locked) return finish(true);
    }
    return finish(true);
}

SpherePour pour_spheres(const DepositionOptions& o) {
    // The driver's own loop (deposition.cpp), so that tests and benchmarks
    // pour exactly what `generate --dim 3` pours.
    Deposition d(o);
    d.compute();
    const Packing& p = d.packing();
    const DepositionStats& s = d.stats();
    SpherePour out;
    out.x = p.x;
    out.y = p.y;
    out.z = p.z;
    out.r = p.r;
    out.attempts = s.attempts;
    out.discards = s.discards;
    out.locked = s.locked;
    out.balances = s.balances;
    out.events = s.events;
    return out;
}

}  // namespace pourpack::detail
