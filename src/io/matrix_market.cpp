// contacts.mtx (SPEC section 3): a symmetric pattern Matrix Market file of
// size (n+w) x (n+w), w = 4 walls in 2D and 6 in 3D, 1-based, each contact once
// with row > column; a comment line names the wall nodes.

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/mtx_parsing.hpp"
#include "io/packing_rows.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::io {

using detail::bad_line;
using detail::blank_line;
using detail::wall_names;

std::string detail::mtx_header(std::uint64_t discs, std::uint64_t nodes, std::uint64_t edges, int dimension) {
    std::string h = "%%MatrixMarket matrix coordinate pattern symmetric\n% pourpack: ";
    h += std::to_string(discs);
    h += dimension == 3 ? " spheres, nodes " : " discs, nodes ";
    h += std::to_string(discs + 1) + ".." + std::to_string(nodes) + " = ";
    h += wall_names(dimension);
    h += '\n';
    h += std::to_string(nodes) + ' ' + std::to_string(nodes) + ' ' + std::to_string(edges) + '\n';
    return h;
}

void detail::put_edge_rows_mtx(AtomicFile& file, const Edge* edges, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        file.put_uint(std::uint64_t{edges[k].row} + 1);
        file.put(' ');
        file.put_uint(std::uint64_t{edges[k].col} + 1);
        file.put('\n');
    }
}

void write_contacts_mtx(const std::string& path, const ContactGraph& graph) {
    const auto& edges = graph.edges();
    detail::AtomicFile file(path);
    file.append(detail::mtx_header(graph.discs(), graph.nodes(), edges.size(), graph.dimension()));
    detail::put_edge_rows_mtx(file, edges.data(), edges.size());
    file.commit();
}

ContactGraph read_contacts_mtx(const std::string& path, int dimension) {
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument("read_contacts_mtx: dimension must be 2 or 3");
    detail::LineReader reader(path);
    const detail::MtxHeader header = detail::read_mtx_header(reader, path, dimension);
    dimension = header.dimension;
    const std::uint64_t nnz = header.nnz;
    const std::uint64_t nodes = header.nodes;
    const std::uint64_t n = nodes - static_cast<std::uint64_t>(wall_count(dimension));

    std::vector<Edge> edges;
    // Do not trust a huge NNZ before seeing the entries: a line takes >= 4 bytes.
    edges.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(nnz, reader.file_size() / 4 + 1)));
    std::uint64_t seen = 0;
    std::string_view line;
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        if ((!line.empty() && line[0] == '%') || blank_line(line)) continue;
        if (seen == nnz)
            bad_line(path, k, "more entries than the " + std::to_string(nnz) + " declared");
        ++seen;
        Edge e{};
        if (detail::parse_mtx_entry(path, k, line, header.field, n, nodes, e)) edges.push_back(e);
    }
    if (seen != nnz)
        bad_line(path, reader.line_number() + 1,
                 "end of file after " + std::to_string(seen) + " of " + std::to_string(nnz) + " entries");

    const auto less = [](const Edge& a, const Edge& b) noexcept {
        return a.row != b.row ? a.row < b.row : a.col < b.col;
    };
    if (!std::is_sorted(edges.begin(), edges.end(), less)) std::sort(edges.begin(), edges.end(), less);
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    try {
        return ContactGraph(static_cast<std::size_t>(n), std::move(edges), dimension);
    } catch (const InputError& e) {  // every entry was checked above: not expected
        throw InputError(path + ": " + e.what());
    }
}

}  // namespace pourpack::io
