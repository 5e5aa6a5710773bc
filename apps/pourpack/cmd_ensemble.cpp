#include <cstdio>

#include "analysis_json.hpp"
#include "commands.hpp"
#include "output_folder.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/ensemble_folders.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/io.hpp"
#include "pourpack/packing_writer.hpp"

namespace pourpack::cli {

void add_ensemble_options(CLI::App& cmd, EnsembleArgs& a) {
    add_generate_options(cmd, a.generate);
    cmd.add_option("--runs", a.runs, "number of independent structures (default 20)");
    cmd.add_option("--threads", a.threads, "worker threads (default 1); results do not depend on it");
    cmd.add_flag("--keep", a.keep, "keep each run's packing folder (run-0001, ...)");
}

int run_ensemble(const EnsembleArgs& a) {
    EnsembleOptions options = make_ensemble_options(a.generate, a.runs, a.threads);
    OutputFolder folder(a.generate.out);
    if (a.keep) keep_run_folders(options, a.generate, a.generate.out);
    Progress progress(!a.generate.quiet);
    options.progress = [&](std::size_t k, std::size_t n) { progress.bar(k, n, "pourpack ensemble"); };

    Ensemble ensemble(options);
    ensemble.compute();
    progress.done();
    io::write_text_file(folder.file("runs.csv"), runs_csv(ensemble));
    nlohmann::json j = ensemble_json(ensemble);
    j["parameters"] = {{"width", options.base.box.width},
                       {"height", options.base.box.has_lid() ? nlohmann::json(options.base.box.height) : nlohmann::json()},
                       {"distribution", to_json(a.generate.radii)},
                       {"distribution_description", options.base.radii.describe()},
                       {"seed", options.base.seed},
                       {"runs", options.runs},
                       {"max_failures", options.base.max_failures},
                       {"count", options.base.count},
                       {"method", a.generate.method},
                       {"eps", options.eps},
                       {"neck", options.base.neck},
                       {"zone", options.analysis.zone}};
    io::write_text_file(folder.file("ensemble.json"), j.dump(2) + "\n");
    folder.keep();
    if (!a.generate.quiet) {
        const auto& m = ensemble.metrics();
        std::printf("%zu runs: n %.1f +- %.1f, packing fraction %.4f +- %.4f, interior f %.3f +- %.3f (95%% CI) -> %s\n",
                    options.runs, m.at("n").mean, m.at("n").ci95, m.at("packing_fraction").mean,
                    m.at("packing_fraction").ci95, m.at("f_mean").mean, m.at("f_mean").ci95, a.generate.out.c_str());
    }
    return 0;
}

}  // namespace pourpack::cli
