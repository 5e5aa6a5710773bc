// connectivity.txt (SPEC sections 2 and 3): the paper's dense (n+4) x (n+4)
// 0/1 matrix, space-separated, one row per line, optionally ending each row
// with R_i (0 for the wall rows). Written row by row from adjacency lists, so
// the memory is O(n + edges), never (n+4)^2.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {

void write_connectivity_txt(const std::string& path, const Packing& packing, const ContactGraph& graph,
                            bool radius_column) {
    const std::size_t n = graph.discs();
    const std::size_t nodes = graph.nodes();  // n + 4 (discs) or n + 6 (spheres)
    if (packing.size() != n)
        throw std::invalid_argument("write_connectivity_txt: the packing has " + std::to_string(packing.size()) +
                                    " discs but the contact graph " + std::to_string(n));
    const auto& edges = graph.edges();

    // Adjacency lists in compressed form: first[v] .. first[v+1] in `adjacent`.
    std::vector<std::size_t> first(nodes + 1, 0);
    for (const Edge& e : edges) {
        if (e.row >= nodes || e.col >= nodes)
            throw std::invalid_argument("write_connectivity_txt: edge (" + std::to_string(e.row) + ", " +
                                        std::to_string(e.col) + ") out of range");
        ++first[e.row + 1];
        ++first[e.col + 1];
    }
    for (std::size_t v = 0; v < nodes; ++v) first[v + 1] += first[v];
    std::vector<std::uint32_t> adjacent(first[nodes]);
    {
        std::vector<std::size_t> next(first.begin(), first.end() - 1);
        for (const Edge& e : edges) {
            adjacent[next[e.row]++] = e.col;
            adjacent[next[e.col]++] = e.row;
        }
    }

    // One row of text, "0 0 ... 0": entry j sits at 2j.
    std::string row(2 * nodes - 1, ' ');
    for (std::size_t j = 0; j < nodes; ++j) row[2 * j] = '0';

    detail::AtomicFile file(path);
    for (std::size_t v = 0; v < nodes; ++v) {
        for (std::size_t k = first[v]; k < first[v + 1]; ++k) row[2 * std::size_t{adjacent[k]}] = '1';
        file.append(row);
        for (std::size_t k = first[v]; k < first[v + 1]; ++k) row[2 * std::size_t{adjacent[k]}] = '0';
        if (radius_column) {
            file.put(' ');
            if (v < n)
                file.put_double(packing.r[v]);
            else
                file.put('0');
        }
        file.put('\n');
    }
    file.commit();
}

}  // namespace pourpack::io
