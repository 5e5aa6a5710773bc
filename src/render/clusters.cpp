// Connected components of the disc-disc contact graph (union-find with path
// halving and union by size), ranked by size.
#include <algorithm>
#include <numeric>

#include "pourpack/render.hpp"

namespace pourpack::render {

std::vector<std::uint32_t> contact_clusters(const ContactGraph& graph) {
    const std::size_t n = graph.discs();
    std::vector<std::uint32_t> parent(n), size(n, 1);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t a) {
        while (parent[a] != a) {
            parent[a] = parent[parent[a]];
            a = parent[a];
        }
        return a;
    };
    for (const Edge& e : graph.edges()) {
        if (e.row >= n) continue;  // a wall: not part of the disc graph
        std::uint32_t a = find(e.row), b = find(e.col);
        if (a == b) continue;
        if (size[a] < size[b]) std::swap(a, b);
        parent[b] = a;
        size[a] += size[b];
    }
    // Roots in order of their first disc, then ranked by size (stable keeps
    // that order among equal sizes).
    std::vector<std::uint32_t> root(n), roots;
    std::vector<char> seen(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        root[i] = find(i);
        if (!seen[root[i]]) {
            seen[root[i]] = 1;
            roots.push_back(root[i]);
        }
    }
    std::stable_sort(roots.begin(), roots.end(), [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
    std::vector<std::uint32_t> rank_of_root(n, 0);
    for (std::uint32_t k = 0; k < roots.size(); ++k) rank_of_root[roots[k]] = k;
    std::vector<std::uint32_t> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = rank_of_root[root[i]];
    return out;
}

}  // namespace pourpack::render
