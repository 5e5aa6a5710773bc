// `pourpack percolate INPUT`: site or bond percolation on a contact network
// (an output folder, or any Matrix Market file with the walls as its last
// four nodes), by the Newman-Ziff algorithm; see docs/percolation.md.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "packing_input.hpp"

namespace pourpack::cli {

struct PercolateArgs {
    std::string input;            // output folder, .mtx file, or particle file
    PackingInputArgs packing;     // a packing from elsewhere: box, dimension, frame, eps
    bool site = false;            // default mode
    bool bond = false;
    std::string runs = "100";
    std::string seed = "1";
    std::string direction = "vertical";  // vertical, horizontal, both
    std::string top_zone = "0";   // in units of Rmax; 0: off
    std::string conducting;       // radius condition, e.g. "r<5"
    std::string at;               // p of the cluster-size distribution; empty: the threshold
    std::string points = "201";   // canonical curve points
    std::string particles;        // positions for a bare .mtx
    std::string out;              // output folder; empty: the input's folder
    bool json = false;            // JSON on stdout instead of the table
    std::int64_t threads = 1;     // worker threads; results do not depend on them
    bool mpi = false;             // the runs spread over the ranks of an MPI job
    bool verbose = false;         // with --mpi: one line per rank on stderr
};

void add_percolate_options(CLI::App& cmd, PercolateArgs& args);
int run_percolate(const PercolateArgs& args);

}  // namespace pourpack::cli
