// The contact network of the union-find sweeps, with the image shifts of a
// periodic box.
#include "percolation/sweep_network.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pourpack/error.hpp"

namespace pourpack::percolation_detail {

Shift contact_shift(const NetworkGeometry& g, std::uint32_t a, std::uint32_t b) noexcept {
    Shift k{0, 0};
    for (int axis = 0; axis < 2; ++axis) {
        if (!g.wraps(axis)) continue;
        const double L = g.period[static_cast<std::size_t>(axis)];
        const std::span<const double> c = g.coord(axis);
        const double d = c[b] - c[a];
        // The minimum image of d is d - L * round(d / L): b's image across
        // the contact lies round(d / L) periods below b's stored centre.
        k[static_cast<std::size_t>(axis)] = -static_cast<std::int32_t>(std::lround(d / L));
    }
    return k;
}

std::uint8_t span_bits(SpanDirection d, const NetworkGeometry& g) noexcept {
    const int axis = direction_axis(d, g.dimension);
    if (d != SpanDirection::Vertical && g.wraps(axis)) return wrap_bit(axis);
    const auto w = direction_walls(d);
    return static_cast<std::uint8_t>(wall_bit(w[0]) | wall_bit(w[1]));
}

SweepNetwork make_sweep_network(const ContactGraph& g, const NetworkGeometry& geo) {
    SweepNetwork net;
    const std::size_t n = g.discs();
    const int dim = g.dimension();
    const auto walls = static_cast<std::size_t>(wall_count(dim));
    if (n >= std::numeric_limits<std::uint32_t>::max() - walls)
        throw std::invalid_argument("percolation: too many discs");
    if (geo.has_positions()) {
        if (geo.dimension != dim)
            throw InputError("percolation: " + std::to_string(geo.dimension) + "D positions for a " +
                             std::to_string(dim) + "D contact network");
        for (int axis = 0; axis < dim; ++axis)
            if (geo.coord(axis).size() != n)
                throw InputError("percolation: " + std::to_string(geo.coord(axis).size()) + " coordinates along " +
                                 std::string(1, "xyz"[axis]) + " for a graph of " + std::to_string(n) + " discs");
        for (int axis = dim; axis < 3; ++axis)
            if (!geo.coord(axis).empty())
                throw InputError("percolation: coordinates along " + std::string(1, "xyz"[axis]) + " in a " +
                                 std::to_string(dim) + "D network");
    }
    net.n = n;
    net.dimension = dim;
    net.wrapping = geo.has_positions() && geo.periodic();
    net.walls.assign(n, 0);
    net.start.assign(n + 1, 0);
    for (std::size_t k = 0; k < walls; ++k) net.wall_bits[k] = wall_bit(wall_at(static_cast<int>(k), dim));
    // The graph's constructor has checked every edge: row > col inside the
    // graph, no wall-wall pair, no pair twice.
    for (const Edge& ed : g.edges()) {
        if (ed.row >= n) {
            net.walls[ed.col] |= net.wall_bits[ed.row - n];
            net.bonds.push_back({ed.col, ed.row});
            continue;
        }
        ++net.start[ed.row + 1];
        ++net.start[ed.col + 1];
        net.bonds.push_back({ed.row, ed.col});
        ++net.disc_edges;
    }
    for (std::size_t i = 0; i < n; ++i) net.start[i + 1] += net.start[i];
    net.adjacent.resize(net.start[n]);
    if (net.wrapping) {
        net.adjacent_shift.resize(net.start[n]);
        net.bond_shift.assign(net.bonds.size(), Shift{0, 0});
    }
    std::vector<std::uint32_t> fill(net.start.begin(), net.start.end() - 1);
    for (std::size_t k = 0; k < net.bonds.size(); ++k) {
        const auto& b = net.bonds[k];
        if (b[1] >= n) continue;
        const std::uint32_t sa = fill[b[0]]++, sb = fill[b[1]]++;
        net.adjacent[sa] = b[1];
        net.adjacent[sb] = b[0];
        if (!net.wrapping) continue;
        const Shift s = contact_shift(geo, b[0], b[1]);
        net.bond_shift[k] = s;
        net.adjacent_shift[sa] = s;
        net.adjacent_shift[sb] = Shift{0, 0} - s;
    }
    return net;
}

}  // namespace pourpack::percolation_detail
