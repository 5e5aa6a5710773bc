// `pourpack sweep --param NAME=VALUE ... [ensemble options] --runs M --out DIR`:
// the product grid of the parameters' values, one ensemble per point
// (pourpack/sweep.hpp); sweep.csv, and with --ensembles each point's
// ensemble folder. Runs in one process, as shards (--shard I/K over the
// points x runs) or over MPI ranks (--mpi).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "output_folder.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/sweep.hpp"

namespace pourpack::cli {

struct SweepArgs {
    EnsembleArgs ensemble;
    std::vector<std::string> params;  // NAME=VALUE, one value each
    bool ensembles = false;           // write DIR/point-0001/ ... (runs.csv, ensemble.json)
};
void add_sweep_options(CLI::App& cmd, SweepArgs& args);
int run_sweep(const SweepArgs& args);

/// The results of a sweep from every task's record (by task: point-major):
/// sweep.csv into `folder`, and with `ensembles` each point's folder
/// (point-0001, ...) as `pourpack ensemble` writes it. Shared with merge.
void write_sweep_results(OutputFolder& folder, const std::string& out, const std::vector<SweepParameter>& parameters,
                         const std::vector<SweepPoint>& points, std::int64_t runs, std::vector<RunRecord> records,
                         bool ensembles);

/// `pourpack merge DIR... --out OUT`: the shards of one ensemble or sweep.
struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out;
    bool ensembles = false;  // sweeps: also each point's ensemble folder
    bool quiet = false;
};
void add_merge_options(CLI::App& cmd, MergeArgs& args);
int run_merge(const MergeArgs& args);

}  // namespace pourpack::cli
