// The reading side of .npy shared by the whole-file readers (npy.cpp) and the
// streamed readers of validate_streamed (packing_file_stream.cpp): little-endian
// loads, the input file, the strict header parser and its checks, and the
// checks of a row of contacts.npy, with their messages. Private to the io/
// sources.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"

namespace pourpack::io::detail {

inline constexpr std::string_view kMagic{"\x93NUMPY", 6};
/// The data are read this many bytes at a time (at least a row).
inline constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

// Little-endian loads: on a little-endian host a plain memcpy, elsewhere the
// bytes are swapped.
inline std::uint64_t load_u64(const unsigned char* in) noexcept {
    std::uint64_t v = 0;
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(&v, in, 8);
    } else {
        for (int k = 0; k < 8; ++k) v |= std::uint64_t{in[k]} << (8 * k);
    }
    return v;
}
inline std::uint32_t load_u32(const unsigned char* in) noexcept {
    std::uint32_t v = 0;
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(&v, in, 4);
    } else {
        for (int k = 0; k < 4; ++k) v |= std::uint32_t{in[k]} << (8 * k);
    }
    return v;
}
inline double load_double(const unsigned char* in) noexcept { return std::bit_cast<double>(load_u64(in)); }

/// Throws InputError("<path>: <what>").
[[noreturn]] void malformed(const std::string& path, const std::string& what);

/// A binary input file with its size (when it is a regular file).
class InputFile {
public:
    /// Throws InputError("cannot read '<path>': <reason>"), also for a directory.
    explicit InputFile(const std::string& path);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    /// Reads up to `size` bytes; returns how many (fewer only at the end).
    std::size_t read(void* data, std::size_t size);
    bool at_end();
    bool regular() const noexcept { return regular_; }
    std::uint64_t size() const noexcept { return size_; }
    const std::string& path() const noexcept { return path_; }

private:
    [[noreturn]] void fail(int error_number);

    std::string path_;
    std::FILE* file_ = nullptr;
    bool regular_ = false;
    std::uint64_t size_ = 0;
};

struct Header {
    std::string descr;
    bool fortran_order = false;
    std::vector<std::uint64_t> shape;
    std::uint64_t data_offset = 0;
};

/// Reads the magic, the version (1.0, or 2.0) and the header dict, strictly:
/// exactly the keys 'descr', 'fortran_order' and 'shape'. Leaves `in` at the
/// data.
Header read_header(InputFile& in);

/// Checks dtype, order and a shape (rows, cols); returns rows.
std::uint64_t check_header(const std::string& path, const Header& h, std::initializer_list<std::string_view> dtypes,
                           const char* dtype_text, std::uint64_t cols);

/// Checks row `at` (1-based) of contacts.npy, the two 32-bit node numbers at
/// `data` (signed for '<i4'), of a graph of `nodes` nodes, the first `discs`
/// of them particles; returns it as row > col, 0-based. Throws InputError.
Edge contact_row(const std::string& path, std::uint64_t at, const unsigned char* data, bool is_signed,
                 std::uint64_t discs, std::uint64_t nodes);

}  // namespace pourpack::io::detail
