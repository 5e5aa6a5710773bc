// A packing: the container and the particles (discs in 2D, spheres in 3D) in
// placement order, stored as a structure of arrays (x, y, z, r) so that
// millions of particles stay compact and scans stay cache-friendly. Gravity
// is along the last axis: y in 2D (z stays empty), z in 3D (y is the depth).
#pragma once

#include <cstddef>
#include <numbers>
#include <vector>

#include "pourpack/container.hpp"

namespace pourpack {

/// What one particle of radius r adds to the packing fraction's sum: r^2 in
/// 2D, r^3 in 3D (summed in id order).
inline double fraction_term(double r, int dimension) noexcept { return dimension == 3 ? r * r * r : r * r; }

/// The packing fraction from that sum: pi * sum / (L * H) in 2D, (4/3) pi *
/// sum / (L * W * H) in 3D ((4/3) sum / (Rc^2 H) in a cylinder), H the lid's height or, open, `top`. The one
/// expression of Packing::packing_fraction and StreamedFigures
/// (packing_figures.hpp), so that the two agree bit for bit.
inline double packing_fraction_of(const Container& box, double sum, double top) noexcept {
    const double h = box.has_lid() ? box.height : top;
    if (h <= 0.0 || box.width <= 0.0) return 0.0;
    if (box.dimension == 3) {
        if (box.depth <= 0.0) return 0.0;
        // A cylinder: its own volume, pi Rc^2 H (not its bounding box's).
        if (box.cylinder) return 4.0 / 3.0 * sum / (box.cyl_radius * box.cyl_radius * h);
        return 4.0 / 3.0 * std::numbers::pi * sum / (box.width * box.depth * h);
    }
    return std::numbers::pi * sum / (box.width * h);
}

struct Packing {
    Container box;
    std::vector<double> x;  ///< centre abscissae
    std::vector<double> y;  ///< centre ordinates (2D: height; 3D: depth)
    std::vector<double> z;  ///< 3D only: centre heights
    std::vector<double> r;  ///< radii

    std::size_t size() const noexcept { return r.size(); }
    int dimension() const noexcept { return box.dimension; }

    /// The centre coordinates along axis 0 (x), 1 (y) or 2 (z, 3D).
    const std::vector<double>& coord(int axis) const noexcept { return axis == 0 ? x : axis == 1 ? y : z; }
    /// The centre heights (the axis of gravity): y in 2D, z in 3D.
    const std::vector<double>& height() const noexcept { return coord(box.dimension - 1); }
    /// Centre i as dimension() coordinates in c[0..dimension).
    void centre(std::size_t i, double* c) const noexcept {
        c[0] = x[i];
        c[1] = y[i];
        if (box.dimension == 3) c[2] = z[i];
    }

    /// Room for n particles (large arrays are asked to be on huge pages).
    void reserve(std::size_t n);

    void push_back(double xi, double yi, double ri) {
        x.push_back(xi);
        y.push_back(yi);
        r.push_back(ri);
    }
    void push_back(double xi, double yi, double zi, double ri) {
        x.push_back(xi);
        y.push_back(yi);
        z.push_back(zi);
        r.push_back(ri);
    }

    /// Largest and smallest radius (0 for an empty packing).
    double max_radius() const noexcept;
    double min_radius() const noexcept;

    /// Highest point of any particle (height + r); 0 for an empty packing.
    double top() const noexcept;

    /// The paper's packing fraction: pi * sum(r^2) / (L * H) in 2D,
    /// (4/3) pi * sum(r^3) / (L * W * H) in 3D. For an open box H is the
    /// height of the highest particle top.
    double packing_fraction() const noexcept;
};

}  // namespace pourpack
