// A provably conservative floor for sequential deposition: a height F below
// which no centre of a particle placed (or passing by) later can ever be,
// found by flood-filling the free space on a voxel grid from the top.
//
// The claim. rho_min > 0: the smallest contact radius of a moving particle;
// tiny = 1e-10 Rmax: the overlap the deposition tolerates; margin = 1e-6
// rho_min >= tiny (so Rmax <= 1e4 rho_min). A moving centre keeps distance
// >= rho_i + rho_min - tiny from every given centre i and >= rho_min - tiny
// from a side wall, so it never enters the obstacles: the closed balls of
// radius R'_i = rho_i + rho_min - margin about the centres and, on walled
// base axes, the closed slabs within rho_min - margin of a wall. Then every
// centre that came from above stays at heights >= F.
//
// Proof. Voxels are closed boxes tiling the base exactly (a periodic axis:
// n per period; a walled one: [0, extent], where centres stay), in rows
// [k hz, (k+1) hz]. A voxel is blocked only if it lies in an obstacle (its
// farthest corner within R'_i of centre i, or the voxel within a slab), so
// every voxel holding a point of a path is free. Two closed voxels
// meet iff they are 8- (2D) / 26- (3D) neighbours (wrapping). The top row
// lies above every ball, as would the rows above it: their free voxels are
// one connected set, which seeds the fill. Let A be the free voxels connected
// to it, B the other free voxels of the band: closed, disjoint sets. By
// induction no path goes below F_prev = row0 hz (it held for fewer particles;
// added particles only shrink the free space, a ball left out or skipped
// only enlarges it). So a path, connected, lies in A u B and starts in A: it
// stays in A, at heights >= the bottom of A's lowest row, returned as
// F >= F_prev (the fill stops once it reaches row0). Below a reached voxel of
// that row lies a blocked one, so the bound has room ~margin, far more than
// the rounding of row * hz.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pourpack/container.hpp"

namespace pourpack::detail {

/// One object per thread; update() reuses its memory (the band's voxels, a
/// byte each, and the fill's stack) once grown.
class ReachableFloor {
public:
    /// box: dimension 2 or 3, up axis = dimension - 1 (a 3D depth of 0 is
    /// the width); rho_min > 0: the smallest contact radius of a moving
    /// particle; voxel: the vertical voxel side, the base sides are
    /// extent / ceil(extent / voxel).
    ReachableFloor(const Container& box, double rho_min, double voxel);

    /// Voxels a layer can hold at most (a box whose base needs more, 1e12
    /// wide, say, is refused: std::invalid_argument), and whether `box`'s
    /// base fits at that voxel side.
    static constexpr double kMaxLayerVoxels = 1 << 24;
    static bool fits(const Container& box, double voxel) noexcept;

    /// n particles that can still matter (any superset of those whose
    /// inflated ball reaches above floor()): centres c0 (x), c1 (2D: height;
    /// 3D: depth), c2 (3D: height; nullptr in 2D), contact radii rho.
    /// Returns the new floor F >= floor() (claim above).
    double update(std::size_t n, const double* c0, const double* c1, const double* c2, const double* rho);

    double floor() const noexcept { return floor_; }

private:
    enum : std::uint8_t { kFree, kBlocked, kReached };  // a voxel's state
    struct Run {
        int k, b, lo, hi;  // layer (from row0_), line (axis 1), voxels [lo, hi] unwrapped along axis 0
    };
    void mark(double x, double y, double z, double R);
    void mark_line(std::uint8_t* line, long lo, long hi);
    void fill();
    void push_runs(int k, int b, long lo, long hi);

    bool wrap0_, wrap1_;
    int dim_;
    int n0_, n1_;        // base voxels along axes 0 and 1 (n1_ = 1 in 2D)
    int free0_[2], free1_[2];  // the voxels out of the wall slabs along axes 0 and 1, inclusive
    double h0_, h1_, hz_, inv_h0_, inv_h1_;
    double rho_min_, margin_;
    long row0_ = 0;      // the row of floor_: floor_ = row0_ * hz_
    int layers_ = 0;     // layers in the current band
    int lowest_ = 0;     // the lowest layer reached so far in fill()
    double floor_ = 0.0;
    std::vector<std::uint8_t> grid_;  // layers_ x n1_ x n0_ voxel states
    std::vector<Run> stack_;
};

}  // namespace pourpack::detail
