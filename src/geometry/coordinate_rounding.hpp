// The engines decide contacts with an absolute tolerance, 1e-10 * Rmax. A
// position is rounded to the spacing of doubles at its magnitude (its ulp),
// and in a tall column that spacing outgrows the tolerance: at a height of
// 2^19 Rmax one ulp is already 1.2e-10 Rmax. Then no tangency computed there
// is recognised as one, and a rolling particle keeps meeting the supports it
// stands on (a pour of 10^9 discs of R = 1, 2000 wide, slowed from 1 M to
// 6 k discs a second at a height of 4.7e5). So the tolerance is raised, for
// the rest of a pour, to a few ulps of the highest coordinate a particle can
// reach; below 2^15 Rmax it stays exactly 1e-10 Rmax, and so do the packings.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pourpack::detail {

/// Eight spacings of doubles at |x|: a bound on the rounding of a position
/// computed there (a centre from a support's centre plus a contact vector,
/// then a distance from two such centres: a few ulps).
/// (The next double above a >= 0 is the one whose bits are one more: what
/// std::nextafter(a, inf) gives, without its library call on every insert.)
inline double rounding_margin(double x) noexcept {
    const double a = std::abs(x);
    const double next = std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) + 1);
    return 8.0 * (next - a);
}

/// The tolerance `tol` raised, if need be, for coordinates up to `top`
/// (never lowered: a pour's tolerance only grows with its column).
inline double tolerance_for_height(double tol, double top) noexcept {
    return std::isfinite(top) ? std::max(tol, rounding_margin(top)) : tol;
}

}  // namespace pourpack::detail
