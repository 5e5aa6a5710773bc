// A packing: the container and the discs in placement order, stored as a
// structure of arrays (x, y, r) so that millions of discs stay compact and
// scans stay cache-friendly.
#pragma once

#include <cstddef>
#include <vector>

#include "pourpack/container.hpp"

namespace pourpack {

struct Packing {
    Container box;
    std::vector<double> x;  ///< centre abscissae
    std::vector<double> y;  ///< centre ordinates
    std::vector<double> r;  ///< radii

    std::size_t size() const noexcept { return r.size(); }

    /// Room for n discs (large arrays are asked to be on huge pages).
    void reserve(std::size_t n);

    void push_back(double xi, double yi, double ri) {
        x.push_back(xi);
        y.push_back(yi);
        r.push_back(ri);
    }

    /// Largest and smallest radius (0 for an empty packing).
    double max_radius() const noexcept;
    double min_radius() const noexcept;

    /// Highest point of any disc (y + r); 0 for an empty packing.
    double top() const noexcept;

    /// The paper's packing fraction: pi * sum(r^2) / (L * H). For an open box
    /// H is the height of the highest disc top.
    double packing_fraction() const noexcept;
};

}  // namespace pourpack
