// The contact graph of a packing: which discs touch which discs and walls,
// within an absolute gap eps (SPEC section 2). Built from the final geometry
// alone, with a uniform cell grid: O(n).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "pourpack/container.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// The contact radius of a disc of radius r in a packing with a set overlap
/// (SPEC section 2): two discs touch at D = rho_i + rho_j, rho = sqrt(r^2 -
/// neck^2), so that they share a neck of half-width `neck` (the radius of the
/// particles of the percolating medium). neck = 0 gives hard discs. Walls
/// always meet a disc at its full radius.
inline double contact_radius(double r, double neck) noexcept {
    return neck > 0.0 ? std::sqrt((r - neck) * (r + neck)) : r;
}

/// One contact between two nodes, 0-based: discs are 0..n-1 in placement
/// order, wall w is n + wall_offset(w, dimension) (wall.hpp). Always row >
/// col, so a wall contact has the wall as its row; as in the Matrix Market
/// file (which adds 1 to both).
/// A count per wall, indexed by static_cast<int>(Wall).
using WallCounts = std::array<std::size_t, 6>;

struct Edge {
    std::uint32_t row;
    std::uint32_t col;
    friend bool operator==(const Edge&, const Edge&) = default;
};

class ContactGraph {
public:
    ContactGraph() = default;
    /// The one constructor for edges from anywhere (files, other programs):
    /// sorts them and checks each, throwing InputError naming the first bad
    /// one (1-based, as in the files): row > col, both below the node count
    /// discs + wall_count(dimension), no wall-wall pair, no repeated pair.
    ContactGraph(std::size_t discs, std::vector<Edge> edges, int dimension = 2);

    /// Every pair within rho_i + rho_j + eps (rho = contact_radius(r, neck);
    /// r for hard discs), and every disc within r_i + eps of a wall (the lid
    /// only when the box has one). Sorted by (row, col).
    static ContactGraph build(const Packing& packing, double eps, double neck = 0.0);

    std::size_t discs() const noexcept { return discs_; }
    int dimension() const noexcept { return dimension_; }
    std::size_t nodes() const noexcept { return discs_ + static_cast<std::size_t>(wall_count(dimension_)); }
    /// The 0-based node of wall w.
    std::uint32_t wall_node(Wall w) const noexcept {
        return static_cast<std::uint32_t>(discs_ + static_cast<std::size_t>(wall_offset(w, dimension_)));
    }
    /// The wall that node `node` (>= discs()) is.
    Wall wall_of_node(std::uint32_t node) const noexcept {
        return wall_at(static_cast<int>(node - discs_), dimension_);
    }
    const std::vector<Edge>& edges() const noexcept { return edges_; }

    /// Disc-disc contacts of each disc (the paper's f_i), size n.
    std::vector<std::uint32_t> coordination() const;
    /// Number of discs touching each wall, indexed by the Wall's value
    /// (walls the box does not have count 0).
    WallCounts wall_contacts() const;

private:
    std::size_t discs_ = 0;
    int dimension_ = 2;
    std::vector<Edge> edges_;
};

}  // namespace pourpack
