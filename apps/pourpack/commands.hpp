// The subcommands of the `pourpack` program. Each registers its options on the
// application and returns the exit status from its run function.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "options.hpp"
#include "packing_input.hpp"

namespace pourpack::cli {

int run_generate(const GenerateArgs& args);

struct ValidateArgs {
    std::string dir;
    PackingInputArgs input;  // a packing from elsewhere
    bool quiet = false;
    bool stream = false;     // read the files in chunks (validate_streamed.hpp)
    bool no_stream = false;  // load them whole, whatever their size
};
void add_validate_options(CLI::App& cmd, ValidateArgs& args);
int run_validate(const ValidateArgs& args);

struct AnalyzeArgs {
    std::string dir;
    std::string zone;  // default: the summary's, else 4
    std::string profile_bin = "0.5";
    std::string radial_bin = "0.25";  // cylinder: the radial profile's bin, in Rmax
    PackingInputArgs input;  // a packing from elsewhere: box, dimension, frame, eps
    bool json = false;
    bool rdf = false;     // also rdf.csv (rdf.hpp)
    std::string rdf_max;  // length units; default 5 Rmax
    std::string rdf_bin;  // length units; default 6 Rmin / 121
};
void add_analyze_options(CLI::App& cmd, AnalyzeArgs& args);
int run_analyze(const AnalyzeArgs& args);

struct VoronoiArgs {
    std::string dir;
    std::string zone;  // default: the summary's, else 4
    PackingInputArgs input;
    bool json = false;
};
void add_voronoi_options(CLI::App& cmd, VoronoiArgs& args);
int run_voronoi(const VoronoiArgs& args);
struct RenderArgs;
struct PlotArgs;
/// render --voronoi and plot --what voronoi (cmd_voronoi.cpp).
int run_voronoi_render(const RenderArgs& args);
int run_voronoi_plot(const PlotArgs& args);

struct EnsembleArgs {
    GenerateArgs generate;
    std::int64_t runs = 20;
    std::int64_t threads = 1;
    bool keep = false;
    std::string shard;  // "I/K": only shard I of K's runs, into a shard folder (cmd_ensemble.hpp)
    bool mpi = false;   // spread the runs over the ranks of an MPI job
    bool verbose = false;  // a line per shard or rank on stderr
};
void add_ensemble_options(CLI::App& cmd, EnsembleArgs& args);
int run_ensemble(const EnsembleArgs& args);

struct PaperArgs {
    std::int64_t runs = 20;
    std::int64_t threads = 2;
    std::string seed = "1";
    std::string out = "paper";
    std::string report;  // the Markdown report; empty: OUT/paper-reproduction.md
    bool quiet = false;
    bool mpi = false;     // each case's runs over the ranks of an MPI job
    bool verbose = false;  // with --mpi: one line per rank and case
};
void add_paper_options(CLI::App& cmd, PaperArgs& args);
int run_paper(const PaperArgs& args);

/// Progress on stderr, only when stderr is a terminal.
class Progress {
public:
    /// `what`: the particles counted ("discs" or "spheres").
    explicit Progress(bool enabled, const char* what = "discs");
    void operator()(std::uint64_t placed, std::uint64_t attempts);
    /// A bar for k of n units of work, e.g. ensemble runs.
    void bar(std::size_t k, std::size_t n, const char* what);
    void done();

private:
    bool enabled_;
    const char* what_;
    bool shown_ = false;
};

}  // namespace pourpack::cli
