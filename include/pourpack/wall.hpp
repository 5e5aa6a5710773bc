// The walls of the container as first-class objects (as in voro++): each wall
// has an id, a name, the node it is in every matrix and file, and an inward
// normal. One encoding serves 2D and 3D boxes, the engines, the contact graph,
// validate, percolation and the pictures.
//
// Node order (SPEC sections 2 and 6), counted past the n particles:
//   2D: floor, left (x = 0), right (x = L), lid (y = H)             n+1..n+4
//   3D: floor, left (x = 0), right (x = L), front (y = 0),
//       back (y = W), lid (z = H)                                    n+1..n+6
// The vertical axis is the last one (y in 2D, z in 3D).
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace pourpack {

/// A wall of the box. The enumerator values are the same in 2D and 3D (front
/// and back exist only in 3D); the node a wall is in a file depends on the
/// dimension: see wall_offset().
enum class Wall : std::uint8_t { Floor = 0, Left = 1, Right = 2, Front = 3, Back = 4, Lid = 5 };

namespace detail {
inline constexpr std::array<Wall, 4> walls_2d{Wall::Floor, Wall::Left, Wall::Right, Wall::Lid};
inline constexpr std::array<Wall, 6> walls_3d{Wall::Floor, Wall::Left, Wall::Right, Wall::Front, Wall::Back, Wall::Lid};
}  // namespace detail

/// How many walls a box of dimension 2 or 3 has (4 or 6).
constexpr int wall_count(int dimension) noexcept { return 2 * dimension; }

/// The walls of a box of dimension 2 or 3, in node order.
constexpr std::span<const Wall> walls_of(int dimension) noexcept {
    if (dimension == 3) return detail::walls_3d;
    return detail::walls_2d;
}

/// The wall's node counted past the particles, 0-based: wall w of a packing of
/// n particles is node n + wall_offset(w) (0-based), n + wall_offset(w) + 1 in
/// the files.
constexpr int wall_offset(Wall w, int dimension) noexcept {
    return w == Wall::Lid ? wall_count(dimension) - 1 : static_cast<int>(w);
}

/// The wall at node offset k (0 <= k < wall_count(dimension)).
constexpr Wall wall_at(int k, int dimension) noexcept { return walls_of(dimension)[static_cast<std::size_t>(k)]; }

constexpr const char* wall_name(Wall w) noexcept {
    switch (w) {
        case Wall::Floor: return "floor";
        case Wall::Left: return "left";
        case Wall::Right: return "right";
        case Wall::Front: return "front";
        case Wall::Back: return "back";
        case Wall::Lid: return "lid";
    }
    return "?";
}

/// The coordinate axis the wall is perpendicular to: 0 for left and right, 1
/// for front and back, dimension - 1 (the vertical) for floor and lid.
constexpr int wall_axis(Wall w, int dimension) noexcept {
    switch (w) {
        case Wall::Left:
        case Wall::Right: return 0;
        case Wall::Front:
        case Wall::Back: return 1;
        case Wall::Floor:
        case Wall::Lid: return dimension - 1;
    }
    return 0;
}

/// Whether the wall lies at the upper end of its axis (x = L, y = W, the lid)
/// rather than at 0 (left, front, floor).
constexpr bool wall_at_upper_end(Wall w) noexcept { return w == Wall::Right || w == Wall::Back || w == Wall::Lid; }

/// Unit normal pointing into the box (the direction in which the wall pushes a
/// particle that touches it); components along x, y (and z); unused ones 0.
constexpr std::array<double, 3> inward_normal(Wall w, int dimension) noexcept {
    std::array<double, 3> n{0.0, 0.0, 0.0};
    n[static_cast<std::size_t>(wall_axis(w, dimension))] = wall_at_upper_end(w) ? -1.0 : 1.0;
    return n;
}

/// The engines' contact partners: a particle id >= 0, or a wall as a negative
/// number (one encoding, the same in every dimension).
constexpr std::int32_t wall_partner(Wall w) noexcept { return -1 - static_cast<std::int32_t>(w); }
constexpr bool is_wall_partner(std::int32_t partner) noexcept { return partner < 0; }
constexpr Wall partner_wall(std::int32_t partner) noexcept { return static_cast<Wall>(-1 - partner); }

}  // namespace pourpack
