// Connected components of the disc-disc contact graph, ranked by size: the
// union-find of the percolation sweep (path halving, union by size).
#include <algorithm>

#include "percolation/union_find.hpp"
#include "pourpack/render/colour.hpp"

namespace pourpack::render {

std::vector<std::uint32_t> contact_clusters(const ContactGraph& graph) {
    const std::size_t n = graph.discs();
    percolation_detail::UnionFind uf(n);
    for (std::uint32_t i = 0; i < n; ++i) uf.make(i, 0);
    for (const Edge& e : graph.edges()) {
        if (e.row >= n) continue;  // a wall: not part of the disc graph
        const std::uint32_t a = uf.find(e.row), b = uf.find(e.col);
        if (a != b) uf.unite_roots(a, b);
    }
    // Roots in order of their first disc, then ranked by size (stable keeps
    // that order among equal sizes).
    std::vector<std::uint32_t> root(n), roots;
    std::vector<char> seen(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        root[i] = uf.find(i);
        if (!seen[root[i]]) {
            seen[root[i]] = 1;
            roots.push_back(root[i]);
        }
    }
    std::stable_sort(roots.begin(), roots.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return uf.size(a) > uf.size(b); });
    std::vector<std::uint32_t> rank_of_root(n, 0);
    for (std::uint32_t k = 0; k < roots.size(); ++k) rank_of_root[roots[k]] = k;
    std::vector<std::uint32_t> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = rank_of_root[root[i]];
    return out;
}

}  // namespace pourpack::render
