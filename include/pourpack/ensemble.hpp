// An ensemble of independent packings: run k uses seed derive_seed(seed, k),
// runs are spread over threads, and every result is stored by run index, so
// the output is the same whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/statistics.hpp"

namespace pourpack {

struct EnsembleOptions {
    DepositionOptions base;   ///< seed = the master seed; progress is ignored
    std::size_t runs = 20;
    unsigned threads = 1;
    double eps = 0.0;         ///< contact gap; 0 means 1e-6 * Rmin
    AnalysisOptions analysis;
    /// Called from worker threads after each run (for --keep); must be
    /// thread-safe for distinct runs. May be empty.
    std::function<void(std::size_t run, std::uint64_t seed, const Deposition&, const ContactGraph&,
                       const AnalysisResult&)>
        on_run;
    /// Called (serialised) as runs finish: (finished, total). May be empty.
    std::function<void(std::size_t, std::size_t)> progress;
};

/// One run of an ensemble. A record read back from a shard or received from
/// an MPI rank (shards.hpp) carries only what runs.csv and the pooling read:
/// n, the packing fractions, the interior coordination (count, mean, min,
/// max, histogram) and the profiles.
struct RunRecord {
    std::size_t run;
    std::uint64_t seed;
    std::uint64_t attempts;
    AnalysisResult analysis;
};

/// A profile pooled over runs: per bin, the estimate over the runs that have it.
struct PooledProfileBin {
    double d_lo, d_hi;
    Estimate packing_fraction;
    Estimate mean_coordination;
};

/// What an ensemble measured, pooled over its runs: everything of
/// ensemble.json but the parameters (the per-run records stay in Ensemble).
struct EnsembleResult {
    std::size_t runs = 0;
    int dimension = 2;      ///< of the packings: 2 (discs) or 3 (spheres)
    bool periodic = false;  ///< periodic side boundaries
    /// Rmax of the requested size distribution (NaN when unknown) and the
    /// boundary zone of the analyses, in units of Rmax.
    double rmax = std::numeric_limits<double>::quiet_NaN();
    double zone = 4.0;
    /// Estimates over runs of: n, packing_fraction, packing_fraction_interior,
    /// f_mean, f_min, f_max (interior coordination), packing_fraction_union.
    std::map<std::string, Estimate> metrics;
    /// Interior coordination histogram summed over runs.
    std::map<std::uint32_t, std::size_t> coordination_histogram;
    std::vector<PooledProfileBin> profiles;
    /// Width (in units of Rmax) beyond which the pooled profile stays within
    /// tolerance of its bulk value (the mean over bins beyond 2 * zone); the
    /// boundary effect of the paper, measured. Negative when not determinable.
    double boundary_width_packing_fraction = -1.0;
    double boundary_width_coordination = -1.0;
};

/// Runs the runs `indices` (each < options.runs; run k with seed
/// derive_seed(base.seed, k)) on options.threads threads; the records come
/// back in the order of `indices`, whatever the thread schedule. What
/// Ensemble::compute runs for all of them, a shard or an MPI rank for its own.
std::vector<RunRecord> compute_runs(const EnsembleOptions& options, const std::vector<std::size_t>& indices);

/// The pooled figures of the runs 0..runs-1 (records in run order): the one
/// pooling of an ensemble, whether its runs were computed here
/// (Ensemble::compute), merged from shards or gathered from MPI ranks.
EnsembleResult pool_runs(const std::vector<RunRecord>& runs, const EnsembleOptions& options);

class Ensemble {
public:
    explicit Ensemble(EnsembleOptions options);
    void compute();
    /// Adopts runs computed elsewhere (shards, MPI ranks) and pools them:
    /// exactly the runs 0..options.runs-1, in order (std::invalid_argument
    /// otherwise).
    void adopt(std::vector<RunRecord> runs);
    const EnsembleOptions& options() const noexcept { return options_; }

    const std::vector<RunRecord>& runs() const noexcept { return runs_; }
    /// The pooled results; the accessors below are parts of it.
    const EnsembleResult& result() const noexcept { return result_; }
    const std::map<std::string, Estimate>& metrics() const noexcept { return result_.metrics; }
    const std::map<std::uint32_t, std::size_t>& coordination_histogram() const noexcept {
        return result_.coordination_histogram;
    }
    const std::vector<PooledProfileBin>& profiles() const noexcept { return result_.profiles; }
    double boundary_width_packing_fraction() const noexcept { return result_.boundary_width_packing_fraction; }
    double boundary_width_coordination() const noexcept { return result_.boundary_width_coordination; }

private:
    EnsembleOptions options_;
    std::vector<RunRecord> runs_;
    EnsembleResult result_;
};

/// The metric names of Ensemble::metrics(), in the order of runs.csv.
const std::vector<std::string>& ensemble_metric_names();

}  // namespace pourpack
