#include "cmd_sweep.hpp"

#include <cstdio>
#include <filesystem>

#include "cmd_ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/shards.hpp"

namespace pourpack::cli {

void add_sweep_options(CLI::App& cmd, SweepArgs& a) {
    add_ensemble_options(cmd, a.ensemble);
    cmd.add_option("--param", a.params,
                   "NAME=VALUE: one value of one generate option (repeat it: --param radius=3:7 --param radius=3:5 "
                   "--param neck=0.5); the grid is the product of every parameter's values")
        ->required();
    cmd.add_flag("--ensembles", a.ensembles, "also write each point's ensemble folder (point-0001, ...: runs.csv, ensemble.json)");
}

namespace {

std::string point_folder_name(std::size_t point) {
    char name[32];
    std::snprintf(name, sizeof name, "point-%04zu", point + 1);
    return name;
}

}  // namespace

void write_sweep_results(OutputFolder& folder, const std::string& out, const std::vector<SweepParameter>& parameters,
                         const std::vector<SweepPoint>& points, std::int64_t runs, std::vector<RunRecord> records,
                         bool ensembles) {
    const auto m = static_cast<std::size_t>(runs);
    std::vector<EnsembleResult> results;
    for (std::size_t p = 0; p < points.size(); ++p) {
        Ensemble e(make_ensemble_options(points[p].generate, runs, 1));
        e.adopt(std::vector<RunRecord>(std::make_move_iterator(records.begin() + static_cast<std::ptrdiff_t>(p * m)),
                                       std::make_move_iterator(records.begin() + static_cast<std::ptrdiff_t>((p + 1) * m))));
        if (ensembles) {
            OutputFolder point((std::filesystem::path(out) / point_folder_name(p)).string());
            write_ensemble_files(point, points[p].generate, e);
            point.keep();
        }
        results.push_back(e.result());
    }
    io::write_text_file(folder.file("sweep.csv"), sweep_csv(parameters, points, results));
}

int run_sweep(const SweepArgs& a) {
    const EnsembleArgs& ea = a.ensemble;
    StudyRunner runner(ea.shard, ea.mpi, ea.verbose);
    std::vector<SweepParameter> parameters;
    std::vector<SweepPoint> points;
    std::vector<EnsembleOptions> options;
    if (!runner.check([&] {
            if (ea.keep) throw InputError("--keep: not for sweep (--ensembles writes each point's ensemble folder)");
            parameters = parse_sweep_parameters(a.params);
            points = sweep_grid(ea.generate, parameters);
            for (const SweepPoint& p : points) options.push_back(make_ensemble_options(p.generate, ea.runs, ea.threads));
        }))
        return runner.status();
    runner.open(ea.generate.out);
    Progress progress(!ea.generate.quiet && !ea.mpi);
    for (std::size_t p = 0; p < options.size(); ++p)
        options[p].progress = [&, p](std::size_t k, std::size_t n) {
            progress.bar(p * n + k, n * options.size(), "pourpack sweep");
        };
    const auto records =
        runner.run(options, "sweep", sweep_key_json(ea.generate, parameters, static_cast<std::size_t>(ea.runs)));
    progress.done();
    if (!records) {
        if (runner.sharded() && !ea.generate.quiet) std::printf("%s\n", runner.summary().c_str());
        return runner.status();
    }
    write_sweep_results(runner.folder(), ea.generate.out, parameters, points, ea.runs, *records, a.ensembles);
    runner.folder().keep();
    if (!ea.generate.quiet)
        std::printf("%zu points x %lld runs -> %s\n", points.size(), static_cast<long long>(ea.runs),
                    (std::filesystem::path(ea.generate.out) / "sweep.csv").string().c_str());
    return 0;
}

}  // namespace pourpack::cli
