// The output folder of one command: created (with its parents) only after
// every input has been checked; if the command fails before keep(), every
// file it wrote and every folder it created are removed again, so bad input or
// a failed run leaves nothing behind.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pourpack::cli {

class OutputFolder {
public:
    /// Creates the folder (InputError naming it if it cannot be created or
    /// written, or is a file).
    explicit OutputFolder(const std::string& path);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    /// Path of a file in the folder, remembered for clean-up.
    std::string file(const std::string& name);
    /// The command succeeded: keep everything.
    void keep() noexcept { keep_ = true; }

private:
    std::filesystem::path path_;
    std::vector<std::filesystem::path> created_dirs_;  // outermost last
    std::vector<std::filesystem::path> files_;
    bool keep_ = false;
};

}  // namespace pourpack::cli
