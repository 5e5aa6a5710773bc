// The directions a cluster can span the box in, one set for 2D and 3D.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "pourpack/wall.hpp"

namespace pourpack {

/// Vertical: floor to lid (the gravity axis: y in 2D, z in 3D). Horizontal:
/// left wall to right wall (x). Depth (3D only): front wall to back wall (y).
/// Along a periodic side axis (SPEC section 7) there are no walls: a cluster
/// spans that direction when it wraps around the box along it.
enum class SpanDirection : std::uint8_t { Vertical = 0, Horizontal = 1, Depth = 2 };

/// Number of SpanDirection values: the size of the arrays indexed by one.
inline constexpr std::size_t kSpanDirections = 3;

const char* direction_name(SpanDirection d) noexcept;  // "vertical", "horizontal", "depth"

/// The coordinate axis of the direction in a box of `dimension`: 0 for
/// horizontal, 1 for depth, dimension - 1 for vertical.
constexpr int direction_axis(SpanDirection d, int dimension) noexcept {
    switch (d) {
        case SpanDirection::Horizontal: return 0;
        case SpanDirection::Depth: return 1;
        case SpanDirection::Vertical: return dimension - 1;
    }
    return 0;
}

/// The two walls a cluster joins to span the direction (lower end first).
constexpr std::array<Wall, 2> direction_walls(SpanDirection d) noexcept {
    switch (d) {
        case SpanDirection::Horizontal: return {Wall::Left, Wall::Right};
        case SpanDirection::Depth: return {Wall::Front, Wall::Back};
        case SpanDirection::Vertical: return {Wall::Floor, Wall::Lid};
    }
    return {Wall::Floor, Wall::Lid};
}

/// Whether a box of `dimension` has the direction (depth: 3D only).
constexpr bool direction_exists(SpanDirection d, int dimension) noexcept {
    return d != SpanDirection::Depth || dimension == 3;
}

/// The direction of a name: "vertical", "horizontal", "depth", or an axis
/// name ("x": horizontal; "y": vertical in 2D, depth in 3D; "z": vertical,
/// 3D only). Nothing when the name is none of these, or is not a direction
/// of a box of `dimension`.
std::optional<SpanDirection> parse_direction(std::string_view name, int dimension) noexcept;

}  // namespace pourpack
