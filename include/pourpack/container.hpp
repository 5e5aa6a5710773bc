// The container: a box with its origin at the bottom-left (front) corner,
// [0, width] x [0, height] in 2D and [0, width] x [0, depth] x [0, height] in
// 3D, gravity along the last axis; its walls are the objects of wall.hpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "pourpack/wall.hpp"

namespace pourpack {

/// The box. An open top is height = +infinity (a run with a particle count
/// and no height).
struct Container {
    double width = 512.0;
    double height = 512.0;
    double depth = 0.0;  ///< 3D only: the extent along y
    int dimension = 2;   ///< 2 (discs) or 3 (spheres)
    /// Periodic side boundaries (SPEC section 7): x (and y in 3D) wrap around,
    /// distances use the minimum image, centres lie in [0, L) (x [0, W)); the
    /// side walls keep their nodes but touch nothing.
    bool periodic = false;

    bool has_lid() const noexcept { return height < std::numeric_limits<double>::infinity(); }

    /// The walls in node order (4 in 2D, 6 in 3D).
    std::span<const Wall> walls() const noexcept { return walls_of(dimension); }
    int wall_count() const noexcept { return pourpack::wall_count(dimension); }
    /// Node offset of wall w past the particles (wall.hpp).
    int offset(Wall w) const noexcept { return wall_offset(w, dimension); }

    /// The box's extent along an axis (0: width; the last: height; 1 in 3D:
    /// depth).
    double extent(int axis) const noexcept {
        if (axis == dimension - 1) return height;
        return axis == 0 ? width : depth;
    }

    /// Gap between a particle (centre c[0..dimension), radius r) and wall w:
    /// the wall's distance to the centre minus r. Negative means the particle
    /// crosses it. An open top is infinitely far away.
    double gap(Wall w, const double* c, double r) const noexcept {
        const int axis = wall_axis(w, dimension);
        if (periodic && axis < dimension - 1) return std::numeric_limits<double>::infinity();
        if (!wall_at_upper_end(w)) return c[axis] - r;
        if (w == Wall::Lid && !has_lid()) return std::numeric_limits<double>::infinity();
        return extent(axis) - c[axis] - r;
    }
    /// Whether axis wraps around (a side axis of a periodic box).
    bool wraps(int axis) const noexcept { return periodic && axis < dimension - 1; }
    /// Displacement d along axis, as its minimum image when the axis wraps.
    double min_image(int axis, double d) const noexcept {
        if (!wraps(axis)) return d;
        const double L = extent(axis);
        return d - L * std::round(d / L);
    }
    /// The 2D form: a disc at (x, y).
    double gap(Wall w, double x, double y, double r) const noexcept {
        const double c[2] = {x, y};
        return gap(w, c, r);
    }
};

}  // namespace pourpack
