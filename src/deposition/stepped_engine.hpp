// The paper's stepped deposition (SPEC section 1, steps 2-4), kept as a
// deliberately simple reference for the exact event-driven engine: the disc
// falls by steps of dy, rolls around its pivot by angle steps of dy / D, and
// every contact found by stepping is backed off to exact contact by bisection.
// It shares nothing with the exact engine except the engine contract
// (engine.hpp) and the stability rule (geometry/support.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "deposition/engine.hpp"

namespace pourpack::detail {

class SteppedEngine {
public:
    /// Guards against endless loops: a drop that needs more fall/roll
    /// segments, or more steps, than this comes back with locked = true.
    static constexpr std::uint32_t kMaxSegments = 100000;
    static constexpr std::uint64_t kMaxSteps = 200'000'000;

    /// `rmax` bounds every radius that will be dropped or inserted. The step
    /// is options.dy, or 0.01 * options.radii.rmin() when that is 0.
    SteppedEngine(const Container& box, double rmax, const DepositionOptions& options);

    /// Where a disc of radius r that starts falling at abscissa x0 comes to
    /// rest. Does not change the engine; `coins` breaks ties (a disc exactly
    /// on top of its pivot).
    Placement drop(double r, double x0, SplitMix64& coins) const;

    /// Adds a disc (normally one that drop() placed).
    void insert(double x, double y, double r);
    void reserve(std::size_t n);

    std::size_t size() const noexcept { return x_.size(); }
    /// The step dy in use.
    double step() const noexcept { return dy_; }
    /// Distance within which two bodies count as touching (1e-9 * rmax).
    double contact_tolerance() const noexcept { return contact_tol_; }

private:
    struct Walk;  // the state of one drop (stepped_engine.cpp)

    int bin_of(double x) const noexcept;

    Container box_;
    double rmax_;
    double dy_;
    double contact_tol_;  ///< contacts for the stability rule: gap <= this
    double overlap_tol_;  ///< an obstacle blocks a step when it overlaps by more than this
    int nbins_ = 1;
    double bin_width_ = 1.0;
    std::vector<std::vector<int>> bins_;  ///< x-bins of width >= 2 rmax, discs in placement order
    std::vector<double> x_, y_, r_;
};

}  // namespace pourpack::detail
