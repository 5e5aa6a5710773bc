// The contacts of a packing found as its particles arrive in placement order
// (issue 15): when particle i arrives, its contacts with the particles before
// it and with the walls are final (a later particle adds its own contacts,
// with larger ids), so edges (i, j < i) come out in the order
// ContactGraph::build sorts them, and the walls' rows, kept aside, go last.
// The test is ContactGraph::build's with the same arithmetic (the distance
// as NeighbourGrid::distance2 computes it, minimum images on wrapping axes),
// so the graph is the same bit for bit. The particles are kept in a grid of
// columns whose rows are added as the pile grows (the deposition engines'
// grids), so nothing needs the final height: the files are written while the
// deposition runs (packing_stream.hpp), on a thread of their own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/container.hpp"
#include "memory/sliding_vector.hpp"
#include "pourpack/packing.hpp"

namespace pourpack::detail {

class ContactFinder {
public:
    /// Contacts within `eps` (contact radii for `neck`, contacts.hpp) among
    /// particles of radius <= rmax in `box`; `expected`: a guess of how many
    /// particles will come (0: unknown), which bounds the grid's columns as
    /// the deposition engines bound theirs, and for which room is reserved
    /// (with `reserve` off, a streaming run's: two default windows at most).
    ContactFinder(const Container& box, double eps, double neck, double rmax, std::uint64_t expected,
                  bool reserve = true);
    ~ContactFinder();
    ContactFinder(const ContactFinder&) = delete;
    ContactFinder& operator=(const ContactFinder&) = delete;

    /// The next `count` particles (z null in 2D): their contacts with every
    /// particle before them and with the walls.
    void add(std::size_t count, const double* x, const double* y, const double* z, const double* r);

    /// Particles added (their coordinations stay when take_particles() has
    /// moved their centres out).
    std::size_t size() const noexcept { return degree_.size(); }
    /// The particle-particle edges found since the last drop_edges(), sorted
    /// by (row, col).
    const std::vector<Edge>& edges() const noexcept { return edges_; }
    /// All particle-particle edges found, those dropped included.
    std::size_t edge_count() const noexcept { return dropped_edges_ + edges_.size(); }
    /// Forgets edges() (written out by a streaming run).
    void drop_edges() noexcept;
    /// The walls' edges for the particles added so far, each wall's in node
    /// order: the rows ContactGraph::build lists after the particles'.
    std::vector<Edge> wall_edges() const;
    /// Particles touching each wall, indexed by the Wall's value.
    WallCounts wall_counts() const noexcept;

    /// Streaming (issue 15): forgets the particles with ids below k, which
    /// no later particle can touch, and grid rows below `floor` (at or below
    /// every particle kept and to come). Their contact counts are final.
    void evict_before(std::size_t k, double floor);
    /// The first particle kept; the arrays below hold ids [kept_from, size).
    std::size_t kept_from() const noexcept { return x_.kept_from(); }
    /// origin pointers: x()[i] is particle i's x for kept_from() <= i < size().
    const double* x() const noexcept { return x_.origin(); }
    const double* y() const noexcept { return y_.origin(); }
    const double* z() const noexcept { return z_.origin(); }  ///< 3D only
    const double* r() const noexcept { return r_.origin(); }
    /// Particle-particle contacts of each particle kept, so far.
    const std::uint32_t* degree() const noexcept { return degree_.origin(); }

    /// The graph of the particles added: their edges, then each wall's in
    /// node order, as ContactGraph::build lists them. Its edges are gone
    /// from the finder afterwards. Only without drop_edges / evict_before.
    ContactGraph finish();
    /// The particles added, moved into `out` (x, y, z, r; its box is left
    /// as it is): a packing's only whole copy when the deposition keeps none
    /// (DepositionOptions::keep_particles).
    void take_particles(Packing& out);

private:
    struct Grids;
    void add_one(std::size_t i);

    Container box_;
    double eps_, neck_, reach_;
    using Doubles = SlidingVector<double, std::allocator<double>>;
    Doubles x_, y_, z_, r_;  // the particles, as added
    SlidingVector<std::uint32_t, std::allocator<std::uint32_t>> degree_;
    std::unique_ptr<Grids> grids_;
    std::vector<Edge> edges_;
    std::size_t dropped_edges_ = 0;
    std::vector<std::uint32_t> found_;
    std::vector<std::uint32_t> walls_[6];
};

}  // namespace pourpack::detail
