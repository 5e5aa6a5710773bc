// Runs of a study spread over the ranks of an MPI job (`mpirun -n K pourpack
// ensemble --mpi ...`): rank r computes the tasks of shard r+1 of K (the
// contiguous blocks of shards.hpp), sends their records (run_record_line,
// full precision) to rank 0, and rank 0 pools them with the same code as one
// process, so its files are byte-identical to a one-process run.
//
// MPI itself is in one translation unit, src/cluster/mpi_job.cpp, built only
// when CMake finds MPI (option POURPACK_MPI); otherwise src/cluster/mpi_none.cpp
// makes MpiJob an InputError. MPI is initialised only by an MpiJob, that is
// only when a command is given --mpi: plain runs never need mpirun.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "pourpack/ensemble.hpp"

namespace pourpack {

/// Whether this pourpack was built with MPI.
bool mpi_built() noexcept;

/// An MPI job (MPI_COMM_WORLD): MPI_Init in the constructor, MPI_Finalize in
/// the destructor. Without MPI in the build the constructor throws
/// InputError ("--mpi: this pourpack was built without MPI ...").
class MpiJob {
public:
    MpiJob();
    ~MpiJob();
    MpiJob(const MpiJob&) = delete;
    MpiJob& operator=(const MpiJob&) = delete;
    int rank() const noexcept { return rank_; }
    int size() const noexcept { return size_; }
    /// Every rank's text, gathered on rank 0 in rank order; the other ranks
    /// get an empty vector. Collective.
    std::vector<std::string> gather(const std::string& mine) const;
    /// Every rank's text, in rank order, on every rank. Collective.
    std::vector<std::string> all_gather(const std::string& mine) const;
    /// True on every rank when `ok` is true on every rank. Collective.
    bool all(bool ok) const;

private:
    int rank_ = 0;
    int size_ = 1;
};

/// What one rank did, for its log line.
struct RankReport {
    int rank = 0, ranks = 1;
    std::vector<std::size_t> tasks;  ///< 0-based
    double seconds = 0.0;
};

/// Computes the tasks 0..tasks-1 of a study over the job's ranks: rank r runs
/// `compute` on the tasks of shard r+1 of size() (it returns their records in
/// that order); rank 0 receives every record. Returns, on rank 0, the records
/// by task, and on the other ranks an empty vector. A rank whose compute
/// throws reports its error to rank 0, which throws std::runtime_error
/// "MPI rank R of K failed: ..." once every rank has reported (no rank is
/// left waiting; no partial table is ever returned). `log` (may be empty) is
/// called on each rank once its tasks are done.
std::vector<RunRecord> distributed_runs(const MpiJob& job, std::size_t tasks,
                                        const std::function<std::vector<RunRecord>(const std::vector<std::size_t>&)>& compute,
                                        const std::function<void(const RankReport&)>& log = {});

}  // namespace pourpack
