// Coordination statistics away from the boundaries. The walls and the rough
// top surface lower a disc's coordination number; the paper (after its ref.
// [7]) excludes a zone of width 4 Rmax next to them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// Which discs lie in the interior: centre farther than zone * Rmax from the
/// side walls and the floor, and at least zone * Rmax below the top surface.
/// The top surface at abscissa x is the lowest disc top (y + r) among the
/// columns of width 2 Rmax within zone * Rmax of x, so a dip in a rough
/// surface counts as surface. With a lid the lid bounds it too.
std::vector<std::uint8_t> interior_mask(const Packing& packing, double zone);

/// The lowest point of the top surface: the minimum over columns of width
/// 2 Rmax of the highest disc top in the column (and the lid, if lower).
double lowest_surface(const Packing& packing);

/// Particles as arrays of centre coordinates along each axis (x, y, and z in
/// 3D; coord[2] unused in 2D) and radii: a packing's, or a part of one.
struct ParticleArrays {
    std::size_t count = 0;
    std::array<const double*, 3> coord{};
    const double* r = nullptr;
    static ParticleArrays of(const Packing& packing) noexcept;
};

/// The top surface sampled in columns over the base (x in 2D; x and y in
/// 3D): the highest particle top (height + r) whose centre lies in each
/// column, 0 for an empty column. The layout, columns of side >= 2
/// max_radius (fewer when the base is narrower, at most 4 n + 16 of them),
/// depends on the packing's largest radius and particle count alone.
struct TopSurface {
    std::array<std::size_t, 2> count{1, 1};
    std::array<double, 2> side{1.0, 1.0};
    std::vector<double> height;
    /// The column along base axis a of coordinate v.
    std::size_t along(int a, double v) const noexcept;
    double at(std::size_t cx, std::size_t cy) const noexcept { return height[cy * count[0] + cx]; }
    double lowest() const noexcept;
};

/// The surface of a packing of n particles whose largest radius is
/// max_radius, with the column heights of `particles` (all of them, or a set
/// that holds the top of every column).
TopSurface top_surface(const Container& box, double max_radius, std::size_t n, const ParticleArrays& particles);

/// Whether a centre c lies within `band` of the floor, the lid or a side
/// wall (periodic sides have none).
bool near_wall(const Container& box, double band, const double* c) noexcept;

/// interior_mask's test of one particle, with band = zone * Rmax and the
/// packing's surface.
class InteriorTest {
public:
    InteriorTest(const Container& box, double band, const TopSurface& surface);
    bool operator()(const double* c);

private:
    void columns(int a, double v, std::vector<std::size_t>& out) const;
    const Container& box_;
    double band_;
    const TopSurface& surface_;
    double lowest_;
    std::vector<std::size_t> cxs_, cys_;
};

struct CoordinationStats {
    std::size_t count = 0;  ///< discs counted
    double mean = 0.0;
    std::uint32_t min = 0;
    std::uint32_t max = 0;
    friend bool operator==(const CoordinationStats&, const CoordinationStats&) = default;
};

/// Statistics of f_i (disc-disc contacts) over the discs with mask[i] != 0,
/// or over all discs when mask is empty.
CoordinationStats coordination_stats(std::span<const std::uint32_t> f, const std::vector<std::uint8_t>& mask);

}  // namespace pourpack
