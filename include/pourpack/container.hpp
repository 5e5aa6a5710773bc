// The container: an L x H box with its origin at the bottom-left corner, and
// its four walls as first-class objects with their own node ids.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace pourpack {

/// The four walls. In every matrix and file, disc i (1-based, placement order)
/// is node i and wall w is node n + 1 + index(w): floor n+1, left n+2,
/// right n+3, lid n+4 (SPEC section 2). Internally (0-based) wall w is node
/// n + index(w).
enum class Wall : std::uint8_t { Floor = 0, Left = 1, Right = 2, Lid = 3 };

inline constexpr std::array<Wall, 4> all_walls{Wall::Floor, Wall::Left, Wall::Right, Wall::Lid};

constexpr int wall_index(Wall w) noexcept { return static_cast<int>(w); }

constexpr const char* wall_name(Wall w) noexcept {
    switch (w) {
        case Wall::Floor: return "floor";
        case Wall::Left: return "left";
        case Wall::Right: return "right";
        case Wall::Lid: return "lid";
    }
    return "?";
}

/// A 2D box [0, width] x [0, height]. An open top is height = +infinity
/// (a run with a disc count and no height).
struct Container {
    double width = 512.0;
    double height = 512.0;

    bool has_lid() const noexcept { return height < std::numeric_limits<double>::infinity(); }

    /// Gap between a disc (centre x, y, radius r) and wall w: the wall's
    /// distance to the centre minus r. Negative means the disc crosses it.
    /// An open top is infinitely far away.
    double gap(Wall w, double x, double y, double r) const noexcept {
        switch (w) {
            case Wall::Floor: return y - r;
            case Wall::Left: return x - r;
            case Wall::Right: return width - x - r;
            case Wall::Lid: return height - y - r;
        }
        return 0.0;
    }

    /// Unit normal of wall w pointing into the box (the direction in which the
    /// wall pushes a disc that touches it).
    static constexpr std::array<double, 2> inward_normal(Wall w) noexcept {
        switch (w) {
            case Wall::Floor: return {0.0, 1.0};
            case Wall::Left: return {1.0, 0.0};
            case Wall::Right: return {-1.0, 0.0};
            case Wall::Lid: return {0.0, -1.0};
        }
        return {0.0, 0.0};
    }
};

}  // namespace pourpack
