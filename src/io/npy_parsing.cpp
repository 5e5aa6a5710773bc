// The reading side of .npy shared by npy.cpp and packing_file_stream.cpp
// (npy_parsing.hpp).

#include "io/npy_parsing.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"

namespace pourpack::io::detail {

void malformed(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

// ---------------------------------------------------------------- InputFile

InputFile::InputFile(const std::string& path) : path_(path) {
    errno = 0;
    file_ = std::fopen(path.c_str(), "rb");
    if (file_ == nullptr) fail(errno);
    struct stat st {};
    if (::fstat(::fileno(file_), &st) != 0) fail(errno);
    if (S_ISDIR(st.st_mode)) fail(EISDIR);
    if (S_ISREG(st.st_mode)) {
        regular_ = true;
        size_ = static_cast<std::uint64_t>(st.st_size);
    }
}

InputFile::~InputFile() {
    if (file_ != nullptr) std::fclose(file_);
}

std::size_t InputFile::read(void* data, std::size_t size) {
    errno = 0;
    const std::size_t got = std::fread(data, 1, size, file_);
    if (got < size && std::ferror(file_) != 0) fail(errno);
    return got;
}

bool InputFile::at_end() {
    unsigned char c;
    return read(&c, 1) == 0;
}

void InputFile::fail(int error_number) {
    throw InputError("cannot read '" + path_ + "': " +
                     std::generic_category().message(error_number != 0 ? error_number : EIO));
}

// ---------------------------------------------------------------- header

namespace {

/// A strict parser of the header dict: a Python literal of exactly the keys
/// 'descr' (a string), 'fortran_order' (True/False) and 'shape' (a tuple of
/// non-negative integers), in any order, followed only by spaces and '\n'.
class DictParser {
public:
    DictParser(const std::string& path, std::string_view text) : path_(path), text_(text) {}

    Header parse() {
        Header h;
        bool have_descr = false, have_order = false, have_shape = false;
        skip_blanks();
        expect('{');
        for (;;) {
            skip_blanks();
            if (peek() == '}') break;
            const std::string key = string_literal();
            skip_blanks();
            expect(':');
            skip_blanks();
            if (key == "descr") {
                if (have_descr) fail("key 'descr' appears twice");
                have_descr = true;
                h.descr = string_literal();
            } else if (key == "fortran_order") {
                if (have_order) fail("key 'fortran_order' appears twice");
                have_order = true;
                h.fortran_order = boolean();
            } else if (key == "shape") {
                if (have_shape) fail("key 'shape' appears twice");
                have_shape = true;
                h.shape = tuple();
            } else {
                fail("unexpected key " + quote(key) + " (expected descr, fortran_order, shape)");
            }
            skip_blanks();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() != '}') fail("expected ',' or '}' after the value of " + quote(key));
        }
        ++pos_;  // '}'
        if (!have_descr) fail("key 'descr' is missing");
        if (!have_order) fail("key 'fortran_order' is missing");
        if (!have_shape) fail("key 'shape' is missing");
        // The padding: spaces, then the final '\n' (the caller checked it).
        for (; pos_ < text_.size(); ++pos_)
            if (text_[pos_] != ' ' && text_[pos_] != '\n' && text_[pos_] != '\t')
                fail("unexpected text after the header dict");
        return h;
    }

private:
    [[noreturn]] void fail(const std::string& what) { malformed(path_, "malformed .npy header: " + what); }

    char peek() const noexcept { return pos_ < text_.size() ? text_[pos_] : '\0'; }
    void skip_blanks() noexcept {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    std::string string_literal() {
        const char quote = peek();
        if (quote != '\'' && quote != '"') fail("expected a quoted string");
        const std::size_t end = text_.find(quote, pos_ + 1);
        if (end == std::string_view::npos) fail("unterminated string");
        std::string s(text_.substr(pos_ + 1, end - pos_ - 1));
        if (s.find('\\') != std::string::npos) fail("escape sequences are not supported");
        pos_ = end + 1;
        return s;
    }
    bool boolean() {
        if (text_.substr(pos_, 4) == "True") {
            pos_ += 4;
            return true;
        }
        if (text_.substr(pos_, 5) == "False") {
            pos_ += 5;
            return false;
        }
        fail("fortran_order is not True or False");
    }
    std::vector<std::uint64_t> tuple() {
        std::vector<std::uint64_t> dims;
        expect('(');
        for (;;) {
            skip_blanks();
            if (peek() == ')') break;
            const std::size_t start = pos_;
            while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
            std::uint64_t v = 0;
            if (!parse_uint(text_.substr(start, pos_ - start), v))
                fail("shape holds something other than non-negative integers");
            dims.push_back(v);
            skip_blanks();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            if (peek() != ')') fail("expected ',' or ')' in the shape");
        }
        ++pos_;  // ')'
        return dims;
    }

    const std::string& path_;
    std::string_view text_;
    std::size_t pos_ = 0;
};

}  // namespace

Header read_header(InputFile& in) {
    const std::string& path = in.path();
    unsigned char pre[12];
    const std::size_t got = in.read(pre, 8);
    if (got == 0) malformed(path, "empty file, expected a NumPy .npy file");
    if (got < 8 || std::memcmp(pre, kMagic.data(), kMagic.size()) != 0)
        malformed(path, "not a NumPy .npy file (no \\x93NUMPY magic)");
    const unsigned major = pre[6], minor = pre[7];
    std::uint64_t header_len = 0;
    std::uint64_t prefix = 0;
    if (major == 1 && minor == 0) {
        if (in.read(pre + 8, 2) != 2) malformed(path, "truncated .npy header");
        header_len = std::uint64_t{pre[8]} | std::uint64_t{pre[9]} << 8;
        prefix = 10;
    } else if (major == 2 && minor == 0) {  // same layout, 4-byte header length
        if (in.read(pre + 8, 4) != 4) malformed(path, "truncated .npy header");
        header_len = load_u32(pre + 8);
        prefix = 12;
    } else {
        malformed(path, "unsupported .npy format version " + std::to_string(major) + "." + std::to_string(minor) +
                            " (expected 1.0)");
    }
    // A header of ours is ~120 bytes; refuse absurd lengths before allocating.
    if (header_len > (std::uint64_t{1} << 20)) malformed(path, "implausible .npy header length " + std::to_string(header_len));
    if (in.regular() && prefix + header_len > in.size()) malformed(path, "truncated .npy header");
    std::string text(static_cast<std::size_t>(header_len), '\0');
    if (in.read(text.data(), text.size()) != text.size()) malformed(path, "truncated .npy header");
    if (text.empty() || text.back() != '\n') malformed(path, "malformed .npy header: it does not end with '\\n'");
    for (const char c : text)
        if (static_cast<unsigned char>(c) >= 0x80 || c == '\0') malformed(path, "malformed .npy header: not ASCII");
    Header h = DictParser(path, text).parse();
    h.data_offset = prefix + header_len;
    return h;
}

std::uint64_t check_header(const std::string& path, const Header& h, std::initializer_list<std::string_view> dtypes,
                           const char* dtype_text, std::uint64_t cols) {
    if (std::find(dtypes.begin(), dtypes.end(), h.descr) == dtypes.end())
        malformed(path, "dtype " + quote(h.descr) + " is not " + dtype_text);
    if (h.fortran_order) malformed(path, "fortran_order is True; only C order is supported");
    std::string shape = "(";
    for (std::size_t k = 0; k < h.shape.size(); ++k)
        shape += (k ? ", " : "") + std::to_string(h.shape[k]);
    shape += h.shape.size() == 1 ? ",)" : ")";
    if (h.shape.size() != 2 || h.shape[1] != cols)
        malformed(path, "shape " + shape + " is not (n, " + std::to_string(cols) + ")");
    return h.shape[0];
}

// ---------------------------------------------------------------- rows

Edge contact_row(const std::string& path, std::uint64_t at, const unsigned char* data, bool is_signed,
                 std::uint64_t discs, std::uint64_t nodes) {
    const std::uint32_t raw_row = load_u32(data), raw_col = load_u32(data + 4);
    const auto where = [&] { return path + " row " + std::to_string(at) + ": "; };
    std::int64_t row = raw_row, col = raw_col;
    if (is_signed) {
        row = static_cast<std::int32_t>(raw_row);
        col = static_cast<std::int32_t>(raw_col);
    }
    const auto pair = [&] { return "(" + std::to_string(row) + ", " + std::to_string(col) + ")"; };
    if (row < 1 || col < 1 || static_cast<std::uint64_t>(row) > nodes || static_cast<std::uint64_t>(col) > nodes)
        throw InputError(where() + "index " + pair() + " out of range 1.." + std::to_string(nodes));
    if (row <= col) throw InputError(where() + "pair " + pair() + " does not have row > col");
    if (static_cast<std::uint64_t>(col) > discs)
        throw InputError(where() + "pair " + pair() + " joins two walls (nodes " + std::to_string(discs + 1) + ".." +
                         std::to_string(nodes) + ")");
    return Edge{static_cast<std::uint32_t>(row - 1), static_cast<std::uint32_t>(col - 1)};
}

}  // namespace pourpack::io::detail
