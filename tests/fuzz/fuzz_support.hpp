// Shared by the libFuzzer harnesses (tests/fuzz/README.md): a scratch file per
// process for the readers that take a path, and the contract every reader is
// held to. A reader may accept its input or throw pourpack::InputError with a
// one-line message that names the file (or the option); anything else (another
// exception, a crash, undefined behaviour, a leak, a hang, a huge allocation)
// is a finding: the harness aborts and libFuzzer saves the input.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "pourpack/error.hpp"

namespace fuzz {

/// Aborts with a message (libFuzzer then saves the input as a crash).
[[noreturn]] inline void fail(const std::string& what) {
    std::fprintf(stderr, "\nFUZZ CHECK FAILED: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

#define FUZZ_CHECK(cond)                                                                    \
    do {                                                                                    \
        if (!(cond)) ::fuzz::fail(std::string(__FILE__ ":") + std::to_string(__LINE__) + ": " #cond); \
    } while (0)

/// A folder of this process's own for scratch files, removed at exit (libFuzzer
/// often ends without running atexit handlers: the folders of dead processes
/// are removed when the next harness starts). In /dev/shm when there is one
/// (no disk writes), else in the temp folder.
inline const std::filesystem::path& scratch_dir() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        std::filesystem::path base = "/dev/shm";
        if (!std::filesystem::is_directory(base, ec)) base = std::filesystem::temp_directory_path();
        const std::string prefix = "pourpack-fuzz-";
        try {
            for (const auto& entry : std::filesystem::directory_iterator(base, ec)) {
                const std::string name = entry.path().filename().string();
                if (name.rfind(prefix, 0) != 0) continue;
                const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
                if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
                    std::filesystem::remove_all(entry.path(), ec);
            }
        } catch (const std::filesystem::filesystem_error&) {
            // Another harness cleaning up at the same time: leave it to it.
        }
        std::filesystem::path d = base / (prefix + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code e;
            std::filesystem::remove_all(scratch_dir(), e);
        });
        return d;
    }();
    return dir;
}

/// The path of scratch file `name` (e.g. "particles.csv").
inline std::string scratch(const char* name) { return (scratch_dir() / name).string(); }

/// Writes the fuzz input to `path` (whole, binary).
inline void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) fail("cannot create " + path);
    if (size > 0 && std::fwrite(data, 1, size, f) != size) fail("cannot write " + path);
    if (std::fclose(f) != 0) fail("cannot close " + path);
}

/// The contract on a rejection: a non-empty one-line message that names `what`
/// (the file's path, or the option).
inline void check_message(const pourpack::InputError& e, std::string_view what) {
    const std::string_view m = e.what();
    if (m.empty()) fail("empty InputError message");
    if (m.find_first_of("\n\r") != std::string_view::npos) fail("InputError message on more than one line: " + std::string(m));
    if (m.find(what) == std::string_view::npos)
        fail("InputError message does not name '" + std::string(what) + "': " + std::string(m));
}

/// Runs `read`; returns true if it accepted the input, false if it threw
/// InputError (checked with check_message). Any other exception escapes and
/// ends the run (std::terminate: libFuzzer reports it as a crash).
template <class Read>
bool accepts(std::string_view names, Read read) {
    try {
        read();
        return true;
    } catch (const pourpack::InputError& e) {
        check_message(e, names);
        return false;
    }
}

/// Bitwise equality of doubles (NaN-safe, tells 0 from -0).
inline bool same(double a, double b) {
    std::uint64_t x, y;
    static_assert(sizeof x == sizeof a);
    __builtin_memcpy(&x, &a, 8);
    __builtin_memcpy(&y, &b, 8);
    return x == y;
}

}  // namespace fuzz
