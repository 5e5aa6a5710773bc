// The paper's stepped fall generalised to spheres (SPEC section 6,
// `--method step` in 3D): a deliberately simple reference for the exact
// sphere engine (sphere_engine.hpp), written independently of it. The
// sphere moves in steps of length ds along gravity (0, 0, -1) projected onto
// the cone {v : v . n_i >= 0} of the contacts it touches (earlier spheres,
// the side walls x = 0, x = L, y = 0, y = W, the floor); after each step the
// centre is projected back onto the constraint surfaces it presses on; a
// step that runs into a body it did not touch is backed off to exact contact
// by bisection. It rests on the floor, or when projected gravity vanishes and
// no horizontal direction is left free by its contacts (held by >= 3).
//
// It shares with the exact engine only the engine contract (drop / insert),
// SpherePlacement and draw_sphere_attempt, so that attempt k drops the same
// sphere from the same point with either method.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "deposition/engine.hpp"
#include "deposition/sphere_engine.hpp"

namespace pourpack::detail {

/// Projection of gravity g = (0, 0, -1) onto the polyhedral cone
/// {v : v . n_i >= 0 for all i}: v = g + sum lambda_i n_i with lambda_i >= 0,
/// v . n_i >= 0, lambda_i (v . n_i) = 0 (a small NNLS problem). Solved by
/// trying active sets of 0, 1, 2, 3 normals, smallest first; in 3D three
/// suffice (Caratheodory).
struct StepConeProjection {
    std::array<double, 3> v{0.0, 0.0, -1.0};
    int size = 0;                    ///< active normals (lambda > 0), at most 3
    std::array<int, 3> active{-1, -1, -1};  ///< their indices into the input
    std::array<double, 3> lambda{};  ///< their multipliers (contact forces)
    bool solved = true;              ///< false: no active set passed (rounding); v is then 0
};

/// `normals` need not be unit vectors, but the tolerances (1e-12 on the
/// multipliers and on v . n_i) assume they nearly are.
StepConeProjection step_cone_projection(const std::array<double, 3>* normals, int count);

class SphereSteppedEngine {
public:
    /// Guards against endless loops: a drop that needs more steps, or more
    /// roll-offs from exact balances, than this comes back with locked = true.
    static constexpr std::uint64_t kMaxSteps = 20'000'000;
    static constexpr std::uint32_t kMaxBalances = 1000;

    /// box: dimension 3, width (x), depth (y), height (z; the lid is not an
    /// obstacle: the driver discards spheres poking above it). `rmax` bounds
    /// every radius dropped or inserted. The step is options.dy, or
    /// 0.01 * options.radii.rmin() when that is 0. Periodic boxes and set
    /// overlap (options.neck) are not supported (std::invalid_argument).
    SphereSteppedEngine(const Container& box, double rmax, const DepositionOptions& options);

    /// Where a sphere of radius r dropped at (x0, y0) from above everything
    /// comes to rest. Does not change the engine. `coins` gives the direction
    /// of a roll-off from an exact balance (one uniform draw each).
    /// `events` counts changes of the active contact set; `balances` the
    /// roll-offs; `locked` a drop cut short by kMaxSteps / kMaxBalances or a
    /// step that could not move.
    SpherePlacement drop(double r, double x0, double y0, SplitMix64& coins) const;

    /// Adds a sphere (normally one that drop() placed).
    void insert(double x, double y, double z, double r);
    void reserve(std::size_t n);

    std::size_t size() const noexcept { return x_.size(); }
    /// The step ds in use.
    double step() const noexcept { return ds_; }
    /// Distance within which two bodies count as touching (1e-9 * rmax).
    double contact_tolerance() const noexcept { return contact_tol_; }

private:
    struct Walk;  // the state of one drop (sphere_stepped_engine.cpp)

    int cell_x(double x) const noexcept;
    int cell_y(double y) const noexcept;

    Container box_;
    double rmax_;
    double ds_;
    double contact_tol_;  ///< touching: gap <= this
    double overlap_tol_;  ///< a body blocks a step when it overlaps by more than this
    int nx_ = 1, ny_ = 1;
    double cell_w_ = 1.0, cell_d_ = 1.0;
    std::vector<std::vector<int>> cells_;  ///< columns over (x, y), side >= 2 rmax
    std::vector<double> x_, y_, z_, r_;
};

}  // namespace pourpack::detail
