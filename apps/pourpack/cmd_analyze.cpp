#include <cstdio>
#include <filesystem>

#include "analysis_json.hpp"
#include "commands.hpp"
#include "pourpack/analysis.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"

namespace pourpack::cli {

void add_analyze_options(CLI::App& cmd, AnalyzeArgs& a) {
    cmd.add_option("dir", a.dir, "a packing folder (particles.csv, contacts.mtx, summary.json)")->required();
    cmd.add_option("--zone", a.zone, "boundary zone in units of Rmax (default: summary.json's, else 4)");
    cmd.add_option("--profile-bin", a.profile_bin, "profile bin width in units of Rmax (default 0.5)");
    cmd.add_option("--width", a.width, "box width, for a packing without summary.json");
    cmd.add_option("--height", a.height, "box height, for a packing without summary.json (default: open top)");
    cmd.add_option("--eps", a.eps, "contact gap when contacts.mtx is missing (default 1e-6 * Rmin)");
    cmd.add_flag("--json", a.json, "print analysis.json to stdout instead of the table");
}

int run_analyze(const AnalyzeArgs& a) {
    AnalysisOptions options;
    if (!a.zone.empty()) {
        options.zone = parse_number(a.zone, "--zone");
        if (!(options.zone >= 0 && options.zone <= 1e6)) throw InputError("--zone must be in [0, 1e6], got " + a.zone);
    }
    options.profile_bin = parse_number(a.profile_bin, "--profile-bin");
    if (options.profile_bin <= 0) throw InputError("--profile-bin must be > 0, got " + a.profile_bin);
    FolderLoadOptions load;
    if (!a.width.empty()) load.width = parse_number(a.width, "--width");
    if (!a.height.empty()) load.height = parse_number(a.height, "--height");
    if (!a.eps.empty()) load.eps = parse_number(a.eps, "--eps");
    const LoadedFolder loaded = load_folder(a.dir, load);
    if (loaded.packing.size() == 0) throw InputError("'" + a.dir + "' holds no discs");
    if (a.zone.empty()) options.zone = loaded.summary.present ? loaded.summary.zone : 4.0;
    PackingAnalysis analysis(options);
    analysis.compute(loaded.packing, loaded.graph);
    const nlohmann::json j = to_json(analysis.result());
    io::write_text_file((std::filesystem::path(a.dir) / "analysis.json").string(), j.dump(2) + "\n");
    if (a.json)
        std::printf("%s\n", j.dump(2).c_str());
    else
        std::printf("%s", analysis_table(analysis.result()).c_str());
    return 0;
}

}  // namespace pourpack::cli
