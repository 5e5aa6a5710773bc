// Private interface shared by the two deposition engines and their driver.
#pragma once

#include <cstdint>

#include "pourpack/container.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/random.hpp"

namespace pourpack::detail {

/// Where a dropped disc came to rest.
struct Placement {
    double x;
    double y;
    bool locked = false;       ///< rest only because no roll was free (degenerate)
    std::uint32_t events = 0;  ///< fall/roll segments it took
    bool raised = false;       ///< settle: the start overlapped a disc and was raised until free
};

/// The random draws of attempt k: radius, then start abscissa x0 uniform on
/// [R, L - R] ([0, L) in a periodic box); tie-breaking coins come from the same stream afterwards. Both
/// engines use this, so attempt k gets the same disc whichever method runs.
struct AttemptDraw {
    double radius;
    double x0;
    SplitMix64 stream;
};

/// The radius attempt k draws (the first draw of its stream, as in
/// draw_attempt): what validate recomputes to check the radii exactly.
inline double attempt_radius(const RadiusDistribution& radii, std::uint64_t seed, std::uint64_t k) {
    SplitMix64 g(derive_seed(seed, k));
    return radii.sample(g.uniform());
}

inline AttemptDraw draw_attempt(const DepositionOptions& o, std::uint64_t k) {
    SplitMix64 g(derive_seed(o.seed, k));
    const double r = o.radii.sample(g.uniform());
    // A periodic box has no walls to keep clear of: x0 uniform on [0, L)
    // (SPEC section 7; the engine wraps the rare L * u rounded up to L).
    if (o.box.periodic) {
        const double x0 = o.box.width * g.uniform();
        return {r, x0, g};
    }
    const double span = o.box.width - 2.0 * r;
    const double x0 = r + span * g.uniform();
    return {r, x0, g};
}

/// The particles a segment of a drop looked at that could touch its end
/// point: every particle touching the end point is among them, so the contact
/// set there needs no second grid search. Overflow (more than N) falls back
/// to the grid. Used by both exact engines.
template <int N>
struct NearList {
    int count = 0;
    bool overflow = false;
    std::int32_t ids[N];
    void add(std::int32_t id) noexcept {
        if (count < N) ids[count++] = id;
        else overflow = true;
    }
};

/// Shared by the two stepped engines (the references of the exact ones):
/// the halvings of a bisection to exact contact, and the floor as a
/// contact's partner (wall.hpp).
inline constexpr int kContactBisections = 60;
inline constexpr std::int32_t kFloorPartner = wall_partner(Wall::Floor);

/// Engines implement:
///   Engine(const Container& box, double rmax, const DepositionOptions&);
///   Placement drop(double r, double x0, SplitMix64& coins);
///   void insert(double x, double y, double r);   // after an accepted drop
/// `drop` must not change the engine's state.

}  // namespace pourpack::detail
