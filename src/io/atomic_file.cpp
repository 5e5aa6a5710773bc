#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::io {
namespace detail {

namespace {

std::string reason(int error_number) {
    return std::generic_category().message(error_number != 0 ? error_number : EIO);
}

[[noreturn]] void throw_read_error(const std::string& path, int error_number) {
    throw InputError("cannot read '" + path + "': " + reason(error_number));
}

}  // namespace

void bad_line(const std::string& path, std::size_t line, const std::string& what) {
    throw InputError(path + " line " + std::to_string(line) + ": " + what);
}

std::string printable(std::string_view text) {
    static constexpr char hex[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c != 0x7f) {
            out.push_back(ch);
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else {
            out += "\\x";
            out.push_back(hex[c >> 4]);
            out.push_back(hex[c & 0xF]);
        }
    }
    return out;
}

std::string quote(std::string_view text) {
    constexpr std::size_t limit = 40;
    std::string out = "'";
    if (text.size() > limit) {
        out += printable(text.substr(0, limit));
        out += "...";
    } else {
        out += printable(text);
    }
    out += '\'';
    return out;
}

// ---------------------------------------------------------------- AtomicFile

std::string temporary_path(const std::string& path, long long pid) {
    const std::size_t slash = path.rfind('/');
    const std::size_t name = slash == std::string::npos ? 0 : slash + 1;
    return path.substr(0, name) + "." + path.substr(name) + ".tmp." + std::to_string(pid);
}

AtomicFile::AtomicFile(std::string path, std::size_t buffer_bytes)
    : path_(std::move(path)),
      temp_(temporary_path(path_, static_cast<long long>(::getpid()))),
      buffer_(buffer_bytes < 4 * kMaxNumber ? 4 * kMaxNumber : buffer_bytes) {
    errno = 0;
    file_ = std::fopen(temp_.c_str(), "w+b");  // readable too: rewrite_head moves the body
    if (file_ == nullptr) {
        const int err = errno;
        temp_.clear();  // nothing was created
        fail(err);
    }
    // Our own buffer is the only one: stdio's would just copy it again.
    std::setvbuf(file_, nullptr, _IONBF, 0);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (file_ != nullptr) {
        std::fclose(file_);
        file_ = nullptr;
    }
    if (!temp_.empty()) {
        std::remove(temp_.c_str());
        temp_.clear();
    }
}

void AtomicFile::fail(int error_number) {
    const std::string message = "cannot write '" + path_ + "': " + reason(error_number);
    discard();
    throw InputError(message);
}

void AtomicFile::write_raw(const char* data, std::size_t size) {
    if (file_ == nullptr) fail(EBADF);  // already committed or failed
    while (size > 0) {
        errno = 0;
        const std::size_t written = std::fwrite(data, 1, size, file_);
        if (written == 0) fail(errno);
        data += written;
        size -= written;
    }
}

void AtomicFile::flush_buffer() {
    if (used_ == 0) return;
    const std::size_t size = used_;
    used_ = 0;
    write_raw(buffer_.data(), size);
}

void AtomicFile::rewrite_head(std::size_t old_size, std::string_view head) {
    flush_buffer();
    if (file_ == nullptr) fail(EBADF);
    const int fd = ::fileno(file_);
    auto write_at = [&](const char* data, std::size_t size, off_t at) {
        while (size > 0) {
            errno = 0;
            const ssize_t put = ::pwrite(fd, data, size, at);
            if (put <= 0) fail(put < 0 ? errno : EIO);
            data += put, size -= static_cast<std::size_t>(put), at += put;
        }
    };
    auto read_at = [&](char* data, std::size_t size, off_t at) {
        while (size > 0) {
            errno = 0;
            const ssize_t got = ::pread(fd, data, size, at);
            if (got <= 0) fail(got < 0 ? errno : EIO);
            data += got, size -= static_cast<std::size_t>(got), at += got;
        }
    };
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail(errno);
    const auto total = static_cast<std::size_t>(st.st_size);
    if (old_size > total) fail(EINVAL);
    if (head.size() != old_size) {
        // Move the body [old_size, total) to start at head.size(): from its
        // end backwards when it moves up, from its start when it moves down.
        const std::size_t body = total - old_size;
        std::vector<char>& block = buffer_;  // empty after the flush
        const std::size_t step = block.size();
        if (head.size() > old_size) {
            for (std::size_t done = 0; done < body;) {
                const std::size_t k = std::min(step, body - done);
                const std::size_t from = old_size + body - done - k;
                read_at(block.data(), k, static_cast<off_t>(from));
                write_at(block.data(), k, static_cast<off_t>(from + head.size() - old_size));
                done += k;
            }
        } else {
            for (std::size_t done = 0; done < body;) {
                const std::size_t k = std::min(step, body - done);
                read_at(block.data(), k, static_cast<off_t>(old_size + done));
                write_at(block.data(), k, static_cast<off_t>(head.size() + done));
                done += k;
            }
            if (::ftruncate(fd, static_cast<off_t>(head.size() + body)) != 0) fail(errno);
        }
    }
    write_at(head.data(), head.size(), 0);
    errno = 0;
    if (std::fseek(file_, 0, SEEK_END) != 0) fail(errno);
}

void AtomicFile::commit() {
    flush_buffer();
    if (file_ == nullptr) fail(EBADF);
    errno = 0;
    if (std::fflush(file_) != 0 || std::ferror(file_) != 0) fail(errno);
    std::FILE* f = file_;
    file_ = nullptr;
    errno = 0;
    if (std::fclose(f) != 0) fail(errno);
    errno = 0;
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail(errno);
    temp_.clear();  // it is the target now
}

// ---------------------------------------------------------------- LineReader

LineReader::LineReader(const std::string& path, std::size_t block_bytes) : path_(path) {
    errno = 0;
    file_ = std::fopen(path_.c_str(), "rb");
    if (file_ == nullptr) throw_read_error(path_, errno);
    struct stat st {};
    if (::fstat(::fileno(file_), &st) != 0) {
        const int err = errno;
        std::fclose(file_);
        file_ = nullptr;
        throw_read_error(path_, err);
    }
    if (S_ISDIR(st.st_mode)) {
        std::fclose(file_);
        file_ = nullptr;
        throw_read_error(path_, EISDIR);
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) file_size_ = static_cast<std::size_t>(st.st_size);
    // A small file needs no large block: its size, and a byte to see its end.
    std::size_t block = block_bytes < 64 ? 64 : block_bytes;
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) < block) {
        block = static_cast<std::size_t>(st.st_size) + 1;
        if (block < 64) block = 64;
    }
    buffer_.resize(block);
}

LineReader::~LineReader() {
    if (file_ != nullptr) std::fclose(file_);
}

bool LineReader::fill() {
    if (eof_) return false;
    if (begin_ > 0) {
        std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
    }
    if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);  // a very long line
    errno = 0;
    const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
    end_ += got;
    if (got == 0) {
        if (std::ferror(file_) != 0) throw_read_error(path_, errno);
        eof_ = true;
        return false;
    }
    return true;
}

bool LineReader::next(std::string_view& line) {
    std::size_t searched = begin_;
    for (;;) {
        const char* base = buffer_.data();
        const void* nl = end_ > searched ? std::memchr(base + searched, '\n', end_ - searched) : nullptr;
        if (nl != nullptr) {
            const std::size_t pos = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
            std::size_t stop = pos;
            if (stop > begin_ && base[stop - 1] == '\r') --stop;
            line = std::string_view(base + begin_, stop - begin_);
            begin_ = pos + 1;
            ++line_;
            return true;
        }
        const std::size_t pending = end_ - begin_;
        if (!fill()) {
            if (begin_ == end_) return false;
            std::size_t stop = end_;
            if (stop > begin_ && buffer_[stop - 1] == '\r') --stop;
            line = std::string_view(buffer_.data() + begin_, stop - begin_);
            begin_ = end_;
            ++line_;
            return true;
        }
        searched = begin_ + pending;  // fill() moved the pending bytes to the front
    }
}

}  // namespace detail

// ------------------------------------------------------- whole-file helpers

void write_text_file(const std::string& path, const std::string& text) {
    detail::AtomicFile file(path);
    file.append(text);
    file.commit();
}

std::string read_text_file(const std::string& path) {
    errno = 0;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) detail::throw_read_error(path, errno);
    std::string text;
    struct stat st {};
    if (::fstat(::fileno(f), &st) != 0 || S_ISDIR(st.st_mode)) {
        const int err = S_ISDIR(st.st_mode) ? EISDIR : errno;
        std::fclose(f);
        detail::throw_read_error(path, err);
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
    char block[1 << 16];
    for (;;) {
        errno = 0;
        const std::size_t got = std::fread(block, 1, sizeof block, f);
        text.append(block, got);
        if (got < sizeof block) {
            const bool error = std::ferror(f) != 0;
            const int err = errno;
            std::fclose(f);
            if (error) detail::throw_read_error(path, err);
            break;
        }
    }
    return text;
}

}  // namespace pourpack::io
