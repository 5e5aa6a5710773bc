// Private helpers of the percolation sources: unbiased bounded integers and
// Fisher-Yates shuffles from raw SplitMix64 words, so that a seed gives the
// same occupation orders with every compiler and standard library (no
// std::uniform_int_distribution, no std::shuffle).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "pourpack/random.hpp"

namespace pourpack::percolation_detail {

/// High and low 64-bit halves of a * b, written out in 32-bit pieces (no
/// __int128, which -Wpedantic rejects).
constexpr void mul_64x64(std::uint64_t a, std::uint64_t b, std::uint64_t& hi, std::uint64_t& lo) noexcept {
    const std::uint64_t a_lo = a & 0xFFFFFFFFULL, a_hi = a >> 32;
    const std::uint64_t b_lo = b & 0xFFFFFFFFULL, b_hi = b >> 32;
    const std::uint64_t ll = a_lo * b_lo;
    const std::uint64_t lh = a_lo * b_hi;
    const std::uint64_t hl = a_hi * b_lo;
    const std::uint64_t hh = a_hi * b_hi;
    const std::uint64_t mid = (ll >> 32) + (lh & 0xFFFFFFFFULL) + (hl & 0xFFFFFFFFULL);
    lo = (mid << 32) | (ll & 0xFFFFFFFFULL);
    hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
}

/// Uniform integer in [0, bound), bound >= 1, exactly unbiased: Lemire's
/// multiply-and-reject (ACM TOMACS 2019). The high word of x * bound is the
/// candidate; the low word tells whether x fell in the short, rejected tail.
inline std::uint64_t bounded(SplitMix64& rng, std::uint64_t bound) noexcept {
    std::uint64_t hi = 0, lo = 0;
    mul_64x64(rng.next(), bound, hi, lo);
    if (lo < bound) {
        const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
        while (lo < threshold) mul_64x64(rng.next(), bound, hi, lo);
    }
    return hi;
}

/// Fisher-Yates (Durstenfeld): every permutation equally likely.
template <class T>
void shuffle(std::vector<T>& v, SplitMix64& rng) noexcept {
    for (std::size_t i = v.size(); i > 1; --i) {
        const auto j = static_cast<std::size_t>(bounded(rng, i));
        std::swap(v[i - 1], v[j]);
    }
}

}  // namespace pourpack::percolation_detail
