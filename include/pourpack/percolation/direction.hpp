// The directions a cluster can span the box in.
#pragma once

#include <cstdint>

namespace pourpack {

/// Vertical: floor to lid. Horizontal: left wall to right wall.
enum class SpanDirection : std::uint8_t { Vertical = 0, Horizontal = 1 };

const char* direction_name(SpanDirection d) noexcept;  // "vertical", "horizontal"

}  // namespace pourpack
