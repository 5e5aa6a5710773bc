#include "pourpack/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace pourpack {

ContactGraph::ContactGraph(std::size_t discs, std::vector<Edge> edges) : discs_(discs), edges_(std::move(edges)) {
    std::sort(edges_.begin(), edges_.end(),
              [](const Edge& a, const Edge& b) { return a.row != b.row ? a.row < b.row : a.col < b.col; });
}

// A static cell grid in compressed form (counting sort of the discs by cell):
// each disc's neighbours with smaller ids are found in its own and the eight
// surrounding cells, so edges come out already ordered by row.
ContactGraph ContactGraph::build(const Packing& p, double eps, double neck) {
    const std::size_t n = p.size();
    ContactGraph g;
    g.discs_ = n;
    if (n == 0) return g;
    const double rmax = p.max_radius();
    const double cell_min = 2.0 * rmax + eps;
    const double width = p.box.width;
    double height = p.top();
    const auto columns = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(width / cell_min)));
    const double cell = width / static_cast<double>(columns);
    const auto rows = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(height / cell)) + 1);
    auto cell_of = [&](std::size_t i) {
        const auto c = std::min(columns - 1, static_cast<std::size_t>(std::max(0.0, p.x[i] / cell)));
        const auto r = std::min(rows - 1, static_cast<std::size_t>(std::max(0.0, p.y[i] / cell)));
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
    for (Wall w : all_walls) {
        if (w == Wall::Lid && !p.box.has_lid()) continue;
        const auto node = static_cast<std::uint32_t>(n + static_cast<std::size_t>(wall_index(w)));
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

std::array<std::size_t, 4> ContactGraph::wall_contacts() const {
    std::array<std::size_t, 4> w{};
    for (const Edge& e : edges_)
        if (e.row >= discs_) ++w[e.row - discs_];
    return w;
}

}  // namespace pourpack
