// Minimal 3D vector algebra for the sphere geometry kernels (the 3D
// counterpart of vec2.hpp).
#pragma once

#include <cmath>

namespace pourpack::detail {

struct Vec3 {
    double x;
    double y;
    double z;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) noexcept { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
constexpr double dot(Vec3 a, Vec3 b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(Vec3 a) noexcept { return dot(a, a); }
inline double norm(Vec3 a) noexcept { return std::sqrt(norm2(a)); }
/// a / |a|; the zero vector stays zero.
inline Vec3 normalized(Vec3 a) noexcept {
    const double n = norm(a);
    return n > 0.0 ? (1.0 / n) * a : a;
}
/// Component i (0: x, 1: y, 2: z).
constexpr double component(Vec3 a, int i) noexcept { return i == 0 ? a.x : (i == 1 ? a.y : a.z); }

}  // namespace pourpack::detail
