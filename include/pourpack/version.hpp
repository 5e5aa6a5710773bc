#pragma once

namespace pourpack {
inline constexpr const char* version = "0.1.0";
}
