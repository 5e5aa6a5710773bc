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
#include "pourpack/packing.hpp"

namespace pourpack::detail {

class ContactFinder {
public:
    /// Contacts within `eps` (contact radii for `neck`, contacts.hpp) among
    /// particles of radius <= rmax in `box`; `expected`: a guess of how many
    /// particles will come (0: unknown), which bounds the grid's columns as
    /// the deposition engines bound theirs.
    ContactFinder(const Container& box, double eps, double neck, double rmax, std::uint64_t expected);
    ~ContactFinder();
    ContactFinder(const ContactFinder&) = delete;
    ContactFinder& operator=(const ContactFinder&) = delete;

    /// The next `count` particles (z null in 2D): their contacts with every
    /// particle before them and with the walls.
    void add(std::size_t count, const double* x, const double* y, const double* z, const double* r);

    std::size_t size() const noexcept { return x_.size(); }
    /// The particle-particle edges so far, sorted by (row, col).
    const std::vector<Edge>& edges() const noexcept { return edges_; }

    /// The graph of the particles added: their edges, then each wall's in
    /// node order, as ContactGraph::build lists them. Its edges are gone
    /// from the finder afterwards.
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
    std::vector<double> x_, y_, z_, r_;  // the particles, as added
    std::unique_ptr<Grids> grids_;
    std::vector<Edge> edges_;
    std::vector<std::uint32_t> found_;
    std::vector<std::uint32_t> walls_[6];
};

}  // namespace pourpack::detail
