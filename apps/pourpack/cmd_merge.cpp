// `pourpack merge DIR... --out OUT`: the shards of one ensemble or sweep,
// checked (shards.hpp: merge_shards) and pooled by the library's pooling,
// into the files one process writes.
#include <cstdio>
#include <filesystem>

#include "cmd_ensemble.hpp"
#include "cmd_sweep.hpp"
#include "pourpack/error.hpp"
#include "pourpack/random.hpp"
#include "pourpack/shards.hpp"

namespace pourpack::cli {

void add_merge_options(CLI::App& cmd, MergeArgs& a) {
    cmd.add_option("dirs", a.dirs, "the shard folders (of `ensemble --shard I/K` or `sweep --shard I/K`), all K of them")
        ->required();
    cmd.add_option("--out", a.out, "output folder: runs.csv and ensemble.json (an ensemble), sweep.csv (a sweep)")
        ->required();
    cmd.add_flag("--ensembles", a.ensembles, "a sweep: also each point's ensemble folder (point-0001, ...)");
    cmd.add_flag("--quiet", a.quiet, "no summary line");
}

namespace {

// Every record must be the run its task stands for, with that run's seed.
void check_records(const std::vector<RunRecord>& records, const std::vector<EnsembleOptions>& points) {
    const std::size_t m = points.front().runs;
    for (std::size_t t = 0; t < records.size(); ++t) {
        const RunRecord& r = records[t];
        const std::uint64_t seed = derive_seed(points[t / m].base.seed, t % m);
        if (r.run != t % m || r.seed != seed)
            throw InputError("merge: the record of task " + std::to_string(t + 1) + " is run " +
                             std::to_string(r.run + 1) + " with seed " + std::to_string(r.seed) + ", expected run " +
                             std::to_string(t % m + 1) + " with seed " + std::to_string(seed));
    }
}

}  // namespace

int run_merge(const MergeArgs& a) {
    MergedShards merged = merge_shards(a.dirs);
    const ShardManifest& m = merged.manifest;
    const std::string file = (std::filesystem::path(a.dirs.front()) / "shard.json").string();
    if (m.study == "ensemble") {
        const nlohmann::json key = nlohmann::json::parse(m.key);
        if (key.size() != 2 || !key.contains("generate") || !key.contains("runs") || !key["runs"].is_number_unsigned())
            throw InputError(file + ": the ensemble's \"key\" is not {generate, runs}");
        const GenerateOptions g = generate_options_from_key(key["generate"].dump(), file);
        const auto runs = key["runs"].get<std::int64_t>();
        const EnsembleOptions options = make_ensemble_options(g, runs, 1);
        if (options.runs != m.tasks) throw InputError(file + ": " + std::to_string(m.tasks) + " tasks for " +
                                                      std::to_string(options.runs) + " runs");
        check_records(merged.records, {options});
        Ensemble e(options);
        e.adopt(std::move(merged.records));
        OutputFolder folder(a.out);
        write_ensemble_files(folder, g, e);
        folder.keep();
        if (!a.quiet) {
            std::printf("merged %zu shards: ", a.dirs.size());
            print_ensemble_line(e, a.out);
        }
        return 0;
    }
    GenerateOptions base;
    std::vector<SweepParameter> parameters;
    std::size_t runs = 0;
    sweep_from_key(m.key, file, base, parameters, runs);
    const std::vector<SweepPoint> points = sweep_grid(base, parameters);
    std::vector<EnsembleOptions> options;
    for (const SweepPoint& p : points)
        options.push_back(make_ensemble_options(p.generate, static_cast<std::int64_t>(runs), 1));
    if (points.size() * runs != m.tasks)
        throw InputError(file + ": " + std::to_string(m.tasks) + " tasks for " + std::to_string(points.size()) +
                         " points of " + std::to_string(runs) + " runs");
    check_records(merged.records, options);
    OutputFolder folder(a.out);
    write_sweep_results(folder, a.out, parameters, points, static_cast<std::int64_t>(runs), std::move(merged.records),
                        a.ensembles);
    folder.keep();
    if (!a.quiet)
        std::printf("merged %zu shards: %zu points x %zu runs -> %s\n", a.dirs.size(), points.size(), runs,
                    (std::filesystem::path(a.out) / "sweep.csv").string().c_str());
    return 0;
}

}  // namespace pourpack::cli
