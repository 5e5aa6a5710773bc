#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <filesystem>

#include "analysis_json.hpp"
#include "commands.hpp"
#include "pourpack/analysis.hpp"
#include "pourpack/analysis_options.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/rdf.hpp"
#include "options.hpp"

namespace pourpack::cli {

void add_analyze_options(CLI::App& cmd, AnalyzeArgs& a) {
    cmd.add_option("dir", a.dir,
                   "a packing folder (particles.csv, contacts.mtx, summary.json), or a particle file (.csv, .npy, "
                   ".xyz, LAMMPS .dump)")
        ->required();
    cmd.add_option("--zone", a.zone, "boundary zone in units of Rmax (default: summary.json's, else 4)");
    cmd.add_option("--profile-bin", a.profile_bin, "profile bin width in units of Rmax (default 0.5)");
    cmd.add_option("--radial-bin", a.radial_bin,
                   "cylinder: the radial profile's bin width (distance from the curved wall) in units of Rmax "
                   "(default 0.25); DIR/radial_profile.csv");
    add_packing_input_options(cmd, a.input);
    cmd.add_flag("--json", a.json, "print analysis.json to stdout instead of the table");
    cmd.add_flag("--rdf", a.rdf,
                 "also the radial distribution function g(r) of the interior centres: DIR/rdf.csv (r,g)");
    cmd.add_option("--rdf-max", a.rdf_max, "with --rdf: the largest r, in length units (default 5 Rmax)");
    cmd.add_option("--rdf-bin", a.rdf_bin, "with --rdf: the bin width, in length units (default 6 Rmin / 121, about Rmin / 20)");
}

int run_analyze(const AnalyzeArgs& a) {
    const AnalyzeOptions texts{a.zone, a.profile_bin, a.radial_bin};
    make_analysis_options(texts);  // every option is checked before anything is read
    RdfOptions rdf_options;
    for (const auto& [text, name, value] : {std::tuple{&a.rdf_max, "--rdf-max", &rdf_options.r_max},
                                            std::tuple{&a.rdf_bin, "--rdf-bin", &rdf_options.bin}}) {
        if (text->empty()) continue;
        if (!a.rdf) throw InputError(std::string(name) + " " + *text + ": needs --rdf");
        *value = parse_number(*text, name);
        if (!(std::isfinite(*value) && *value > 0.0))
            throw InputError(std::string(name) + ": '" + *text + "' is not a positive number");
    }
    // What a packing from elsewhere has wrong comes first: on stdout before
    // the table, on stderr when stdout is the JSON.
    const LoadedInput in = load_input(a.dir, a.input, a.json ? stderr : stdout);
    const LoadedFolder& loaded = in.loaded;
    if (loaded.packing.size() == 0) throw InputError("'" + a.dir + "' holds no particles");
    // The zone: --zone, else the run's, else 4.
    PackingAnalysis analysis(make_analysis_options(texts, loaded.summary.present ? loaded.summary.zone : 4.0));
    analysis.compute(loaded.packing, loaded.graph);
    // g(r) before any file is written: a bad r_max / bin fails cleanly.
    rdf_options.zone = analysis.result().zone;
    RadialDistribution rdf(rdf_options);
    if (a.rdf) rdf.compute(loaded.packing);
    nlohmann::json j = to_json(analysis.result());
    if (in.defects) j["defects"] = to_json(*in.defects, loaded);
    // A folder gets DIR/analysis.json; a bare file FILE.analysis.json beside it.
    const std::filesystem::path target = std::filesystem::is_directory(a.dir)
                                             ? std::filesystem::path(a.dir) / "analysis.json"
                                             : std::filesystem::path(a.dir + ".analysis.json");
    if (a.rdf)
        write_rdf_csv(std::filesystem::is_directory(a.dir) ? (std::filesystem::path(a.dir) / "rdf.csv").string()
                                                           : a.dir + ".rdf.csv",
                      rdf);
    if (analysis.result().cylinder)
        io::write_text_file(std::filesystem::is_directory(a.dir)
                                ? (std::filesystem::path(a.dir) / "radial_profile.csv").string()
                                : a.dir + ".radial_profile.csv",
                            radial_profile_csv(analysis.result().radial_profile));
    io::write_text_file(target.string(), j.dump(2) + "\n");
    if (a.json)
        std::printf("%s\n", j.dump(2).c_str());
    else
        std::printf("%s", analysis_table(analysis.result()).c_str());
    return 0;
}

}  // namespace pourpack::cli
