#include "pourpack/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pourpack/error.hpp"

namespace pourpack {

namespace {

std::string edge_text(const Edge& e) {
    return "(" + std::to_string(std::uint64_t{e.row} + 1) + ", " + std::to_string(std::uint64_t{e.col} + 1) + ")";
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
    std::sort(edges_.begin(), edges_.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
    const auto repeated = std::adjacent_find(edges_.begin(), edges_.end());
    if (repeated != edges_.end()) throw InputError("contact " + edge_text(*repeated) + " is listed twice");
}

// A static cell grid in compressed form (counting sort of the discs by cell):
// each disc's neighbours with smaller ids are found in its own and the eight
// surrounding cells, so edges come out already ordered by row.
ContactGraph ContactGraph::build(const Packing& p, double eps, double neck) {
    const std::size_t n = p.size();
    ContactGraph g;
    g.discs_ = n;
    g.dimension_ = p.box.dimension;
    if (n == 0) return g;
    const double rmax = p.max_radius();
    const double cell_min = 2.0 * rmax + eps;
    const double width = p.box.width;
    if (!std::isfinite(width) || !(width > 0.0))
        throw InputError("contacts: the box width must be finite and positive, got " + std::to_string(width));
    double height = p.top();
    if (!std::isfinite(height)) height = std::numeric_limits<double>::max();
    // Cells of side >= 2 Rmax + eps, but no more cells than a few per disc: a
    // sparse packing in a huge box gets bigger cells, not a grid that grows
    // with the box (the edges found do not depend on the cell size).
    const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
    double cell = std::max(cell_min, width / std::min(std::floor(width / cell_min), max_cells));
    if (!(cell > 0.0) || !std::isfinite(cell)) cell = std::max(width, cell_min);
    while (std::floor(width / cell) * (std::floor(height / cell) + 1.0) > max_cells) cell *= 2.0;
    const auto columns = static_cast<std::size_t>(std::clamp(std::floor(width / cell), 1.0, max_cells));
    cell = std::max(cell, width / static_cast<double>(columns));
    const auto rows = static_cast<std::size_t>(std::clamp(std::floor(height / cell) + 1.0, 1.0, max_cells));
    auto cell_of = [&](std::size_t i) {
        const auto c = static_cast<std::size_t>(std::clamp(p.x[i] / cell, 0.0, static_cast<double>(columns - 1)));
        const auto r = static_cast<std::size_t>(std::clamp(p.y[i] / cell, 0.0, static_cast<double>(rows - 1)));
        return r * columns + c;
    };
    std::vector<std::uint32_t> start(rows * columns + 1, 0);
    std::vector<std::uint32_t> cell_index(n);
    for (std::size_t i = 0; i < n; ++i) {
        cell_index[i] = static_cast<std::uint32_t>(cell_of(i));
        ++start[cell_index[i] + 1];
    }
    for (std::size_t c = 0; c < rows * columns; ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> items(n);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) items[fill[cell_index[i]]++] = static_cast<std::uint32_t>(i);
    }

    std::vector<double> rho;  // contact radii, only when discs may overlap
    if (neck > 0.0) {
        rho.resize(n);
        for (std::size_t i = 0; i < n; ++i) rho[i] = contact_radius(p.r[i], neck);
    }
    const std::vector<double>& contact_r = neck > 0.0 ? rho : p.r;
    g.edges_.reserve(n * 3);
    std::vector<std::uint32_t> found;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t ci = cell_index[i];
        const std::size_t col = ci % columns, row = ci / columns;
        found.clear();
        for (std::size_t r = row > 0 ? row - 1 : 0; r <= std::min(rows - 1, row + 1); ++r)
            for (std::size_t c = col > 0 ? col - 1 : 0; c <= std::min(columns - 1, col + 1); ++c) {
                const std::size_t k = r * columns + c;
                for (std::uint32_t s = start[k]; s < start[k + 1]; ++s) {
                    const std::uint32_t j = items[s];
                    if (j >= i) continue;
                    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
                    const double reach = contact_r[i] + contact_r[j] + eps;
                    if (dx * dx + dy * dy <= reach * reach) found.push_back(j);
                }
            }
        std::sort(found.begin(), found.end());
        for (std::uint32_t j : found) g.edges_.push_back({static_cast<std::uint32_t>(i), j});
    }
    for (Wall w : p.box.walls()) {
        if (w == Wall::Lid && !p.box.has_lid()) continue;
        const std::uint32_t node = g.wall_node(w);
        for (std::size_t i = 0; i < n; ++i)
            if (p.box.gap(w, p.x[i], p.y[i], p.r[i]) <= eps) g.edges_.push_back({node, static_cast<std::uint32_t>(i)});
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
