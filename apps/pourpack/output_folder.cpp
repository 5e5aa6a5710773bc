#include "output_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "pourpack/error.hpp"

namespace fs = std::filesystem;

namespace pourpack::cli {

OutputFolder::OutputFolder(const std::string& path) : path_(path) {
    if (path.empty()) throw InputError("--out: empty folder name");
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
            throw InputError("--out: cannot create folder '" + it->string() + "': " + why);
        }
        created_dirs_.insert(created_dirs_.begin(), *it);
    }
    if (!fs::is_directory(path_, ec)) throw InputError("--out: '" + path + "' exists and is not a folder");
    if (access(path_.c_str(), W_OK | X_OK) != 0) {
        const std::string why = std::strerror(errno);
        for (auto& d : created_dirs_) fs::remove(d, ec);
        throw InputError("--out: cannot write to folder '" + path + "': " + why);
    }
}

OutputFolder::~OutputFolder() {
    if (keep_) return;
    std::error_code ec;
    for (const auto& f : files_) fs::remove(f, ec);
    for (const auto& d : created_dirs_) fs::remove(d, ec);  // only if empty
}

std::string OutputFolder::file(const std::string& name) {
    files_.push_back(path_ / name);
    return files_.back().string();
}

}  // namespace pourpack::cli
