// Private: the contact network in the form the union-find sweeps want (the
// Newman-Ziff sweep and conduction): disc-disc adjacency (CSR), each disc's
// wall contacts as bits (wall_bit), the list of bonds and, in a periodic box,
// the image shift across every contact. Also the terminal bits that make a
// cluster span a direction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "percolation/union_find.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/percolation/direction.hpp"
#include "pourpack/percolation/network.hpp"

namespace pourpack::percolation_detail {

/// A bond (a, b) with b >= n is a contact of disc a with the wall of node b.
struct SweepNetwork {
    std::size_t n = 0;
    int dimension = 2;
    std::vector<std::uint32_t> start;  // n + 1
    std::vector<std::uint32_t> adjacent;
    std::vector<std::uint8_t> walls;
    std::vector<std::array<std::uint32_t, 2>> bonds;
    std::size_t disc_edges = 0;
    /// The bit of the wall at node n + k.
    std::array<std::uint8_t, 6> wall_bits{};
    /// Periodic boxes only (else empty): the image shift of adjacent[s]
    /// relative to the disc whose list it is in, and of bonds[b][1] relative
    /// to bonds[b][0] (zero for wall bonds).
    bool wrapping = false;
    std::vector<Shift> adjacent_shift;
    std::vector<Shift> bond_shift;
};

/// Throws InputError when the geometry has positions of the wrong size or
/// dimension for the graph.
SweepNetwork make_sweep_network(const ContactGraph& graph, const NetworkGeometry& geometry);

/// The image shift of disc b as seen across its contact from disc a: the
/// minimum-image displacement from a to b, less b's stored offset from a, in
/// periods (each component -1, 0 or +1 for a box wider than 2 contacts).
Shift contact_shift(const NetworkGeometry& geometry, std::uint32_t a, std::uint32_t b) noexcept;

/// The terminal bits a cluster must hold all of to span direction d: the two
/// walls, or the wrap bit of a periodic axis.
std::uint8_t span_bits(SpanDirection d, const NetworkGeometry& geometry) noexcept;

}  // namespace pourpack::percolation_detail
