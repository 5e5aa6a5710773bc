// What `ensemble`, `sweep` and `merge` share: the files of an ensemble, and
// how a study's tasks run (one process, a shard of a job array, or the ranks
// of an MPI job).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "output_folder.hpp"
#include "pourpack/cluster.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/shards.hpp"

namespace pourpack::cli {

/// ensemble.json's "parameters".
nlohmann::json ensemble_parameters(const GenerateOptions& generate, const EnsembleOptions& options);
/// runs.csv, then ensemble.json (the folder's completion mark), of `e`, made with `generate`.
void write_ensemble_files(OutputFolder& folder, const GenerateOptions& generate, const Ensemble& e);
/// The one-line summary `ensemble` prints.
void print_ensemble_line(const Ensemble& e, const std::string& out);
/// The study key of an ensemble (shards.hpp): its generate options and runs.
std::string ensemble_key(const GenerateOptions& generate, std::size_t runs);

/// Test hook (tests/test_shards.cpp, test_mpi.cpp): POURPACK_FAIL_TASK=N
/// makes task (or percolation run) N, 1-based, fail as a crashed run would;
/// 0 when unset.
std::size_t injected_failure();

/// How a study's tasks run: --shard I/K, --mpi, or neither (one process).
class StudyRunner {
public:
    /// Checks --shard (InputError) and starts MPI with --mpi.
    StudyRunner(const std::string& shard, bool mpi, bool verbose);
    /// Runs the option checks `check`: true when they pass. An InputError
    /// propagates from the writer (one process, MPI rank 0), so that an MPI
    /// job reports it once; the other ranks return false (status() 2).
    bool check(const std::function<void()>& check);
    /// Creates `out` on the writer (a shard's folder is made by run()); with
    /// --mpi, a bad `out` stops every rank before any runs (status() 2 on the
    /// others, the InputError on rank 0).
    void open(const std::string& out);
    /// Runs `work` (checks and folders of the results) on the writer; with
    /// --mpi, its failure stops every rank before any runs (status() 2 on
    /// the others, the exception on rank 0).
    void prepare(const std::function<void()>& work);
    /// True when this process writes the study's results.
    bool writer() const noexcept { return !shard_ && (!job_ || job_->rank() == 0); }
    bool sharded() const noexcept { return shard_.has_value(); }
    /// The MPI job with --mpi, else null.
    const MpiJob* job() const noexcept { return job_ ? &*job_ : nullptr; }
    /// The results folder (writer() only).
    OutputFolder& folder() { return *folder_; }
    /// Runs the study's tasks (points x runs, shards.hpp): all of them here,
    /// this shard's missing ones into its folder, or this rank's share.
    /// Returns every record by task on the writer, nothing elsewhere.
    std::optional<std::vector<RunRecord>> run(const std::vector<EnsembleOptions>& points, const std::string& study,
                                              const std::string& key);
    /// Exit status of a process that is not the writer: 0, or 2 when the
    /// writer failed to create its folder (it reports the error).
    int status() const noexcept { return status_; }
    /// A one-line description of what this process did ("shard 2/3: ...").
    const std::string& summary() const noexcept { return summary_; }

private:
    std::optional<Shard> shard_;
    std::optional<MpiJob> job_;
    std::optional<OutputFolder> folder_;
    bool verbose_;
    std::string out_;
    int status_ = 0;
    std::string summary_;
};

}  // namespace pourpack::cli
