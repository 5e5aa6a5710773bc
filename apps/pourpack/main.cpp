// pourpack: dense random packings of discs by pouring, and their contact
// matrices. A thin command line over the library; see README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "cmd_export.hpp"
#include "cmd_percolate.hpp"
#include "cmd_plot.hpp"
#include "cmd_render.hpp"
#include "cmd_calibrate.hpp"
#include "cmd_sweep.hpp"
#include "cmd_tap.hpp"
#include "commands.hpp"
#include "pourpack/error.hpp"
#include "pourpack/version.hpp"

int main(int argc, char** argv) {
    using namespace pourpack::cli;
    CLI::App app{"pourpack: dense random packings of discs by pouring, with their contact matrices"};
    app.set_version_flag("--version", pourpack::version);
    app.require_subcommand(1);

    // Each command: its options on a subcommand, and the function that runs it.
    std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
    auto add = [&](const char* name, const char* help, auto& args, auto add_options, auto run) {
        CLI::App* cmd = app.add_subcommand(name, help);
        add_options(*cmd, args);
        commands.emplace_back(cmd, [&args, run] { return run(args); });
    };
    GenerateArgs generate;
    ValidateArgs validate;
    AnalyzeArgs analyze;
    EnsembleArgs ensemble;
    PaperArgs paper;
    RenderArgs render;
    PlotArgs plot;
    PercolateArgs percolate;
    ExportArgs export_args;
    VoronoiArgs voronoi;
    TapArgs tap;
    SweepArgs sweep;
    MergeArgs merge;
    CalibrateArgs calibrate;
    add("generate", "pour discs into a box and write the packing and its contacts", generate, add_generate_options,
        run_generate);
    add("validate", "check every invariant of a packing folder (exit 0 when all hold)", validate, add_validate_options,
        run_validate);
    add("analyze", "packing fraction, coordination statistics and boundary profiles of a folder", analyze,
        add_analyze_options, run_analyze);
    add("ensemble", "many independent packings in parallel, with pooled statistics", ensemble, add_ensemble_options,
        run_ensemble);
    add("sweep", "ensembles over a grid of parameter values: sweep.csv (mean and ci95 of every metric per point)", sweep,
        add_sweep_options, run_sweep);
    add("calibrate",
        "interior packing fraction against the rolling angle (ensembles): a calibration file for generate --target-eta",
        calibrate, add_calibrate_options, run_calibrate);
    add("merge", "join the shard folders of `ensemble --shard I/K` (or `sweep --shard`) into one result", merge,
        add_merge_options, run_merge);
    add("paper", "reproduce the paper's table (20 structures of its three cases)", paper, add_paper_options, run_paper);
    add("render", "picture of a packing folder (PNG, SVG, PDF), or the filling process", render, add_render_options,
        run_render);
    add("plot", "plots of a packing or ensemble folder: coordination, profile, radius", plot, add_plot_options, run_plot);
    add("percolate",
        "site/bond percolation on a contact network (Newman-Ziff): thresholds, curves, clusters, fractal dimension",
        percolate, add_percolate_options, run_percolate);
    add("export", "write a packing folder as MATLAB .mat, extended XYZ (OVITO), a LAMMPS data file or VTK .vtp (ParaView)",
        export_args, add_export_options, run_export);
    add("voronoi", "Laguerre (radical) tessellation of a packing: cells, neighbours, local packing fractions", voronoi,
        add_voronoi_options, run_voronoi);
    add("tap", "compaction by tapping: lift, shift and re-settle every particle, N times; taps.csv", tap,
        add_tap_options, run_tap);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "pourpack: %s\n", e.what());
        return 2;
    }
    try {
        for (const auto& [cmd, run] : commands)
            if (cmd->parsed()) return run();
    } catch (const pourpack::InputError& e) {
        std::fprintf(stderr, "pourpack: %s\n", e.what());
        return 2;
    } catch (const nlohmann::json::exception& e) {
        std::fprintf(stderr, "pourpack: malformed JSON: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pourpack: error: %s\n", e.what());
        return 1;
    }
    return 1;
}
