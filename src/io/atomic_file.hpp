// Private helpers of the io/ sources: a file written under a temporary name and
// renamed into place (SPEC section 3), fast number formatting into its buffer,
// and a block-buffered line reader. Not part of the public API.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "io/write_17g.hpp"

namespace pourpack::io::detail {

/// The temporary name of `path` while process `pid` writes it: the hidden
/// DIR/.NAME.tmp.PID beside DIR/NAME, which no reader opens (they open fixed
/// names) and no `*.csv`-style glob matches. A killed run can leave one
/// behind; the next command writing that folder removes it (OutputFolder).
std::string temporary_path(const std::string& path, long long pid);

/// Writes to temporary_path(path, getpid()) through a large buffer of its own;
/// commit() flushes, closes and renames the temporary file onto `path`, so
/// `path` is either absent, the old file or the whole new one, whenever the
/// process dies. Destroying it without a commit (an exception on the way, say)
/// removes the temporary file. Every I/O failure throws
/// InputError("cannot write '<path>': <reason>").
class AtomicFile {
public:
    explicit AtomicFile(std::string path, std::size_t buffer_bytes = std::size_t{1} << 20);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& path() const noexcept { return path_; }
    const std::string& temp_path() const noexcept { return temp_; }

    void append(std::string_view bytes) {
        if (bytes.size() > buffer_.size() - used_) {
            flush_buffer();
            if (bytes.size() > buffer_.size()) {
                write_raw(bytes.data(), bytes.size());
                return;
            }
        }
        bytes.copy(buffer_.data() + used_, bytes.size());
        used_ += bytes.size();
    }

    void put(char c) {
        if (used_ == buffer_.size()) flush_buffer();
        buffer_[used_++] = c;
    }

    /// As printf("%.17g"): 17 significant digits, which always read back
    /// bitwise equal (write_17g.hpp).
    void put_double(double v) {
        reserve(kMaxNumber);
        used_ = static_cast<std::size_t>(write_17g(buffer_.data() + used_, v) - buffer_.data());
    }

    void put_uint(std::uint64_t v) {
        reserve(kMaxNumber);
        const auto res = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), v);
        used_ = static_cast<std::size_t>(res.ptr - buffer_.data());
    }

    /// Makes room for `bytes` contiguous bytes (at most the buffer size) and
    /// returns where they go; the caller then calls advance(count written).
    char* reserve(std::size_t bytes) {
        if (bytes > buffer_.size() - used_) flush_buffer();
        return buffer_.data() + used_;
    }
    void advance(std::size_t bytes) noexcept { used_ += bytes; }
    std::size_t buffer_size() const noexcept { return buffer_.size(); }

    /// Replaces the first `old_size` bytes written with `head` (a header
    /// whose numbers were not known when it was reserved): in place when
    /// the sizes agree, else the rest of the file is moved, in blocks, to
    /// follow it. Later appends still go to the end.
    void rewrite_head(std::size_t old_size, std::string_view head);

    /// Flushes, closes and renames onto the target. Throws on any failure
    /// (and then removes the temporary file).
    void commit();

private:
    static constexpr std::size_t kMaxNumber = 32;  // "-2.2250738585072014e-308" is 24

    void flush_buffer();
    void write_raw(const char* data, std::size_t size);
    [[noreturn]] void fail(int error_number);
    void discard() noexcept;

    std::string path_;
    std::string temp_;
    std::FILE* file_ = nullptr;
    std::vector<char> buffer_;
    std::size_t used_ = 0;
};

/// Reads a file line by line in large blocks. Lines are returned without the
/// '\n' (and without a '\r' before it); a last line without '\n' counts.
class LineReader {
public:
    /// Throws InputError("cannot read '<path>': <reason>").
    explicit LineReader(const std::string& path, std::size_t block_bytes = std::size_t{1} << 20);
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    /// The next line, valid until the next call; false at the end of the file.
    bool next(std::string_view& line);
    /// 1-based number of the line last returned (0 before the first).
    std::size_t line_number() const noexcept { return line_; }
    /// Size of the file in bytes, as found when opening it (a hint).
    std::size_t file_size() const noexcept { return file_size_; }

private:
    bool fill();

    std::string path_;
    std::FILE* file_ = nullptr;
    std::vector<char> buffer_;
    std::size_t begin_ = 0;  // first unread byte
    std::size_t end_ = 0;    // one past the last valid byte
    bool eof_ = false;
    std::size_t line_ = 0;
    std::size_t file_size_ = 0;
};

/// Parses all of `text` as a finite-or-not double / unsigned integer; false if
/// any character is left over or the text is empty or out of range.
inline bool parse_double(std::string_view text, double& out) noexcept {
    if (text.empty()) return false;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), out,
                                     std::chars_format::general);
    return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

inline bool parse_uint(std::string_view text, std::uint64_t& out) noexcept {
    if (text.empty()) return false;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
    return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

/// `text` with every control character (and DEL) written as an escape (\n,
/// \r, \t, \xNN), so that an error message quoting it stays on one line.
std::string printable(std::string_view text);

/// A piece of a line for an error message: in single quotes, shortened to 40
/// characters, control characters escaped (printable()).
std::string quote(std::string_view text);

/// Throws InputError("<path> line <line>: <what>").
[[noreturn]] void bad_line(const std::string& path, std::size_t line, const std::string& what);

/// Splits `line` at commas into `fields` (room for `max`); returns how many
/// fields there are, or max + 1 if there are more than max.
inline std::size_t split_fields(std::string_view line, std::string_view* fields, std::size_t max) noexcept {
    std::size_t count = 0, start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        if (count == max) return max + 1;
        fields[count++] = line.substr(start, (comma == std::string_view::npos ? line.size() : comma) - start);
        if (comma == std::string_view::npos) return count;
        start = comma + 1;
    }
}

}  // namespace pourpack::io::detail
