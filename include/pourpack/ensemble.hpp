// An ensemble of independent packings: run k uses seed derive_seed(seed, k),
// runs are spread over threads, and every result is stored by run index, so
// the output is the same whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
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

class Ensemble {
public:
    explicit Ensemble(EnsembleOptions options);
    void compute();

    const std::vector<RunRecord>& runs() const noexcept { return runs_; }
    /// Estimates over runs of: n, packing_fraction, packing_fraction_interior,
    /// f_mean, f_min, f_max (interior coordination), packing_fraction_union.
    const std::map<std::string, Estimate>& metrics() const noexcept { return metrics_; }
    /// Interior coordination histogram summed over runs.
    const std::map<std::uint32_t, std::size_t>& coordination_histogram() const noexcept { return histogram_; }
    const std::vector<PooledProfileBin>& profiles() const noexcept { return profiles_; }
    /// Width (in units of Rmax) beyond which the pooled profile stays within
    /// tolerance of its bulk value (the mean over bins beyond 2 * zone); the
    /// boundary effect of the paper, measured. Negative when not determinable.
    double boundary_width_packing_fraction() const noexcept { return width_eta_; }
    double boundary_width_coordination() const noexcept { return width_f_; }

private:
    EnsembleOptions options_;
    std::vector<RunRecord> runs_;
    std::map<std::string, Estimate> metrics_;
    std::map<std::uint32_t, std::size_t> histogram_;
    std::vector<PooledProfileBin> profiles_;
    double width_eta_ = -1.0, width_f_ = -1.0;
};

/// The metric names of Ensemble::metrics(), in the order of runs.csv.
const std::vector<std::string>& ensemble_metric_names();

}  // namespace pourpack
