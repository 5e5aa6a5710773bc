// The output folder of one command (or library call): created (with its parents) only after
// every input has been checked; if the command fails before keep(), every
// file it wrote and every folder it created are removed again, so bad input or
// a failed run leaves nothing behind.
//
// Crash safety (a run killed at any moment, SIGKILL included): every file is
// written to a hidden temporary name (.NAME.tmp.PID, io/atomic_file.hpp) and
// renamed into place, and a folder's completion mark is written last:
// summary.json for a packing folder, ensemble.json for an ensemble folder.
// OutputFolder keeps the mark truthful when a run replaces an earlier one in
// the same folder:
//  - the first time a file the mark stands for is asked for (particles.csv,
//    contacts.mtx, ... for summary.json; runs.csv for ensemble.json), the old
//    mark is removed before anything is replaced, together with the files
//    derived from the old packing (analysis.json, percolation.csv/.json);
//  - when the mark itself is asked for (the run is about to complete), the
//    files it stands for that this run did not write (particles.npy of an
//    earlier --format both, say) are removed, so a complete folder holds one
//    run only;
//  - on creation it removes the temporary files that killed runs left behind.
// So after any interruption the folder either has no mark (every command then
// reports it as an incomplete run) or is one complete run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pourpack {

class OutputFolder {
public:
    /// Creates the folder (InputError naming it if it cannot be created or
    /// written, or is a file), and removes stale temporary files in it.
    /// `what` starts the messages: the option or call that named the folder.
    explicit OutputFolder(const std::string& path, const std::string& what = "--out");
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    /// Path of a file in the folder, remembered for clean-up. Ask for each
    /// file just before writing it, the completion mark last (see above).
    std::string file(const std::string& name);
    /// The command succeeded: keep everything.
    void keep() noexcept { keep_ = true; }

    /// Removes the temporary files left in `dir` by writers that are no longer
    /// running (.NAME.tmp.PID, and the NAME.tmp-PID of earlier versions);
    /// returns how many. Errors are ignored (nothing to clean is no failure).
    static std::size_t remove_stale_temporaries(const std::filesystem::path& dir) noexcept;

private:
    void remove_if_present(const std::string& name) noexcept;

    std::filesystem::path path_;
    std::vector<std::filesystem::path> created_dirs_;  // outermost last
    std::vector<std::filesystem::path> files_;
    std::vector<std::string> names_;  // as asked for, in order
    bool keep_ = false;
};

}  // namespace pourpack
