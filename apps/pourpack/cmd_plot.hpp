// `pourpack plot DIR --what coordination|profile|radius --out FILE`: the plots
// of a packing folder (from its analysis.json, or analysed on the spot when it
// has none, without writing one) or of an ensemble folder (from its
// ensemble.json, pooled, with error bars). The JSON is read back into the
// library's result types; the figures are built from those.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "packing_input.hpp"

namespace pourpack::cli {

struct PlotArgs {
    std::string dir;
    PackingInputArgs input;  // a packing from elsewhere
    std::string out;
    std::string what = "coordination";
    std::string width_px = "900";
    std::string bins;  // radius histogram; empty: automatic
    std::string x, y;  // --what sweep: the parameter and the metric; empty: the first parameter, packing_fraction
    bool quiet = false;
};
void add_plot_options(CLI::App& cmd, PlotArgs& args);
int run_plot(const PlotArgs& args);

}  // namespace pourpack::cli
