#include "pourpack/contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <string>

#include "geometry/neighbour_grid.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

namespace {

std::string edge_text(const Edge& e) {
    return "(" + std::to_string(std::uint64_t{e.row} + 1) + ", " + std::to_string(std::uint64_t{e.col} + 1) + ")";
}

// The guard against coincident or massively overlapping particles (packings
// from elsewhere; docs/foreign-packings.md): the neighbour search is
// quadratic in the particles of a cell, so a cell of more than kCrowded
// particles is checked. Particles that do not overlap (at their contact
// radii) lie in the box of their centres grown by the largest contact radius
// on every side, so their volume (area) fits in it; a cell whose particles'
// volume exceeds kOverfill times that room is refused.
constexpr std::uint32_t kCrowded = 256;
constexpr double kOverfill = 4.0;

void check_crowding(const Packing& p, const detail::NeighbourGrid& grid, const std::vector<double>& contact_r) {
    const int dim = p.box.dimension;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
        const std::span<const std::uint32_t> members = grid.cell(c);
        const auto count = static_cast<std::uint32_t>(members.size());
        if (count <= kCrowded) continue;
        std::array<double, 3> lo{}, hi{};
        lo.fill(std::numeric_limits<double>::infinity());
        hi.fill(-std::numeric_limits<double>::infinity());
        double volume = 0.0, reach = 0.0;
        for (const std::uint32_t i : members) {
            for (int a = 0; a < dim; ++a) {
                const double x = p.coord(a)[i];
                lo[static_cast<std::size_t>(a)] = std::min(lo[static_cast<std::size_t>(a)], x);
                hi[static_cast<std::size_t>(a)] = std::max(hi[static_cast<std::size_t>(a)], x);
            }
            const double r = contact_r[i];
            volume += dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
            reach = std::max(reach, r);
        }
        double room = 1.0;
        for (int a = 0; a < dim; ++a)
            room *= hi[static_cast<std::size_t>(a)] - lo[static_cast<std::size_t>(a)] + 2.0 * reach;
        if (!(volume > kOverfill * room)) continue;
        char at[96];
        if (dim == 3)
            std::snprintf(at, sizeof at, "(%.6g, %.6g, %.6g)", lo[0], lo[1], lo[2]);
        else
            std::snprintf(at, sizeof at, "(%.6g, %.6g)", lo[0], lo[1]);
        char ratio[160];
        std::snprintf(ratio, sizeof ratio, "%.3g times the %s they could fill without overlapping (limit %g", volume / room,
                      dim == 3 ? "volume" : "area", kOverfill);
        throw InputError("contacts: " + std::to_string(count) + (dim == 3 ? " spheres" : " discs") + " crowd at " +
                         at + ": " + ratio + " for more than " + std::to_string(kCrowded) +
                         " in a cell): coincident or massively overlapping particles, refused "
                         "(docs/foreign-packings.md)");
    }
}

}  // namespace

ContactGraph::ContactGraph(std::size_t discs, std::vector<Edge> edges, int dimension)
    : discs_(discs), dimension_(dimension), edges_(std::move(edges)) {
    if (dimension != 2 && dimension != 3)
        throw InputError("dimension must be 2 or 3, got " + std::to_string(dimension));
    const std::size_t n = nodes();
    for (const Edge& e : edges_) {
        if (e.row >= n)
            throw InputError("contact " + edge_text(e) + ": node " + std::to_string(std::uint64_t{e.row} + 1) +
                             " is past the last node " + std::to_string(n));
        if (e.row <= e.col) throw InputError("contact " + edge_text(e) + ": the row must exceed the column");
        if (e.col >= discs_) throw InputError("contact " + edge_text(e) + " joins two walls");
    }
    const auto by_row = [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; };
    // Edges already in order (found during deposition, read from our own
    // files) cost one pass.
    if (!std::is_sorted(edges_.begin(), edges_.end(), by_row)) std::sort(edges_.begin(), edges_.end(), by_row);
    const auto repeated = std::adjacent_find(edges_.begin(), edges_.end());
    if (repeated != edges_.end()) throw InputError("contact " + edge_text(*repeated) + " is listed twice");
}

// A static cell grid (geometry/neighbour_grid.hpp: a counting sort of the
// particles by cell, in 2D or 3D): each particle's neighbours with smaller ids
// are found in its own and the surrounding cells (wrapping around a periodic
// axis, with minimum-image distances), so edges come out already ordered by row.
ContactGraph ContactGraph::build(const Packing& p, double eps, double neck) {
    const std::size_t n = p.size();
    const int dim = p.box.dimension;
    ContactGraph g;
    g.discs_ = n;
    g.dimension_ = dim;
    if (n == 0) return g;
    const double rmax = p.max_radius();
    const double cell_min = 2.0 * rmax + eps;
    // The extent of the grid along each axis: the box's sides, and up to the
    // top of the highest particle along gravity.
    std::array<double, 3> extent{1.0, 1.0, 1.0};
    for (int a = 0; a < dim; ++a) {
        const double e = a == dim - 1 ? p.top() : p.box.extent(a);
        if (a < dim - 1 && (!std::isfinite(e) || !(e > 0.0)))
            throw InputError(std::string("contacts: the box ") + (a == 0 ? "width" : "depth") +
                             " must be finite and positive, got " + std::to_string(e));
        extent[static_cast<std::size_t>(a)] = std::isfinite(e) ? e : std::numeric_limits<double>::max();
    }
    // Cells of side >= 2 Rmax + eps, but no more cells than a few per
    // particle: a sparse packing in a huge box gets bigger cells, not a grid
    // that grows with the box (the edges found do not depend on the cell size).
    const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
    auto cells_along = [&](int a, double cell) {
        const double c = std::floor(extent[static_cast<std::size_t>(a)] / cell) + (a == dim - 1 ? 1.0 : 0.0);
        return std::clamp(c, 1.0, max_cells);
    };
    double cell = cell_min;
    if (!(cell > 0.0) || !std::isfinite(cell)) cell = std::max(extent[0], cell_min);
    for (;;) {
        double total = 1.0;
        for (int a = 0; a < dim; ++a) total *= cells_along(a, cell);
        if (total <= max_cells || !std::isfinite(cell)) break;
        cell *= 2.0;
    }
    // Per axis, cells of side >= cell: a wrapping axis is cut exactly.
    std::array<detail::NeighbourGrid::Axis, 3> axes{};
    for (int a = 0; a < dim; ++a) {
        const auto k = static_cast<std::size_t>(a);
        const auto m = static_cast<std::size_t>(cells_along(a, cell));
        axes[k].cells = m;
        axes[k].side = a == dim - 1 ? cell : std::max(cell, extent[k] / static_cast<double>(m));
        axes[k].period = p.box.wraps(a) ? p.box.extent(a) : 0.0;
    }
    detail::NeighbourGrid grid;
    grid.build(dim, n, {p.x.data(), p.y.data(), p.z.data()}, axes);

    std::vector<double> rho;  // contact radii, only when particles may overlap
    if (neck > 0.0) {
        rho.resize(n);
        for (std::size_t i = 0; i < n; ++i) rho[i] = contact_radius(p.r[i], neck);
    }
    const std::vector<double>& contact_r = neck > 0.0 ? rho : p.r;
    check_crowding(p, grid, contact_r);
    g.edges_.reserve(n * (dim == 3 ? 4 : 3));
    std::vector<std::uint32_t> found;
    for (std::size_t i = 0; i < n; ++i) {
        found.clear();
        grid.for_each_earlier(i, [&](std::uint32_t j) {
            const double reach = contact_r[i] + contact_r[j] + eps;
            if (grid.distance2(i, j) <= reach * reach) found.push_back(j);
        });
        std::sort(found.begin(), found.end());
        for (std::uint32_t j : found) g.edges_.push_back({static_cast<std::uint32_t>(i), j});
    }
    double c[3];
    for (Wall w : p.box.walls()) {
        if (w == Wall::Lid && !p.box.has_lid()) continue;
        if (!p.box.has_wall(w)) continue;
        const std::uint32_t node = g.wall_node(w);
        for (std::size_t i = 0; i < n; ++i) {
            p.centre(i, c);
            if (p.box.gap(w, c, p.r[i]) <= eps) g.edges_.push_back({node, static_cast<std::uint32_t>(i)});
        }
    }
    return g;
}

std::vector<std::uint32_t> ContactGraph::coordination() const {
    std::vector<std::uint32_t> f(discs_, 0);
    for (const Edge& e : edges_)
        if (e.row < discs_) {
            ++f[e.row];
            ++f[e.col];
        }
    return f;
}

WallCounts ContactGraph::wall_contacts() const {
    WallCounts w{};
    for (const Edge& e : edges_)
        if (e.row >= discs_) ++w[static_cast<std::size_t>(wall_of_node(e.row))];
    return w;
}

}  // namespace pourpack
