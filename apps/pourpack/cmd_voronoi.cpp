// `pourpack voronoi DIR`: the Laguerre (radical) tessellation of a packing
// (voronoi.hpp): voronoi.csv, cells.csv and voronoi.json in DIR (beside a bare
// particle FILE: FILE.voronoi.csv, ...), and a summary table or the JSON.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cmd_plot.hpp"
#include "cmd_render.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "output_folder.hpp"
#include "pourpack/analysis_options.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/spheres.hpp"
#include "pourpack/render/voronoi.hpp"
#include "pourpack/voronoi.hpp"
#include "text_format.hpp"

namespace pourpack::cli {

void add_voronoi_options(CLI::App& cmd, VoronoiArgs& a) {
    cmd.add_option("dir", a.dir,
                   "a packing folder (particles.csv, contacts.mtx, summary.json), or a particle file (.csv, .npy, "
                   ".xyz, LAMMPS .dump)")
        ->required();
    cmd.add_option("--zone", a.zone, "boundary zone of the interior in units of Rmax, as analyze (default: summary.json's, else 4)");
    add_packing_input_options(cmd, a.input);
    cmd.add_flag("--json", a.json, "print voronoi.json to stdout instead of the table");
}

int run_voronoi(const VoronoiArgs& a) {
    // The zone as analyze takes it (the same check and message), checked
    // before anything is read: --zone, else the run's, else 4.
    const AnalyzeOptions texts{a.zone, "0.5", "0.25"};
    make_analysis_options(texts);
    const LoadedInput in = load_input(a.dir, a.input, a.json ? stderr : stdout);
    const LoadedFolder& loaded = in.loaded;
    if (loaded.packing.size() == 0) throw InputError("'" + a.dir + "' holds no particles");
    VoronoiOptions options;
    options.zone = make_analysis_options(texts, loaded.summary.present ? loaded.summary.zone : 4.0).zone;

    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    VoronoiTessellation tessellation(options);
    tessellation.compute(loaded.packing, loaded.graph);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const VoronoiResult& r = tessellation.result();

    // A folder gets DIR/voronoi.csv, ...; a bare file FILE.voronoi.csv, ... beside it.
    const bool folder = std::filesystem::is_directory(a.dir);
    const std::filesystem::path target(a.dir);
    const std::string where = folder ? target.string() : (target.has_parent_path() ? target.parent_path().string() : ".");
    const std::string prefix = folder ? "" : target.filename().string() + ".";
    OutputFolder out(where, "voronoi");
    const std::string json = voronoi_json(r);
    write_voronoi_csv(out.file(prefix + "voronoi.csv"), r, loaded.ids);
    write_cells_csv(out.file(prefix + "cells.csv"), r, loaded.ids);
    io::write_text_file(out.file(prefix + "voronoi.json"), json);
    out.keep();

    if (a.json) {
        std::printf("%s", json.c_str());
        return 0;
    }
    const bool spheres = r.dimension == 3;
    std::printf("%s", format("cells                      %zu   (%s, %s)\n", r.n,
                             spheres ? "radical tessellation, voro++" : "Laguerre diagram, CGAL",
                             r.periodic   ? (spheres ? "periodic in x and y" : "periodic in x")
                             : r.cylinder ? "clipped to the floor, the lid and the cylinder"
                                          : "clipped to the walls")
                          .c_str());
    if (r.cylinder)
        std::printf("%s", format("tiling                     sum of volumes %.10g, cylinder pi %g^2 x %g = %.10g (relative "
                                 "%.2g: approximate, voro++ cuts each cell by one tangent plane of the wall)\n",
                                 r.measure_sum, r.cyl_radius, r.height, r.box_measure, r.tiling_error)
                              .c_str());
    else
        std::printf("%s", format("tiling                     sum of %s %.10g, box %.10g (relative %.2g)\n",
                                 spheres ? "volumes" : "areas", r.measure_sum, r.box_measure, r.tiling_error)
                              .c_str());
    std::printf("%s", format("interior neighbours        mean %.3f  std %.3f  range %u..%u  over %zu %s (zone %g Rmax)\n",
                             r.neighbour_stats.mean, r.neighbour_stats.std, r.neighbour_stats.min, r.neighbour_stats.max,
                             r.interior_n, spheres ? "spheres" : "discs", r.zone)
                          .c_str());
    std::printf("%s", format("interior local fraction    mean %.4f  std %.4f  range %.4f..%.4f\n", r.fraction.mean,
                             r.fraction.std, r.fraction.min, r.fraction.max)
                          .c_str());
    std::printf("%s", format("contacts that are neighbours %zu of %zu (%.6f)%s\n", r.contact_pairs_shared, r.contact_pairs,
                             r.contacts_shared_fraction, r.exceptions.empty() ? "" : ": exceptions in voronoi.json")
                          .c_str());
    if (r.empty_cells || r.centres_outside)
        std::printf("%s", format("warning: %zu empty cells, %zu cells without their centre (overlapping particles)\n",
                                 r.empty_cells, r.centres_outside)
                              .c_str());
    std::printf("%s", format("%s: voronoi.csv, cells.csv, voronoi.json (tessellated in %.3f s, CPU %.3f s)\n", a.dir.c_str(),
                             seconds, cpu)
                          .c_str());
    return 0;
}

namespace {

// The tessellation of a packing for a picture or a plot, with the run's zone.
VoronoiResult tessellate(const LoadedFolder& loaded) {
    if (loaded.packing.size() == 0) throw InputError("the packing holds no particles");
    VoronoiOptions options;
    options.zone = loaded.summary.present ? loaded.summary.zone : 4.0;
    VoronoiTessellation t(options);
    t.compute(loaded.packing, loaded.graph);
    return t.result();
}

}  // namespace

int run_voronoi_render(const RenderArgs& a) {
    render::VoronoiImageOptions options;
    if (a.color == "neighbours" || a.color == "neighbors")
        options.by_neighbours = true;
    else if (a.color != "none" && a.color != "fraction")
        throw InputError("--color with --voronoi: '" + a.color + "' is not one of fraction|neighbours");
    if (!a.frames.empty()) throw InputError("--voronoi draws one picture: not with --frames " + a.frames);
    if (!a.trace.empty()) throw InputError("--voronoi: not with --trace " + a.trace);
    if (!a.scale.empty()) throw InputError("--voronoi: give --width-px, not --scale " + a.scale);
    if (!a.width_px.empty()) {
        const std::uint64_t w = parse_unsigned(a.width_px, "--width-px");
        if (w < 200 || w > 32767) throw InputError("--width-px: '" + a.width_px + "' is not in 200..32767");
        options.width_px = static_cast<int>(w);
    }
    options.legend = !a.no_legend;
    render::image_format(a.out);
    const LoadedInput input = load_input(a.dir, a.input, stderr, a.quiet);
    const LoadedFolder& loaded = input.loaded;
    const Packing& p = loaded.packing;
    if (p.dimension() == 2 && !a.slice.empty())
        throw InputError("--slice " + a.slice + ": slices are of 3D packings, '" + a.dir + "' holds discs");
    const VoronoiResult r = tessellate(loaded);
    if (p.dimension() == 3) {
        options.slice_axis = 2;
        options.slice_at = 0.5 * r.height;
        if (!a.slice.empty()) {
            const render::SphereView view = render::parse_slice(a.slice);
            options.slice_axis = view.slice_axis;
            options.slice_at = view.slice_at;
        }
    }
    render::write_voronoi_image(p, r, options, a.out);
    if (!a.quiet)
        std::printf("%s: Laguerre cells of %zu %s, coloured by %s\n", a.out.c_str(), r.n,
                    p.dimension() == 3 ? "spheres (a slice)" : "discs",
                    options.by_neighbours ? "neighbour count" : "local packing fraction");
    return 0;
}

int run_voronoi_plot(const PlotArgs& a) {
    render::image_format(a.out);
    const std::uint64_t width = parse_unsigned(a.width_px, "--width-px");
    if (width < 200 || width > 32767) throw InputError("--width-px: '" + a.width_px + "' is not in 200..32767");
    const std::filesystem::path file = std::filesystem::path(a.dir) / "voronoi.json";
    render::VoronoiHistograms h;
    if (std::filesystem::is_directory(a.dir) && std::filesystem::exists(file)) {
        // voronoi.json as `pourpack voronoi` wrote it.
        const auto j = nlohmann::json::parse(io::read_text_file(file.string()));
        h.dimension = j.at("dimension").get<int>();
        for (const auto& [k, c] : j.at("neighbours").at("histogram").items())
            h.neighbours[static_cast<std::uint32_t>(parse_unsigned(k, file.string() + " neighbours.histogram"))] =
                c.get<std::size_t>();
        h.neighbours_mean = j.at("neighbours").at("mean").get<double>();
        const auto& phi = j.at("local_packing_fraction");
        h.edges = phi.at("edges").get<std::vector<double>>();
        h.counts = phi.at("counts").get<std::vector<std::size_t>>();
        h.fraction_mean = phi.at("mean").get<double>();
        if (h.edges.size() != h.counts.size() + 1)
            throw InputError(file.string() + ": local_packing_fraction has " + std::to_string(h.edges.size()) +
                             " edges for " + std::to_string(h.counts.size()) + " bins");
    } else {
        const LoadedInput input = load_input(a.dir, a.input, stderr, a.quiet);
        h = render::voronoi_histograms(tessellate(input.loaded));
    }
    render::write_figure(render::voronoi_figure(h), a.out, static_cast<int>(width));
    if (!a.quiet) std::printf("%s: voronoi plot of %s\n", a.out.c_str(), a.dir.c_str());
    return 0;
}

}  // namespace pourpack::cli
