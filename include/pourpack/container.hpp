// The container: a box with its origin at the bottom-left (front) corner,
// [0, width] x [0, height] in 2D and [0, width] x [0, depth] x [0, height] in
// 3D, gravity along the last axis; its walls are the objects of wall.hpp.
// In 3D it may instead be a vertical cylinder of radius Rc (issue 16): its
// axis through (Rc, Rc), its bounding box 2Rc x 2Rc x height; the curved wall
// is wall node n+2 (Wall::Left), and the nodes n+3..n+5 touch nothing.
#pragma once

#include <array>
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
    /// 3D: a vertical cylinder of radius cyl_radius instead of the box's four
    /// side walls (width = depth = 2 cyl_radius: the bounding box).
    bool cylinder = false;
    double cyl_radius = 0.0;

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
        if (cylinder && axis < dimension - 1) {
            if (w != Wall::Left) return std::numeric_limits<double>::infinity();
            return cyl_radius - r - std::hypot(c[0] - cyl_radius, c[1] - cyl_radius);
        }
        if (!wall_at_upper_end(w)) return c[axis] - r;
        if (w == Wall::Lid && !has_lid()) return std::numeric_limits<double>::infinity();
        return extent(axis) - c[axis] - r;
    }
    /// Whether wall w can touch a particle at all (not a side of a periodic
    /// box, nor one of the three unused side nodes of a cylinder).
    bool has_wall(Wall w) const noexcept {
        const int axis = wall_axis(w, dimension);
        if (axis == dimension - 1) return true;
        if (periodic) return false;
        return !cylinder || w == Wall::Left;
    }
    /// The wall's unit normal into the container where a particle centred at
    /// c touches it: the box's fixed normals (wall.hpp), and for the cylinder
    /// the horizontal direction from the centre towards the axis.
    std::array<double, 3> wall_normal(Wall w, const double* c) const noexcept {
        if (cylinder && w == Wall::Left) {
            const double dx = cyl_radius - c[0], dy = cyl_radius - c[1];
            const double d = std::hypot(dx, dy);
            if (!(d > 0.0)) return {1.0, 0.0, 0.0};  // on the axis: touches only a tiny cylinder
            return {dx / d, dy / d, 0.0};
        }
        return inward_normal(w, dimension);
    }
    /// The wall's name in this container ("cylinder" for the curved wall).
    const char* name_of(Wall w) const noexcept { return cylinder && w == Wall::Left ? "cylinder" : wall_name(w); }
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
