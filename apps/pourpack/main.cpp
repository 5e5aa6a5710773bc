// pourpack: dense random packings of discs by pouring, and their contact
// matrices. A thin command line over the library; see README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>

#include "cmd_percolate.hpp"
#include "cmd_plot.hpp"
#include "cmd_render.hpp"
#include "commands.hpp"
#include "pourpack/error.hpp"
#include "pourpack/version.hpp"

int main(int argc, char** argv) {
    using namespace pourpack::cli;
    CLI::App app{"pourpack: dense random packings of discs by pouring, with their contact matrices"};
    app.set_version_flag("--version", pourpack::version);
    app.require_subcommand(1);

    GenerateArgs generate;
    CLI::App* gen = app.add_subcommand("generate", "pour discs into a box and write the packing and its contacts");
    add_generate_options(*gen, generate);

    ValidateArgs validate;
    CLI::App* val = app.add_subcommand("validate", "check every invariant of a packing folder (exit 0 when all hold)");
    add_validate_options(*val, validate);

    AnalyzeArgs analyze;
    CLI::App* ana = app.add_subcommand("analyze", "packing fraction, coordination statistics and boundary profiles of a folder");
    add_analyze_options(*ana, analyze);

    EnsembleArgs ensemble;
    CLI::App* ens = app.add_subcommand("ensemble", "many independent packings in parallel, with pooled statistics");
    add_ensemble_options(*ens, ensemble);

    PaperArgs paper;
    CLI::App* pap = app.add_subcommand("paper", "reproduce the paper's table (20 structures of its three cases)");
    add_paper_options(*pap, paper);

    RenderArgs render;
    CLI::App* ren = app.add_subcommand("render", "picture of a packing folder (PNG, SVG, PDF), or the filling process");
    add_render_options(*ren, render);

    PlotArgs plot;
    CLI::App* plo = app.add_subcommand("plot", "plots of a packing or ensemble folder: coordination, profile, radius");
    add_plot_options(*plo, plot);

    PercolateArgs percolate;
    CLI::App* perc = app.add_subcommand(
        "percolate", "site/bond percolation on a contact network (Newman-Ziff): thresholds, curves, clusters, fractal dimension");
    add_percolate_options(*perc, percolate);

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
        if (gen->parsed()) return run_generate(generate);
        if (val->parsed()) return run_validate(validate);
        if (ana->parsed()) return run_analyze(analyze);
        if (ens->parsed()) return run_ensemble(ensemble);
        if (pap->parsed()) return run_paper(paper);
        if (perc->parsed()) return run_percolate(percolate);
        if (ren->parsed()) return run_render(render);
        if (plo->parsed()) return run_plot(plot);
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
