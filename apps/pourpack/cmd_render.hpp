// `pourpack render DIR --out FILE.png|.svg|.pdf`: the picture of a packing
// folder; with --frames K, a folder of K snapshots of the filling process and
// their contact sheet.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "packing_input.hpp"

namespace pourpack::cli {

struct RenderArgs {
    std::string dir;
    PackingInputArgs input;  // a packing from elsewhere
    std::string out;
    std::string color = "none";
    bool contacts = false;
    std::string scale;     // empty: the default size rule
    std::string width_px;  // empty: from the scale
    std::string frames;    // empty: one picture
    std::string trace;     // disc ids or "all": paths from trace.csv
    std::string slice;     // 3D: "z=VALUE" (or x=, y=): the circles that plane cuts
    bool no_legend = false;
    bool voronoi = false;  // the Laguerre cells (cmd_voronoi.cpp)
    bool quiet = false;
};
void add_render_options(CLI::App& cmd, RenderArgs& args);
int run_render(const RenderArgs& args);

}  // namespace pourpack::cli
