#include "cmd_export.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "pourpack/error.hpp"
#include "pourpack/export.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/output_folder.hpp"

namespace pourpack::cli {

void add_export_options(CLI::App& cmd, ExportArgs& a) {
    cmd.add_option("dir", a.dir, "a packing folder (particles.csv or .npy, contacts.mtx or .npy, summary.json)")
        ->required();
    cmd.add_option("--to", a.to,
                   "mat (MATLAB/Octave v5), xyz (extended XYZ, OVITO), lammps (data file, atom_style sphere), "
                   "vtp (VTK PolyData, ParaView)")
        ->required();
    cmd.add_option("--out", a.out, "the file (default DIR/packing.mat, .xyz, .data or .vtp)");
    cmd.add_flag("--quiet", a.quiet, "print nothing on success");
}

int run_export(const ExportArgs& a) {
    using clock = std::chrono::steady_clock;
    io::ExportFormat format;
    try {
        format = io::parse_export_format(a.to);
    } catch (const InputError& e) {
        throw InputError(std::string("--to: ") + e.what());
    }
    const std::string out = a.out.empty() ? (std::filesystem::path(a.dir) / io::export_file_name(format)).string() : a.out;

    const auto start = clock::now();
    const LoadedFolder loaded = load_folder(a.dir);
    const auto loaded_at = clock::now();
    // What killed runs left beside the file goes first, as in every output
    // folder (pourpack/output_folder.hpp).
    const std::filesystem::path parent = std::filesystem::path(out).parent_path();
    OutputFolder::remove_stale_temporaries(parent.empty() ? std::filesystem::path(".") : parent);
    io::write_export(format, out, loaded.packing, loaded.graph, loaded.packing.box, io::export_metadata(loaded));
    const auto written_at = clock::now();

    if (!a.quiet) {
        std::error_code ec;
        const auto bytes = std::filesystem::file_size(out, ec);
        const double write_s = std::chrono::duration<double>(written_at - loaded_at).count();
        const double mb = ec ? 0.0 : static_cast<double>(bytes) / 1e6;
        std::printf("%s: %zu %s, %zu contacts, %.1f MB written in %.3f s (%.0f MB/s; reading the folder %.3f s)\n",
                    out.c_str(), loaded.packing.size(), loaded.packing.dimension() == 3 ? "spheres" : "discs",
                    loaded.graph.edges().size(), mb, write_s, write_s > 0 ? mb / write_s : 0.0,
                    std::chrono::duration<double>(loaded_at - start).count());
    }
    return 0;
}

}  // namespace pourpack::cli
