// Portable random numbers: the same seed gives the same draws with every
// compiler and standard library, because every conversion from raw 64-bit
// words to numbers is written here (no std::*_distribution).
#pragma once

#include <cstdint>

namespace pourpack {

/// SplitMix64 (Steele, Lea, Flood 2014): a tiny, full-period 64-bit generator.
/// Used directly as the per-attempt stream and to derive seeds.
class SplitMix64 {
public:
    explicit constexpr SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}

    constexpr std::uint64_t next() noexcept {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    /// Uniform double in [0, 1): the top 53 bits of one draw.
    constexpr double uniform() noexcept { return to_unit(next()); }

    /// Fair coin.
    constexpr bool coin() noexcept { return (next() >> 63) != 0; }

    /// The top 53 bits of a raw word as a double in [0, 1).
    static constexpr double to_unit(std::uint64_t raw) noexcept {
        return static_cast<double>(raw >> 11) * 0x1.0p-53;
    }

private:
    std::uint64_t state_;
};

/// A seed for stream `index` of master seed `seed`: statistically independent
/// streams for deposition attempts and ensemble runs, whatever order or thread
/// they are computed on.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) noexcept {
    SplitMix64 a(seed ^ 0x6A09E667F3BCC909ULL);
    const std::uint64_t s = a.next();
    SplitMix64 b(s + index * 0xD1B54A32D192ED03ULL);
    b.next();
    return b.next();
}

}  // namespace pourpack
