// printf("%.17g", v) into a buffer, fast: the text of every coordinate in
// particles.csv (17 significant digits always read back bitwise equal).
// std::to_chars(general, 17) gives the same text but takes ~800
// instructions a number in libstdc++ (it formats 17 digits by the long
// path), more than the deposition of the particle; this writes the
// correctly rounded digits from one 128-bit product instead. Values of
// magnitude in [1e-4, 1e17), the fixed-point form of %g, take that path;
// every other value (zero, tiny, huge, non-finite) is given to to_chars.
// Tested against snprintf on millions of values (test_write_17g.cpp).
#pragma once

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace pourpack::io::detail {

__extension__ typedef unsigned __int128 Uint128;  // a GCC and Clang extension

/// Writes %.17g of v at out (room for 32 bytes), returns the end.
inline char* write_17g(char* out, double v) noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    const auto biased = static_cast<int>((bits >> 52) & 0x7FF);
    const std::uint64_t frac = bits & ((std::uint64_t{1} << 52) - 1);
    auto slow = [&] { return std::to_chars(out, out + 32, v, std::chars_format::general, 17).ptr; };
    if (biased == 0 || biased == 0x7FF) return slow();  // zero, subnormal, inf, nan
    const std::uint64_t m = frac | (std::uint64_t{1} << 52);
    const int q = biased - 1075;  // |v| = m 2^q, 2^52 <= m < 2^53
    // X = floor(log10 |v|), estimated from the binary exponent (52 + q) and
    // corrected by the digit count of N = round(|v| 10^(16 - X)).
    int x = static_cast<int>(static_cast<double>(52 + q) * 0.30102999566398120 + (52 + q < 0 ? -1.0 : 0.0));
    // Powers of ten (exact from 10^0; the negative ones nearly): the
    // estimate is X or X - 1, and one comparison settles most of those.
    static constexpr double kTen[22] = {1e-4, 1e-3, 1e-2, 1e-1, 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,
                                        1e7,  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17};
    if (x >= -5 && x <= 16 && std::abs(v) >= kTen[x + 5]) ++x;
    constexpr std::uint64_t kLow = 10000000000000000ULL;  // 10^16
    constexpr std::uint64_t kHigh = 10 * kLow;            // 10^17
    std::uint64_t n = 0;
    for (int attempt = 0;; ++attempt) {
        if (attempt == 3 || x < -4 || x > 16) return slow();
        const int s = 16 - x;  // 0 <= s <= 20: 5^s < 2^47
        static constexpr std::uint64_t kFive[21] = {1ULL,
                                                    5ULL,
                                                    25ULL,
                                                    125ULL,
                                                    625ULL,
                                                    3125ULL,
                                                    15625ULL,
                                                    78125ULL,
                                                    390625ULL,
                                                    1953125ULL,
                                                    9765625ULL,
                                                    48828125ULL,
                                                    244140625ULL,
                                                    1220703125ULL,
                                                    6103515625ULL,
                                                    30517578125ULL,
                                                    152587890625ULL,
                                                    762939453125ULL,
                                                    3814697265625ULL,
                                                    19073486328125ULL,
                                                    95367431640625ULL};
        const std::uint64_t five = kFive[s];
        // |v| 10^s = m 5^s 2^(q + s), m 5^s < 2^100.
        const Uint128 p = static_cast<Uint128>(m) * five;
        const int t = q + s;
        if (t >= 0) {
            if (t > 10) {  // far too large: the estimate of X was low
                ++x;
                continue;
            }
            const Uint128 w = p << t;
            if (w >= kHigh) {
                ++x;
                continue;
            }
            n = static_cast<std::uint64_t>(w);
        } else {
            const int k = -t;
            if (k >= 120) return slow();
            const Uint128 whole = p >> k;
            const Uint128 rest = p - (whole << k);
            const Uint128 half = static_cast<Uint128>(1) << (k - 1);
            Uint128 w = whole;
            if (rest > half || (rest == half && (whole & 1) != 0)) ++w;  // to nearest, ties to even
            if (w > kHigh || (whole >= kHigh)) {
                ++x;
                continue;
            }
            n = static_cast<std::uint64_t>(w);
        }
        if (n < kLow) {
            --x;
            continue;
        }
        break;
    }
    if (n == kHigh) n = kLow, ++x;  // rounded up to the next power of ten
    if (x > 16) return slow();
    // The 17 digits of n, then %f with 16 - x decimals, trailing zeros cut.
    char d[17];
    {
        // Two digits at a time, from the right: 8 + 8 + 1.
        static constexpr char kPairs[] =
            "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
            "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
            "8081828384858687888990919293949596979899";
        std::uint64_t hi = n / 100000000, lo = n % 100000000;
        for (int k = 16; k > 8; k -= 2, lo /= 100) std::memcpy(d + k - 1, kPairs + 2 * (lo % 100), 2);
        for (int k = 8; k > 0; k -= 2, hi /= 100) std::memcpy(d + k - 1, kPairs + 2 * (hi % 100), 2);
        d[0] = static_cast<char>('0' + hi);
    }
    int last = 16;
    while (last > 0 && d[last] == '0') --last;  // d[0] != '0'
    char* o = out;
    if (bits >> 63) *o++ = '-';
    if (x >= 0) {
        std::memcpy(o, d, static_cast<std::size_t>(x + 1));
        o += x + 1;
        if (last > x) {
            *o++ = '.';
            std::memcpy(o, d + x + 1, static_cast<std::size_t>(last - x));
            o += last - x;
        }
    } else {
        *o++ = '0';
        *o++ = '.';
        for (int k = -1; k > x; --k) *o++ = '0';
        std::memcpy(o, d, static_cast<std::size_t>(last + 1));
        o += last + 1;
    }
    return o;
}

}  // namespace pourpack::io::detail
