// The exact, event-driven deposition engine for spheres (SPEC section 6),
// the 3D counterpart of ExactEngine. A dropped sphere moves through segments,
// each solved in closed form, never stepped:
//   fall      - vertical, to the highest contact height z_i + sqrt(D^2 - d_xy^2)
//               among the spheres within reach, or the floor;
//   meridian  - roll on one support along the vertical great circle through
//               both centres (steepest descent on the sphere |P - c_i| = D_i),
//               down to the support's equator, where it detaches and falls;
//   circle    - roll on two supports (two spheres, or a sphere and a side
//               wall) along the circle where the two constraint surfaces
//               meet, downward, until one contact force falls to zero.
// Along an arc c(s) = C + rho (cos s e1 + sin s e2) every event (another
// sphere, a side wall, the floor, a force reaching zero, the equator) is
// K + A cos s + B sin s = 0, solved as a quadratic in t = tan(s/2)
// (arc_entry). At each segment's end the contacts there decide the next
// motion by projecting gravity onto their cone (geometry/sphere_support.hpp):
// fall, meridian, circle, rest (floor, or up strictly inside the cone), or an
// exact balance (a zero force: a dead-centre landing, the 2:1 coincidence of
// SPEC section 6 item 4), from which the sphere rolls off along a horizontal
// direction drawn from its random stream among those its contacts leave free.
// A balance by the tolerance only, next to the top of the circle of two
// supports and against a third contact that holds it in exact arithmetic,
// whose roll-off would climb over that top and come to no lower point that is
// not a rest (a square pocket of four missed by about the tolerance: the
// mirror balance, and back), stops where the gaps of the contact it leaves
// and the one it meets are equal if that is a rest, else stays (drop_in).
//
// Tolerance: one number, kEps = 1e-10. Lengths (touching, events) use
// kEps * Rmax, directions and multipliers (the cone tests) use kEps.
//
// A cylindrical container (box.cylinder, issue 16; geometry/cylinder_wall.hpp):
// the four side planes give way to one curved wall (partner Wall::Left).
// Arcs meet it at the roots of a quartic, isolated robustly; a roll on one
// sphere against it follows the curve where the two surfaces meet (not a
// circle, segment `wall curve`), which ends at the curve's lowest point (a
// rest on two contacts: a valley, wall_curve_valley), at the support's
// equator, where the wall's force vanishes, or at the floor or another sphere.
//
// Periodic side boundaries (SPEC section 7, box.periodic): x and y wrap with
// periods L and W, there are no side walls, and every test sees a partner
// through an image: the fall and the roll scans visit the grid's columns
// unwrapped (each with its image shift), the supports of an arc and the
// contacts at a point are taken through the image nearest the moving centre
// (they touch it, and L, W > 4 Rmax leave one touching image at most). The
// moving centre is wrapped back into [0, L) x [0, W) after every roll. The
// scans are templates on `periodic` so that the walled box keeps its code
// and its results bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "deposition/engine.hpp"
#include "pourpack/contacts.hpp"
#include "deposition/sphere_grid.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/sphere_support.hpp"
#include "geometry/vec3.hpp"
#include "memory/huge_pages.hpp"
#include "memory/sliding_vector.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::detail {

/// Where a dropped sphere came to rest.
struct SpherePlacement {
    double x;
    double y;
    double z;
    bool locked = false;         ///< rest only because no motion was possible (degenerate)
    std::uint32_t events = 0;    ///< fall / roll segments it took
    std::uint32_t balances = 0;  ///< exact balances it rolled off (SPEC section 6 item 4)
    bool raised = false;         ///< settle: the start overlapped a sphere and was raised until free
};

/// The random draws of attempt k in 3D, as draw_attempt in 2D: radius, then
/// x0 uniform on [R, L - R], then y0 uniform on [R, W - R] (periodic box:
/// on [0, L) and [0, W), W defaulting to L); tie-breaking draws come from the
/// same stream afterwards.
struct SphereDraw {
    double radius;
    double x0;
    double y0;
    SplitMix64 stream;
};

inline SphereDraw draw_sphere_attempt(const DepositionOptions& o, std::uint64_t k) {
    SplitMix64 g(derive_seed(o.seed, k));
    const double r = o.radii.sample(g.uniform());
    if (o.box.cylinder) {
        // Uniform by area in the disc of radius Rc - r about the axis.
        const double rc = o.box.cyl_radius;
        const double rho = (rc - r) * std::sqrt(g.uniform());
        const double angle = 2.0 * std::numbers::pi * g.uniform();
        return {r, rc + rho * std::cos(angle), rc + rho * std::sin(angle), g};
    }
    if (o.box.periodic) {
        const double x0 = o.box.width * g.uniform();
        const double y0 = (o.box.depth > 0.0 ? o.box.depth : o.box.width) * g.uniform();
        return {r, x0, y0, g};
    }
    const double x0 = r + (o.box.width - 2.0 * r) * g.uniform();
    const double y0 = r + (o.box.depth - 2.0 * r) * g.uniform();
    return {r, x0, y0, g};
}

/// The first s in (0, s_end] where f(s) = K + A cos s + B sin s enters the
/// negative side (crosses zero decreasing), as t = tan(s/2) in [0, t_end];
/// +infinity when there is none. f is a gap-like quantity (length units);
/// `tol` is the touching tolerance: a dip that never goes below -tol is a
/// graze, not an entry, and a contact touching at s = 0 (f(0) <= tol) that
/// the motion enters (f decreasing by more than tol from there) is entered at
/// t = 0, so a touching contact is never skipped. Arcs are shorter than a
/// half turn (t_end finite).
/// arc_entry with R = sqrt(A^2 + B^2) given (a caller that has it already:
/// the same value, so the same result bit for bit).
inline double arc_entry_r(double K, double A, double B, double R, double t_end, double tol) noexcept {
    if (K - R >= -tol) return std::numeric_limits<double>::infinity();  // never below -tol
    const double c = K + A;                                                // f(0)
    if (c <= tol && B <= 0.0) return R + A > tol ? 0.0 : std::numeric_limits<double>::infinity();
    // h(t) = f(s) (1 + t^2) = a t^2 + 2 b t + c; the entering root has h' < 0:
    // t = (-b - sqrt(D)) / a = c / (sqrt(D) - b), whichever form does not cancel.
    const double a = K - A, b = B;
    const double disc = (R - K) * (R + K);
    if (!(disc >= 0.0)) return c <= tol ? 0.0 : std::numeric_limits<double>::infinity();
    const double sq = std::sqrt(disc);
    const double t = b > 0.0 ? -(b + sq) / a : c / (sq - b);
    if (!(t >= 0.0) || t > t_end) return std::numeric_limits<double>::infinity();
    return t;
}

inline double arc_entry(double K, double A, double B, double t_end, double tol) noexcept {
    return arc_entry_r(K, A, B, std::sqrt(A * A + B * B), t_end, tol);
}

class SphereEngine {
public:
    /// box: dimension 3, width (x), depth (y), height (z; +inf for an open
    /// top). options.neck: set overlap (contact radius sqrt(r^2 - neck^2));
    /// options.count (when set) bounds the grid's columns.
    SphereEngine(const Container& box, double rmax, const DepositionOptions& options);

    /// Where a sphere of radius r dropped at (x0, y0) from above everything
    /// comes to rest (periodic box: x0, y0 in [0, L) x [0, W), and so is the
    /// centre returned). Does not change the engine's state; `coins` gives
    /// the directions of roll-offs from exact balances. With `trace`, its
    /// path is appended there segment by segment (trace.hpp): each fall, and
    /// each roll as the arc it followed.
    SpherePlacement drop(double r, double x0, double y0, SplitMix64& coins,
                         std::vector<TraceSegment>* trace = nullptr) const;
    /// Where a sphere of radius r re-settles from the start (x0, y0, z0) (a
    /// tap, SPEC section 8): raised vertically until it overlaps no sphere by
    /// more than the tolerance, at rest there if its contacts hold it, else it
    /// falls and rolls on from there exactly as a dropped sphere does.
    SpherePlacement settle(double r, double x0, double y0, double z0, SplitMix64& coins) const;
    /// Prefetch hints for a drop to come at (x0, y0) (deposition.cpp calls
    /// stage 0 two drops ahead and stage 1 one drop ahead, so that the cache
    /// misses of its first scans overlap the drops before it). Reads only:
    /// no effect on any result.
    void prefetch(double r, double x0, double y0, int stage) const noexcept {
        const double w = contact_radius(r, neck_) + rmax_ + rmax_;
        grid_.prefetch_top(grid_.column_x(x0 - w), grid_.column_x(x0 + w), grid_.column_y(y0 - w),
                           grid_.column_y(y0 + w), stage, spheres_.origin(), sizeof(Sphere));
    }
    /// Adds a sphere at rest (after an accepted drop).
    void insert(double x, double y, double z, double r);
    void reserve(std::size_t n);
    /// Streaming (issue 15): forgets the particles with ids below k, which no
    /// later drop can reach, and the grid rows below `floor` (at or below
    /// every particle kept and every one placed later). Drops give the same
    /// results bit for bit: they never reach what was forgotten.
    void evict_before(std::size_t k, double floor) {
        spheres_.drop_before(k);
        grid_.evict_before(static_cast<std::int32_t>(k), floor);
    }
    std::size_t size() const noexcept { return spheres_.size(); }

    static constexpr double kEps = 1e-10;

private:
    static constexpr int kMaxContacts = 32;
    static constexpr int kMaxNear = 128;
    static constexpr std::uint32_t kMaxSegments = 100000;

    struct Sphere {
        double x, y, z, rho;  // rho: contact radius (the radius, for hard spheres)
    };
    /// Contacts of the moving sphere at one point: partner ids (spheres >= 0,
    /// walls as wall_partner) and unit normals (partner -> centre).
    struct Contacts {
        bool floor = false;
        Vec3 at{0.0, 0.0, 0.0};  // the centre they were found at
        int count = 0;
        std::int32_t ids[kMaxContacts + 1];
        Vec3 normals[kMaxContacts + 1];
        /// The index of partner id (its last, should a tiny periodic box list
        /// two images of it), or -1.
        int index_of(std::int32_t id) const noexcept {
            int at = -1;
            for (int k = 0; k < count; ++k)
                if (ids[k] == id) at = k;
            return at;
        }
    };
    /// The spheres a segment looked at that could touch its end point (engine.hpp).
    using Near = NearList<kMaxNear>;
    /// Candidates that passed a scan's first filter (the test that does not
    /// depend on the scan's progress), held until they are tested in order.
    static constexpr int kBatch = 64;
    /// Calls visit(id, sx, sy) for every sphere of one row of cells over
    /// [x0, x1] x [y0, y1], in the grid's order, with (sx, sy) the shift of
    /// the image it is seen through in a periodic box (zero otherwise): the
    /// scan both the fall and the rolls make. visit keeps at most one entry
    /// per call in a buffer of kBatch, which flush() empties: scan_row calls
    /// it after every kBatch visits at most, and at the row's end. A walled
    /// box takes the ids in chunks (SphereGrid::for_each_chunk), so that the
    /// filter is a flat loop. (Inlined, so that the scan's counters stay in
    /// registers.)
    template <bool Periodic, class Visit, class Flush>
    [[gnu::always_inline]] void scan_row(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1,
                                         std::int64_t row, Visit& visit, Flush& flush) const {
        if constexpr (Periodic) {
            int since = 0;
            grid_.for_each_wrapped(x0, x1, y0, y1, row, box_.width, box_.depth,
                                   [&](std::int32_t id, double sx, double sy) {
                                       visit(id, sx, sy);
                                       if (++since == kBatch) flush(), since = 0;
                                   });
            flush();
        } else {
            // Each chunk is flushed as it ends, the last one too.
            static_assert(SphereGrid::kChunk <= kBatch);
            grid_.for_each_chunk(x0, x1, y0, y1, row, spheres_.origin(), [&](const std::int32_t* ids, int n) {
                for (int k = 0; k < n; ++k) visit(ids[k], 0.0, 0.0);
                flush();
            });
        }
    }
    struct Motion {
        enum Kind { Fall, Meridian, Circle, Rest, Locked } kind = Fall;
        std::int32_t a = -1;  // the support (sphere)
        std::int32_t b = -1;  // the second support (sphere or wall partner), Circle
        Vec3 dir{0.0, 0.0, -1.0};  // Meridian: horizontal direction; Circle: initial direction
        std::int32_t hold = -2;    // Circle: a support whose release is not an event (fallback)
    };
    /// One rolling segment: c(t) = C + rad (cos s e1 + sin s e2), t = tan(s/2) in [0, t_end].
    struct Arc {
        Vec3 C, e1, e2;
        double rad;
        double t_end;
        Vec3 at(double t) const noexcept {
            const double q = 1.0 / (1.0 + t * t);
            const double cs = (1.0 - t * t) * q, sn = 2.0 * t * q;
            return {C.x + rad * (cs * e1.x + sn * e2.x), C.y + rad * (cs * e1.y + sn * e2.y),
                    C.z + rad * (cs * e1.z + sn * e2.z)};
        }
    };
    struct ArcEnd {
        enum Kind { Release, Sphere, Wall, Floor } kind = Release;
        std::int32_t id = -1;
        double t = 0.0;
        bool touching = false;  // the event's partner touched at the start (t = 0: immediate entry)
    };
    struct FallHit {
        std::int32_t id;  // -1: floor
        double z;
    };

    // The drop, compiled once without tracing (the deposition's hot loop) and
    // once with it, each for walled and for periodic sides.
    // z0: the start height (+inf: a drop from above everything).
    template <bool Periodic, bool Trace>
    SpherePlacement drop_in(double r, double x0, double y0, SplitMix64& coins, std::vector<TraceSegment>* trace,
                            double z0 = std::numeric_limits<double>::infinity()) const;
    /// The lowest height >= z at which a sphere of contact radius rho centred
    /// over (x, y) overlaps no sphere by more than the tolerance.
    template <bool Periodic>
    double raise_until_free(double x, double y, double z, double rho) const;
    template <bool Periodic>
    FallHit fall(Vec3 p, double r, double rho, Near& near) const;
    template <bool Periodic>
    bool make_arc(const Motion& m, Vec3 p, double r, double rho, Arc& arc) const;
    template <bool Periodic>
    ArcEnd roll(const Arc& arc, const Motion& m, double r, double rho, Near& near) const;
    /// The roll on sphere m.a against the cylinder wall from p (false: no
    /// such curve, the sphere is locked), and its first event.
    bool make_wall_curve(const Motion& m, Vec3 p, double r, double rho, WallCurve& k) const;
    ArcEnd roll_wall_curve(const WallCurve& k, const Motion& m, double r, double rho, Near& near) const;
    /// The first entry of the arc into the cylinder wall (the quartic), or +inf.
    double arc_meets_cylinder(const Arc& arc, double r, double t_end, bool& touching) const;
    template <bool Periodic>
    void contacts_at(Vec3 p, double r, double rho, const Near& near, Contacts& cs) const;
    /// Periodic: the image of coordinate q (axis 0: x, 1: y) nearest to p,
    /// q + k * period with the same k * period as the grid's image shifts.
    double image_near(double q, double p, int axis) const noexcept {
        const double period = axis == 0 ? box_.width : box_.depth;
        return q + period * std::round((p - q) / period);
    }
    /// Periodic: v wrapped into [0, period).
    static double wrap_into(double v, double period) noexcept {
        const double w = v - period * std::floor(v / period);
        return w >= 0.0 && w < period ? w : 0.0;  // -tiny + period rounds to period
    }
    Motion decide(const Contacts& cs, SplitMix64& coins, std::uint32_t& balances) const;
    /// Cylinder: balanced on one sphere against the wall at a valley of their curve.
    bool valley_rest(const Contacts& cs) const noexcept;
    /// The motion from a balance (gravity projection g balanced): rest, or a
    /// roll-off along a free direction drawn from coins.
    Motion balance(const Contacts& cs, const GravityProjection& g, SplitMix64& coins, std::uint32_t& balances) const;
    Motion roll_off(const Contacts& cs, Vec3 w) const;
    /// The balance on the contacts a, b, c (ids) when the three hold the
    /// sphere in exact arithmetic (all forces positive), as a projection of
    /// size 3; false otherwise.
    static bool balance_on(const Contacts& cs, std::int32_t a, std::int32_t b, std::int32_t c,
                           GravityProjection& g) noexcept;
    /// A roll-off on the circle of m.a and m.b along m.dir: whether a third
    /// contact, which the roll-off leaves at first order, holds the sphere
    /// with the two in exact arithmetic (all three forces positive).
    /// (Returns that contact's partner id, or kNoPartner.)
    static std::int32_t held_against(const Contacts& cs, const Motion& m) noexcept;
    static constexpr std::int32_t kNoPartner = std::numeric_limits<std::int32_t>::min();
    /// The gap-like function f(s) = K + A cos s + B sin s of partner id
    /// (sphere: (|c(s) - q|^2 - D^2) / 2D, its image nearest near_to in a
    /// periodic box; side wall: the distance to its plane) along the arc.
    template <bool Periodic>
    void gap_along(const Arc& arc, std::int32_t id, Vec3 near_to, double r, double rho, double& K, double& A,
                   double& B) const;
    /// Plane of a side wall for a sphere of radius r: axis and coordinate.
    void wall_plane(std::int32_t partner, double r, int& axis, double& at) const noexcept;
    bool rows_below_cannot_matter(double best_z, std::int64_t row, double reach) const noexcept {
        return best_z >= static_cast<double>(row + 1) * grid_.cell_z() + reach + tol_;
    }

    Container box_;
    double rmax_;
    double tol_;  // absolute geometric tolerance: kEps * Rmax, raised in tall columns (coordinate_rounding.hpp)
    double seam_;  // periodic: widening of a scan's unwrapped range (tol plus rounding of u / cell width)
    double neck_;
    // Rolling friction: cos of the rolling angle; above 1 (none) no cone test reaches it.
    double cos_rolling_;
    // Cylinder (box_.cylinder): the axis (cax_, cay_) and radius Rc.
    bool cyl_ = false;
    double cax_ = 0.0, cay_ = 0.0, crad_ = 0.0;
    SphereGrid grid_;
    SlidingVector<Sphere> spheres_;
};

/// A whole deposition of spheres by the driver (Deposition, SPEC sections 1,
/// 6 and 7; its checks throw InputError) as flat arrays with its counters: a
/// helper for tests and benchmarks.
struct SpherePour {
    std::vector<double> x, y, z, r;
    std::uint64_t attempts = 0, discards = 0, locked = 0, balances = 0, events = 0;
};
SpherePour pour_spheres(const DepositionOptions& options);

}  // namespace pourpack::detail
