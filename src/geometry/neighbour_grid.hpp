// A static cell grid in compressed form, in 2D or 3D: the particles sorted
// by cell (a counting sort: O(n + cells), flat arrays), each particle's
// candidates found in its own cell and the cells adjacent to it, wrapping
// around a periodic axis. The one grid of ContactGraph::build and of g(r)
// (RadialDistribution::compute); the deposition engines keep their growing
// grids, and validate keeps a search of its own (an independent check of
// the contact matrix this grid finds: analysis/validate.cpp).
//
// The caller chooses the cells (origin, side and count along each axis) and
// the cutoff: every pair closer than one cell side along every axis (the
// minimum image along a periodic axis) has its particles in adjacent cells,
// so for_each_near(i, ...) meets every particle within that distance of i,
// and some farther ones for the caller to filter (distance2).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

namespace pourpack::detail {

class NeighbourGrid {
public:
    /// The cells along one axis: `cells` (>= 1) cells of side `side` from
    /// `origin` (a coordinate below the first cell or past the last is
    /// counted in it, which crowds that cell but loses no pair on an open
    /// axis). `period` > 0: the axis wraps around with that period (the first
    /// and the last cell are adjacent, distances are minimum images); then
    /// origin is 0, cells * side the period, each cell at least the cutoff,
    /// and the coordinates in [0, period) (one outside is clamped, not
    /// wrapped: its pairs across the boundary may be missed).
    struct Axis {
        double origin = 0.0;
        double side = 1.0;
        std::size_t cells = 1;
        double period = 0.0;
    };

    /// Sorts particles 0 .. n-1, of centres coord[a][i] (a < dim), into the
    /// cells of `axes` (axes[a] for a >= dim are ignored). The coordinate
    /// arrays are kept by pointer: they must outlive the queries. Reuses the
    /// grid's storage (two scratch arrays are the build's own); throws
    /// std::length_error past 2^32 - 1 particles or cells (32-bit ids).
    void build(int dim, std::size_t n, const std::array<const double*, 3>& coord, const std::array<Axis, 3>& axes) {
        dim_ = dim;
        n_ = n;
        coord_ = coord;
        axes_ = axes;
        for (int a = dim; a < 3; ++a) axes_[static_cast<std::size_t>(a)] = Axis{};
        const double total = static_cast<double>(axes_[0].cells) * static_cast<double>(axes_[1].cells) *
                             static_cast<double>(axes_[2].cells);
        if (n >= kMax32 || !(total < static_cast<double>(kMax32)))
            throw std::length_error("neighbour grid: more than 2^32 - 1 particles or cells");
        const std::size_t cells = axes_[0].cells * axes_[1].cells * axes_[2].cells;
        start_.assign(cells + 1, 0);
        std::vector<std::uint32_t> cell_index(n);  // each particle's cell
        if (dim == 3)
            count_cells<3>(cell_index);
        else
            count_cells<2>(cell_index);
        for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
        items_.resize(n);
        std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);  // each cell's next free slot
        for (std::size_t i = 0; i < n; ++i) items_[fill[cell_index[i]]++] = static_cast<std::uint32_t>(i);
    }

    int dimension() const noexcept { return dim_; }
    std::size_t size() const noexcept { return n_; }
    std::size_t cell_count() const noexcept { return start_.empty() ? 0 : start_.size() - 1; }
    const Axis& axis(int a) const noexcept { return axes_[static_cast<std::size_t>(a)]; }
    /// The particles of cell c (the cells in x-fastest order), in id order.
    std::span<const std::uint32_t> cell(std::size_t c) const noexcept {
        return {items_.data() + start_[c], items_.data() + start_[c + 1]};
    }

    /// Particle i's cell along axis a (clamped to the grid; NaN: cell 0).
    std::size_t cell_coord(std::size_t i, int a) const noexcept {
        const Axis& ax = axes_[static_cast<std::size_t>(a)];
        const double v = (coord_[static_cast<std::size_t>(a)][i] - ax.origin) / ax.side;
        const double u = std::min(std::max(0.0, v), static_cast<double>(ax.cells - 1));  // NaN: 0
        return static_cast<std::size_t>(static_cast<std::int64_t>(u));  // u < 2^32
    }
    /// Particle i's cell (x fastest).
    std::size_t cell_of(std::size_t i) const noexcept { return dim_ == 3 ? cell_of_in<3>(i) : cell_of_in<2>(i); }

    /// The squared distance between particles i and j, from the differences
    /// coord[a][i] - coord[a][j] (minimum images along a periodic axis),
    /// summed from axis 0.
    double distance2(std::size_t i, std::size_t j) const noexcept {
        double d2 = difference2(0, i, j) + difference2(1, i, j);
        if (dim_ == 3) d2 += difference2(2, i, j);
        return d2;
    }

    /// Calls visit(j) for every particle j (i itself included) of particle
    /// i's cell and of the cells adjacent to it, each cell once; no order is
    /// promised.
    template <class Visit>
    void for_each_near(std::size_t i, Visit&& visit) const {
        if (dim_ == 3)
            near_in<3>(i, visit);
        else
            near_in<2>(i, visit);
    }

    /// for_each_near restricted to the particles j < i: each pair of
    /// adjacent particles once, from its larger id.
    template <class Visit>
    void for_each_earlier(std::size_t i, Visit&& visit) const {
        for_each_near(i, [&](std::uint32_t j) {
            if (j < i) visit(j);
        });
    }

private:
    static constexpr std::size_t kMax32 = std::numeric_limits<std::uint32_t>::max();

    // The loops over the axes, unrolled for the dimension D (== dim_).
    template <int D>
    std::size_t cell_of_in(std::size_t i) const noexcept {
        std::size_t c = 0;
        for (int a = D - 1; a >= 0; --a) c = c * axes_[static_cast<std::size_t>(a)].cells + cell_coord(i, a);
        return c;
    }
    template <int D>
    void count_cells(std::vector<std::uint32_t>& cell_index) {
        for (std::size_t i = 0; i < n_; ++i) {
            cell_index[i] = static_cast<std::uint32_t>(cell_of_in<D>(i));
            ++start_[cell_index[i] + 1];
        }
    }
    template <int D, class Visit>
    void near_in(std::size_t i, Visit& visit) const {
        std::array<std::array<std::size_t, 3>, 3> nb;
        std::array<int, 3> len{1, 1, 1};
        nb[2][0] = 0;
        for (int a = 0; a < D; ++a)
            len[static_cast<std::size_t>(a)] = adjacent(a, cell_coord(i, a), nb[static_cast<std::size_t>(a)]);
        const std::size_t m0 = axes_[0].cells, m1 = axes_[1].cells;
        const std::uint32_t* const start = start_.data();
        const std::uint32_t* const items = items_.data();
        for (int iz = 0; iz < len[2]; ++iz)
            for (int iy = 0; iy < len[1]; ++iy)
                for (int ix = 0; ix < len[0]; ++ix) {
                    const std::size_t k = (nb[2][static_cast<std::size_t>(iz)] * m1 + nb[1][static_cast<std::size_t>(iy)]) * m0 +
                                          nb[0][static_cast<std::size_t>(ix)];
                    for (std::uint32_t s = start[k]; s < start[k + 1]; ++s) visit(items[s]);
                }
    }

    /// The squared difference coord[a][i] - coord[a][j] (its minimum image
    /// along a periodic axis).
    double difference2(std::size_t a, std::size_t i, std::size_t j) const noexcept {
        double d = coord_[a][i] - coord_[a][j];
        const double L = axes_[a].period;
        if (L > 0.0) d -= L * std::round(d / L);
        return d * d;
    }

    /// The cell coordinates along axis a next to c (c included), in out:
    /// c - 1, c, c + 1 where they exist; on a periodic axis wrapped, every
    /// cell once when there are fewer than 3. Returns how many.
    int adjacent(int a, std::size_t c, std::array<std::size_t, 3>& out) const noexcept {
        const Axis& ax = axes_[static_cast<std::size_t>(a)];
        const std::size_t m = ax.cells;
        if (ax.period > 0.0 && m >= 3) {
            out = {(c + m - 1) % m, c, (c + 1) % m};
            return 3;
        }
        int len = 0;
        if (ax.period > 0.0) {
            for (std::size_t q = 0; q < m; ++q) out[static_cast<std::size_t>(len++)] = q;
            return len;
        }
        for (std::size_t q = c > 0 ? c - 1 : 0; q <= std::min(m - 1, c + 1); ++q) out[static_cast<std::size_t>(len++)] = q;
        return len;
    }

    int dim_ = 2;
    std::size_t n_ = 0;
    std::array<const double*, 3> coord_{};
    std::array<Axis, 3> axes_{};
    std::vector<std::uint32_t> start_;  // cell c holds items_[start_[c] .. start_[c + 1])
    std::vector<std::uint32_t> items_;  // particle ids by cell, in id order within a cell
};

}  // namespace pourpack::detail
