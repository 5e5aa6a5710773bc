// The stability rule of SPEC section 1, step 4, shared by both engines and by
// validate because it is the definition of "at rest", not an implementation
// detail. A disc is at rest under gravity when the upward direction lies in
// the cone spanned by two of its contact normals (frictionless equilibrium),
// or when it touches the floor.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>

namespace pourpack::detail {

/// A contact normal: unit-length (or any positive length) vector from the
/// contact partner towards the disc's centre.
struct Normal {
    double x;
    double y;
};

/// True when up = (0, 1) = a*n1 + b*n2 with a, b >= -tol (scaled by the
/// normals' lengths). Parallel normals only qualify when one of them points
/// straight up.
inline bool up_in_cone(Normal n1, Normal n2, double tol = 0.0) noexcept {
    const double c = n1.x * n2.y - n1.y * n2.x;  // cross(n1, n2)
    if (c == 0.0) return (n1.x == 0.0 && n1.y > 0.0) || (n2.x == 0.0 && n2.y > 0.0);
    // Cramer: a = cross(up, n2) / c, b = cross(n1, up) / c.
    if (tol == 0.0) {
        // Only the signs matter, and x / c has the sign of x * c: no division
        // (the deposition's case, once per pair of contacts).
        const double sa = -n2.x * c;
        const double sb = n1.x * c;
        return sa >= 0.0 && sb >= 0.0 && (sa > 0.0 || sb > 0.0);
    }
    const double a = -n2.x / c;
    const double b = n1.x / c;
    return a >= -tol && b >= -tol && (a > 0.0 || b > 0.0);
}

/// True when some pair of the given normals holds the disc up. A lone contact
/// never does (a disc exactly on top of another is an unstable equilibrium);
/// the floor, stable on its own, is the caller's to test.
inline bool is_supported(const Normal* normals, std::size_t count, double tol = 0.0) noexcept {
    for (std::size_t i = 0; i < count; ++i) {
        for (std::size_t j = i + 1; j < count; ++j)
            if (up_in_cone(normals[i], normals[j], tol)) return true;
    }
    return false;
}

/// The cosine of a rolling angle in degrees, as the engines and validate
/// take it: above 1 (no unit normal reaches it) for 0, no rolling friction.
inline double rolling_cosine(double degrees) noexcept {
    return degrees > 0.0 ? std::cos(degrees * std::numbers::pi / 180.0) : 2.0;
}

/// Rolling friction (issue 16; Bratberg, Radjai and Hansen, Phys. Rev. E 66,
/// 031303, 2002), with rolling angle theta > 0: a disc also rests where up
/// lies within theta of the cone of its contact normals (every other case
/// moves it along a path steeper than theta). Outside the cone the nearest
/// direction of a 2D cone is one of its edges, which are normals, so this is
/// "some normal within theta of up": n.y >= cos(theta) |n| - tol.
inline bool within_rolling_angle(const Normal* normals, std::size_t count, double cos_theta,
                                 double tol = 0.0) noexcept {
    for (std::size_t i = 0; i < count; ++i)
        if (normals[i].y >= cos_theta * std::hypot(normals[i].x, normals[i].y) - tol) return true;
    return false;
}

}  // namespace pourpack::detail
