#include "pourpack/ensemble_folders.hpp"

#include <cstdio>
#include <filesystem>

#include "pourpack/output_folder.hpp"
#include "pourpack/packing_writer.hpp"

namespace pourpack {

std::string run_folder_name(std::size_t run) {
    char name[32];
    std::snprintf(name, sizeof name, "run-%04zu", run + 1);
    return name;
}

void keep_run_folders(EnsembleOptions& options, const GenerateOptions& generate, const std::string& folder) {
    const double eps = options.eps, zone = options.analysis.zone;
    options.on_run = [=](std::size_t run, std::uint64_t, const Deposition& d, const ContactGraph& g,
                         const AnalysisResult&) {
        OutputFolder run_folder((std::filesystem::path(folder) / run_folder_name(run)).string());
        const PackingFiles files = packing_files(generate, g.nodes());
        const PackingRun record = packing_run(d, generate.radii, eps, zone);
        write_packing_folder(run_folder, d.packing(), g, packing_summary(d.packing(), g, record, files.dense), files);
        run_folder.keep();
    };
}

}  // namespace pourpack
