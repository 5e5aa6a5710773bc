// Private helper of the .vtp writer: bytes encoded as base64 (RFC 4648, with
// '=' padding) straight into an AtomicFile's buffer. VTK's appended base64
// data encodes each block (an array's byte-count header, then its bytes) on
// its own, padded: one begin()/end() pair per block.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "io/atomic_file.hpp"

namespace pourpack::io::detail {

/// Characters of the base64 text of `bytes` bytes, padding included.
constexpr std::uint64_t base64_size(std::uint64_t bytes) noexcept { return 4 * ((bytes + 2) / 3); }

class Base64Stream {
public:
    explicit Base64Stream(AtomicFile& out) : out_(out) {}

    /// Appends `size` bytes of the current block.
    void write(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        while (size > 0) {
            const std::size_t take = size < kRaw - used_ ? size : kRaw - used_;
            std::memcpy(raw_ + used_, p, take);
            used_ += take;
            p += take;
            size -= take;
            if (used_ == kRaw) encode(false);
        }
    }
    template <class T>
    void value(T v) {
        if (used_ + sizeof(T) <= kRaw) {  // the common case, without the loop
            std::memcpy(raw_ + used_, &v, sizeof(T));
            used_ += sizeof(T);
            if (used_ == kRaw) encode(false);
            return;
        }
        write(&v, sizeof(T));
    }
    /// Ends the block: encodes what is left, padded with '='.
    void end() { encode(true); }

private:
    static constexpr std::size_t kRaw = 3 * 16384;  // a multiple of 3: no padding inside a block

    void encode(bool last) {
        static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const std::size_t whole = used_ / 3 * 3;
        char* o = out_.reserve(base64_size(used_));
        std::size_t k = 0;
        for (std::size_t i = 0; i < whole; i += 3) {
            const std::uint32_t v = (std::uint32_t{raw_[i]} << 16) | (std::uint32_t{raw_[i + 1]} << 8) | raw_[i + 2];
            o[k++] = kAlphabet[v >> 18];
            o[k++] = kAlphabet[(v >> 12) & 63];
            o[k++] = kAlphabet[(v >> 6) & 63];
            o[k++] = kAlphabet[v & 63];
        }
        const std::size_t rest = used_ - whole;
        if (rest > 0 && last) {
            const std::uint32_t v = (std::uint32_t{raw_[whole]} << 16) | (rest == 2 ? std::uint32_t{raw_[whole + 1]} << 8 : 0u);
            o[k++] = kAlphabet[v >> 18];
            o[k++] = kAlphabet[(v >> 12) & 63];
            o[k++] = rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
            o[k++] = '=';
            used_ = 0;
        } else {
            std::memmove(raw_, raw_ + whole, rest);
            used_ = rest;
        }
        out_.advance(k);
    }

    AtomicFile& out_;
    unsigned char raw_[kRaw];
    std::size_t used_ = 0;
};

}  // namespace pourpack::io::detail
