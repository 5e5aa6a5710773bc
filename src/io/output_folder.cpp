#include "pourpack/output_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <string_view>

#include "pourpack/error.hpp"

namespace fs = std::filesystem;

namespace pourpack {

namespace {

// A completion mark, written last, and the result files it stands for.
struct Mark {
    std::string_view name;
    std::array<std::string_view, 7> covers;  // empty entries unused
    std::array<std::string_view, 7> derived;  // made from those files by other commands
};

constexpr std::array<Mark, 2> kMarks{{
    {"summary.json",
     {"particles.csv", "contacts.mtx", "particles.npy", "contacts.npy", "connectivity.txt", "trace.csv", "taps.csv"},
     {"analysis.json", "rdf.csv", "percolation.csv", "percolation.json", "voronoi.csv", "cells.csv", "voronoi.json"}},
    {"ensemble.json", {"runs.csv"}, {}},
}};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view name) {
    return !name.empty() && std::find(list.begin(), list.end(), name) != list.end();
}

// The pid of a temporary file name, or 0 if `name` is none: ".NAME.tmp.PID"
// (io::detail::temporary_path) or, from earlier versions, "NAME.tmp-PID".
long long temporary_pid(std::string_view name) {
    std::size_t at = name.rfind(".tmp.");
    std::size_t skip = 5;
    if (at == std::string_view::npos || name.size() < 2 || name[0] != '.' || at < 2) {
        at = name.rfind(".tmp-");
        if (at == std::string_view::npos || at == 0) return 0;
    }
    const std::string_view digits = name.substr(at + skip);
    long long pid = 0;
    const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (digits.empty() || res.ec != std::errc() || res.ptr != digits.data() + digits.size() || pid <= 0) return 0;
    return pid;
}

bool running(long long pid) {
    if (pid == static_cast<long long>(::getpid())) return false;  // not one of ours: a dead namesake's
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::size_t OutputFolder::remove_stale_temporaries(const fs::path& dir) noexcept {
    std::size_t removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const long long pid = temporary_pid(name);
        if (pid == 0 || running(pid) || !it->is_regular_file(ec)) continue;
        std::error_code rm;
        if (fs::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

OutputFolder::OutputFolder(const std::string& path, const std::string& what) : path_(path) {
    if (path.empty()) throw InputError(what + ": empty folder name");
    std::error_code ec;
    // Create missing parents one by one so that exactly those can be removed.
    std::vector<fs::path> missing;
    for (fs::path p = fs::absolute(path_, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, ec) || ec) {
            const std::string why = ec ? ec.message() : "cannot create it";
            for (auto& d : created_dirs_) fs::remove(d, ec);
            throw InputError(what + ": cannot create folder '" + it->string() + "': " + why);
        }
        created_dirs_.insert(created_dirs_.begin(), *it);
    }
    if (!fs::is_directory(path_, ec)) throw InputError(what + ": '" + path + "' exists and is not a folder");
    if (access(path_.c_str(), W_OK | X_OK) != 0) {
        const std::string why = std::strerror(errno);
        for (auto& d : created_dirs_) fs::remove(d, ec);
        throw InputError(what + ": cannot write to folder '" + path + "': " + why);
    }
    if (created_dirs_.empty()) remove_stale_temporaries(path_);
}

OutputFolder::~OutputFolder() {
    if (keep_) return;
    std::error_code ec;
    for (const auto& f : files_) fs::remove(f, ec);
    for (const auto& d : created_dirs_) fs::remove(d, ec);  // only if empty
}

void OutputFolder::remove_if_present(const std::string& name) noexcept {
    std::error_code ec;
    fs::remove(path_ / name, ec);
}

std::string OutputFolder::file(const std::string& name) {
    const bool first = std::find(names_.begin(), names_.end(), name) == names_.end();
    if (first) {
        for (const Mark& m : kMarks) {
            if (name == m.name) {
                // About to complete: what the mark stands for is this run's files only.
                for (const std::string_view c : m.covers)
                    if (!c.empty() && std::find(names_.begin(), names_.end(), c) == names_.end())
                        remove_if_present(std::string(c));
            } else if (contains(m.covers, name) &&
                       std::none_of(names_.begin(), names_.end(),
                                    [&](const std::string& n) { return contains(m.covers, n); })) {
                // The first file of a new run: the old mark goes before anything is replaced.
                remove_if_present(std::string(m.name));
                for (const std::string_view d : m.derived)
                    if (!d.empty()) remove_if_present(std::string(d));
            }
        }
        names_.push_back(name);
    }
    files_.push_back(path_ / name);
    return files_.back().string();
}

}  // namespace pourpack
