// The exact, event-driven deposition engine (SPEC section 1). A dropped disc
// alternates between two kinds of segment, each solved in closed form:
//   fall  - vertical, to the highest contact height among the discs within
//           reach of its abscissa, or the floor;
//   roll  - around a pivot disc on the circle of radius r + r_pivot, to the
//           first event along the arc: touching another disc (circle-circle
//           intersection), a side wall, the floor, or reaching the pivot's
//           height, where it detaches and falls again.
// In a periodic box (SPEC section 7) x wraps with period L and there are no
// side walls: a segment works in the unwrapped frame of the moving disc
// (placed discs seen through the image shift of the grid column they are
// found in, contacts through the minimum image), and the centre is wrapped
// back into [0, L) after every roll.
// After each contact the stability rule (geometry/support.hpp) decides whether
// the disc rests or rolls on around the disc it just met.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "deposition/engine.hpp"
#include "deposition/growing_grid.hpp"
#include "geometry/support.hpp"
#include "geometry/vec2.hpp"
#include "memory/huge_pages.hpp"
#include "memory/sliding_vector.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::detail {

class ExactEngine {
public:
    ExactEngine(const Container& box, double rmax, const DepositionOptions& options);

    /// Where a disc of radius r dropped at x0 comes to rest; with `trace`,
    /// its path is appended there segment by segment.
    /// In a periodic box x0 may be any abscissa (it is wrapped) and the
    /// returned x is in [0, L).
    Placement drop(double r, double x0, SplitMix64& coins, std::vector<TraceSegment>* trace = nullptr) const {
        if (box_.periodic)
            return trace ? drop_impl<true, true>(r, x0, coins, trace) : drop_impl<false, true>(r, x0, coins, nullptr);
        return trace ? drop_impl<true, false>(r, x0, coins, trace) : drop_impl<false, false>(r, x0, coins, nullptr);
    }
    /// Where a disc of radius r re-settles from the start (x0, y0) (a tap,
    /// SPEC section 8): raised vertically until it overlaps no disc by more
    /// than the tolerance, at rest there if its contacts hold it, else it
    /// falls and rolls on from there exactly as a dropped disc does.
    Placement settle(double r, double x0, double y0, SplitMix64& coins) const;
    void insert(double x, double y, double r);
    void reserve(std::size_t n);
    /// Streaming (issue 15): forgets the particles with ids below k, which no
    /// later drop can reach, and the grid rows below `floor` (at or below
    /// every particle kept and every one placed later). Drops give the same
    /// results bit for bit: they never reach what was forgotten.
    void evict_before(std::size_t k, double floor) {
        discs_.drop_before(k);
        grid_.evict_before(static_cast<std::int32_t>(k), floor);
    }

private:
    static constexpr int kMaxContacts = 24;
    static constexpr int kMaxNear = 96;  // candidates remembered from a segment
    static constexpr std::uint32_t kMaxSegments = 100000;

    /// Contact partners are disc ids >= 0 or walls in the one encoding of
    /// wall.hpp (wall_partner); a rolling disc meets only the side walls.
    static constexpr std::int32_t kLeftWall = wall_partner(Wall::Left);
    static constexpr std::int32_t kRightWall = wall_partner(Wall::Right);

    /// The contacts of a disc at one point: partner ids and contact normals
    /// (from the partner towards the disc centre), as two arrays so that the
    /// stability rule reads the normals in place. One spare slot: contacts_at
    /// writes a candidate before deciding whether it counts.
    struct ContactSet {
        bool floor = false;
        int count = 0;
        std::int32_t ids[kMaxContacts + 1];
        Normal normals[kMaxContacts + 1];
        Vec2 normal(int k) const noexcept { return {normals[k].x, normals[k].y}; }
        void add(std::int32_t id, Vec2 n) noexcept {
            ids[count] = id;
            normals[count] = {n.x, n.y};
            ++count;
        }
    };
    /// The discs a segment looked at that could touch its end point (engine.hpp).
    using Near = NearList<kMaxNear>;
    struct FallHit {
        std::int32_t id;  // -1 = floor
        double y;
    };
    struct RollEnd {
        enum Kind { Disc, Wall, Floor, Detach } kind;
        std::int32_t id;
        Vec2 at;
    };
    struct Motion {
        enum Kind { None, Fall, Roll } kind = None;
        std::int32_t pivot = -1;
        int dir = 0;  // +1 clockwise (towards +x), -1 anticlockwise
    };

    // The drop, compiled once without tracing (the deposition's hot loop) and
    // once with it, each for walled and for periodic sides.
    template <bool Trace, bool Periodic>
    // y0: the start height (+inf: a drop from above everything).
    [[gnu::flatten]] Placement drop_impl(double r, double x0, SplitMix64& coins, std::vector<TraceSegment>* trace,
                                         double y0 = std::numeric_limits<double>::infinity()) const;
    /// The lowest height >= y at which a disc of contact radius rho centred
    /// at abscissa x overlaps no disc by more than the tolerance.
    template <bool Periodic>
    double raise_until_free(double x, double y, double rho) const;
    /// The stopping rule of the top-down row scans: a disc in row `row` has
    /// its centre below (row+1)*cell, so none there or below can reach above
    /// (row+1)*cell + reach once the best event is that high.
    bool rows_below_cannot_matter(double best_y, std::int64_t row, double cell, double reach) const noexcept {
        return best_y >= static_cast<double>(row + 1) * cell + reach + tol_;
    }
    // r: the moving disc's radius (walls, floor); rho: its contact radius.
    // Periodic: x wraps; `near` may then hold a disc twice (two images seen
    // by one roll in a narrow box), which contacts_at counts once.
    template <bool Periodic>
    FallHit fall(double x, double from_y, double r, double rho, Near& near) const;
    template <bool Periodic>
    RollEnd roll(Vec2 p0, double r, double rho, std::int32_t pivot, int dir, Near& near) const;
    template <bool Periodic>
    ContactSet contacts_at(Vec2 p, double r, double rho, const Near& near) const;
    /// Centre of disc id; in a periodic box its image nearest abscissa x.
    template <bool Periodic>
    Vec2 centre_near(std::int32_t id, double x) const noexcept {
        const Disc& d = discs_.origin()[id];
        if constexpr (Periodic) return {x + box_.min_image(0, d.x - x), d.y};
        return {d.x, d.y};
    }
    /// x wrapped into [0, L).
    double wrap_x(double x) const noexcept {
        const double L = box_.width;
        double w = x - L * std::floor(x / L);
        // Rounding: x / L just below an integer can round up to it (w < 0),
        // and w + L for a tiny negative w can round to L.
        if (w < 0.0) w += L;
        return w < L ? w : 0.0;
    }
    bool supported(const ContactSet& cs) const;
    Motion choose_motion(Vec2 p, const ContactSet& cs, std::int32_t preferred, SplitMix64& coins) const;

    Container box_;
    double rmax_;
    double tol_;  // absolute geometric tolerance: 1e-10 * Rmax, raised in tall columns (coordinate_rounding.hpp)
    double neck_;
    // Rolling friction: cos of the rolling angle; above 1 (none) no normal reaches it.
    double cos_rolling_;
    GrowingGrid grid_;
    // The engine's own copy of the placed discs, one record each so that a
    // candidate's x, y, r come in one memory access (the packing keeps the
    // public structure of arrays).
    struct Disc {
        double x, y, rho;  // rho: contact radius (the radius, for hard discs)
    };
    SlidingVector<Disc> discs_;
};

}  // namespace pourpack::detail
