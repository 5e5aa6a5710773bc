// The figures of summary.json (packing_writer.hpp): n, top, packing
// fraction, contact counts and coordination statistics, from a whole packing
// and its graph, or accumulated while a streamed pour drops the particles
// deep in its pile (StreamedFigures), with the same values bit for bit.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "pourpack/container.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct PackingFigures {
    std::size_t n = 0;
    double top = 0.0;
    double packing_fraction = 0.0;
    std::size_t contacts = 0;  ///< particle-particle and wall edges: graph.edges().size()
    WallCounts walls{};        ///< graph.wall_contacts()
    CoordinationStats all, interior;
    friend bool operator==(const PackingFigures&, const PackingFigures&) = default;
};

/// The figures of a whole packing, its graph, and the interior zone (in Rmax).
PackingFigures packing_figures(const Packing& packing, const ContactGraph& graph, double zone);
/// The same from what a contact finder keeps instead of a graph: each
/// particle's coordination (particle-particle contacts, in id order), the
/// number of edges (walls' included) and the wall counts.
PackingFigures packing_figures(const Packing& packing, std::span<const std::uint32_t> coordination,
                               std::size_t contacts, const WallCounts& walls, double zone);

/// The same figures from particles handed over one by one: each arrives (in
/// id order) as it is placed and, once deep enough, is finalised (in id
/// order) and forgotten; finish() gets the rest. Memory does not grow with
/// the particles finalised (but for a short list of ones near a wall).
class StreamedFigures {
public:
    /// box, zone (units of Rmax), the size distribution's rmin and rmax
    /// (every radius lies in [rmin, rmax]).
    StreamedFigures(const Container& box, double zone, double rmin, double rmax);
    /// Each particle as it is placed, in id order (c: centre, dimension
    /// coordinates; r radius).
    void arrive(const double* c, double r);
    /// The lowest particle not yet finalised is final, f its coordination
    /// (particle-particle contacts). Precondition: can_finalise(c, r) was true.
    void finalise(const double* c, double r, std::uint32_t f);
    /// Whether a particle may be finalised as far as the figures are
    /// concerned: its top is below a lower bound of the final lowest surface
    /// by zone * rmax.
    bool can_finalise(const double* c, double r) const noexcept;
    /// The figures, given the particles never finalised (the ids after the
    /// finalised ones: centres along each axis, z null in 2D, radii,
    /// coordinations), the contact count and the wall counts.
    PackingFigures finish(std::size_t count, const double* x, const double* y, const double* z, const double* r,
                          const std::uint32_t* f, std::size_t contacts, const WallCounts& walls);

    std::size_t finalised() const noexcept { return finalised_; }
    /// Particles arrived so far.
    std::size_t arrived() const noexcept { return n_; }
    std::size_t side_list() const noexcept { return pending_.size(); }
    /// The lower bound of the final lowest surface in use now (-inf: none).
    double surface_bound() const noexcept { return bound_; }
    /// The fine sub-cells' bound alone, without the candidate layouts' (for
    /// comparisons; call before the first arrival).
    void disable_layout_bound() noexcept { layouts_on_ = false; }

private:
    struct Tally {  // coordination_stats' figures, order-free
        std::size_t count = 0;
        double sum = 0.0;
        std::uint32_t min = std::numeric_limits<std::uint32_t>::max(), max = 0;
        void add(std::uint32_t f) noexcept;
        CoordinationStats stats() const noexcept;
    };
    struct Pending {
        double c[3];
        std::uint32_t f;
    };
    // Running maxima of height + r over cells of the base, their minimum
    // `low` and how many cells equal it (-inf while one is empty).
    struct Maxima {
        std::vector<double> top;
        double low = -std::numeric_limits<double>::infinity();
        std::size_t at_low = 0;
        void reset(std::size_t cells);
        void raise(std::size_t k, double t);
    };
    // One candidate final column layout (top_surface's), tracked from some
    // arrival on.
    struct Layout {
        double fit[2] = {1.0, 1.0}, side[2] = {1.0, 1.0};
        Maxima columns;
    };
    void set_up_cells(double d);
    void update_layouts();
    double band_hi() const noexcept { return zone_ * std::max(rmax_, max_radius_); }

    Container box_;
    double zone_, rmin_, rmax_;
    std::size_t n_ = 0, finalised_ = 0;
    double top_ = 0.0, sum_ = 0.0, max_radius_ = 0.0;
    Tally all_, interior_;
    std::vector<Pending> pending_;  // finalised, neither surely interior nor surely not
    // Fine sub-cells of the base (empty: too many, no bound from them).
    std::size_t cell_count_[2] = {1, 1};
    double cell_from_[2] = {0.0, 0.0}, cell_side_[2] = {1.0, 1.0};
    Maxima cells_;
    bool cells_set_ = false;
    // Every candidate final layout when not empty (then layouts_radius_ is
    // the largest radius they were chosen for), else none.
    std::vector<Layout> layouts_;
    double layouts_radius_ = 0.0;
    bool layouts_on_ = true;
    double bound_ = -std::numeric_limits<double>::infinity();  // max(cells_.low, the layouts' lowest)
};

}  // namespace pourpack
