// Shards of a study (an ensemble, or a sweep of ensembles) for job arrays:
// the study's tasks (ensemble runs; sweep points x runs) are cut into K
// contiguous blocks, shard I of K computes block I into its own folder, one
// record file per finished task, and `pourpack merge` checks that the shards
// belong to one study and pools their records with the same code as one
// process (pool_runs, ensemble.hpp). A record holds the figures of a run at
// full precision (doubles round-trip exactly), so the merged files are
// byte-identical to a one-process run. The same record text carries the runs
// of MPI ranks to rank 0 (cluster.hpp).
//
// A shard folder (docs/formats.md):
//   shard.json             the manifest: the study's key (every option that
//                          decides its results), I, K, the task count and this
//                          shard's task numbers; written before any task runs
//   records/task-NNNNNN.json  one line per finished task (NNNNNN = task + 1)
// A rerun of the same command into the folder resumes it: it computes only the
// tasks without a record.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/ensemble.hpp"
#include "pourpack/generate_options.hpp"

namespace pourpack {

/// Shard I of K, both 1-based: `--shard I/K`.
struct Shard {
    std::size_t index = 1;
    std::size_t count = 1;
};

/// "I/K" with 1 <= I <= K (whole numbers); InputError naming `option` and the text otherwise.
Shard parse_shard(std::string_view text, std::string_view option = "--shard");
/// "I/K".
std::string shard_text(const Shard& shard);
/// The tasks (0-based) of shard s among `tasks`: the contiguous block
/// [floor((I-1) tasks / K), floor(I tasks / K)); empty when K > tasks for some I.
/// MPI rank r of K takes the block of shard r+1 of K.
std::vector<std::size_t> shard_tasks(std::size_t tasks, const Shard& shard);

/// The options of `generate` that decide a packing's results, as a compact JSON
/// object (the output-only ones, format, dense, no_dense and trace, left out):
/// what shards and sweeps compare and store.
std::string generate_key_json(const GenerateOptions& options);
/// The inverse of generate_key_json; InputError naming `file` when a key is
/// missing or of the wrong type.
GenerateOptions generate_options_from_key(std::string_view json, const std::string& file);

/// One line of JSON (no newline) with what runs.csv and the pooling read of a
/// run, doubles at full precision (non-finite ones as "nan", "inf", "-inf").
std::string run_record_line(const RunRecord& record);
/// Parses run_record_line's text strictly (every key present with its type,
/// no other key); InputError naming `file` and `line` otherwise.
RunRecord parse_run_record(std::string_view text, const std::string& file, std::size_t line);

/// The tasks of a study: `points` ensembles (one for `ensemble`, the grid
/// points of a sweep) of the same number of runs; task t is run t % runs of
/// point t / runs. Computes the tasks `indices` (compute_runs per point, on
/// each point's threads) and returns their records in that order; `done`
/// (may be empty) is called from the worker threads as each task finishes.
std::vector<RunRecord> compute_tasks(const std::vector<EnsembleOptions>& points, const std::vector<std::size_t>& indices,
                                     const std::function<void(std::size_t task, const RunRecord&)>& done = {});

struct ShardManifest {
    std::string study;            ///< "ensemble" or "sweep"
    std::string key;              ///< compact JSON object: every option that decides the results
    Shard shard;
    std::size_t tasks = 0;        ///< of the whole study
    std::vector<std::size_t> indices;  ///< this shard's tasks, 0-based: shard_tasks(tasks, shard)
    std::string version;          ///< pourpack's; shards of different versions do not merge
};

/// shard.json's text (indented, 1-based task numbers).
std::string shard_manifest_json(const ShardManifest& manifest);
/// Reads shard.json strictly: InputError naming the file and line of a
/// malformed one (bad JSON, a missing key, I/K out of range, task numbers
/// that are not the shard's block).
ShardManifest read_shard_manifest(const std::string& path);

/// The folder of one shard while it runs.
class ShardFolder {
public:
    /// Creates `dir` (OutputFolder rules) with its shard.json, or opens the
    /// folder of an earlier run of the same shard: a shard.json there must be
    /// this manifest (InputError naming the option that differs otherwise).
    /// The tasks already recorded are read back (strictly) and not redone.
    ShardFolder(const std::string& dir, ShardManifest manifest);
    /// This shard's tasks without a record, in order.
    const std::vector<std::size_t>& missing() const noexcept { return missing_; }
    std::size_t done() const noexcept { return manifest_.indices.size() - missing_.size(); }
    /// Writes the record of `task` (atomically; thread-safe for distinct tasks).
    void record(std::size_t task, const RunRecord& record) const;
    const std::string& dir() const noexcept { return dir_; }

private:
    std::string dir_;
    ShardManifest manifest_;
    std::vector<std::size_t> missing_;
};

/// The record file of `task` in a shard folder: DIR/records/task-NNNNNN.json.
std::string shard_record_path(const std::string& dir, std::size_t task);

struct MergedShards {
    ShardManifest manifest;          ///< the first shard's (study and key shared by all)
    std::vector<RunRecord> records;  ///< by task, 0..tasks-1
};

/// Reads the shard folders and checks that they are one study: the same
/// study, key, version and K, every shard 1..K exactly once, every task of
/// each recorded. InputError (one line naming the problem and the folders)
/// otherwise.
MergedShards merge_shards(const std::vector<std::string>& dirs);

}  // namespace pourpack
