// One run of `pourpack percolate` as the command line and the Python module
// make it: the options as the command line spells them (texts) and their
// checks, the network percolated (the lid contacts of the top zone, the
// conducting discs) and percolation.json's figures. Both go through it, so a
// bad value gets the same one-line message and a run the same numbers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/percolation.hpp"

namespace pourpack {

/// Everything `percolate` takes about the computation, as text.
struct PercolateOptions {
    std::string mode = "site";           ///< site or bond
    std::string runs = "100";            ///< 1..100000000
    std::string seed = "1";              ///< 0..2^64-1
    std::string direction = "vertical";  ///< vertical, horizontal, depth, both, all, or a comma list
    std::string top_zone = "0";          ///< in units of Rmax, >= 0; 0: off
    std::string conducting;              ///< radius condition ("r<5"); empty: none
    std::string at;                      ///< p of the cluster sizes, in [0, 1]; empty: the threshold
    std::string points = "201";          ///< canonical curve points, 2..10000000
};

/// The options checked (InputError naming the option and its text), before
/// anything is read: the directions are still names, resolved per dimension
/// by resolve_directions once the network is known.
struct PercolateSettings {
    PercolationOptions percolation;
    std::vector<std::string> directions;  ///< names; "all" alone stands for every direction
    double top_zone = 0.0;
    std::optional<RadiusCondition> conducting;
};
PercolateSettings check_percolate_options(const PercolateOptions& options);

/// The directions of `names` in a `dimension`-D network; InputError naming
/// `input` for depth in 2D.
std::vector<SpanDirection> resolve_directions(const std::vector<std::string>& names, int dimension,
                                              const std::string& input);

/// What one run measured, and on what.
struct PercolationRun {
    explicit PercolationRun(const PercolationOptions& options) : percolation(options) {}
    Percolation percolation;
    std::size_t discs = 0;  ///< of the input network
    std::size_t edges = 0;  ///< of the network percolated (lid contacts added, non-conducting discs removed)
    int dimension = 2;
    bool periodic = false;  ///< positions with a periodic side axis
    /// The top zone (settings.top_zone > 0): Rmax, the highest top, the discs in it.
    double top_zone = 0.0, rmax = 0.0, top = 0.0;
    std::size_t zone_discs = 0;
    std::optional<RadiusCondition> condition;
    std::optional<Conduction> conduction;
};

/// Percolates `graph`: settings.percolation with its directions resolved.
/// `packing` (the graph's discs; may be null for a bare network, then there
/// must be no top zone and no conducting condition) gives the positions;
/// `rmax` the unit of the top zone (the run's Rmax; when not > 0, the
/// packing's largest radius).
/// `job` spreads the runs (threads, processes; newman_ziff.hpp).
PercolationRun run_percolation(const ContactGraph& graph, const Packing* packing, double rmax,
                               const PercolateSettings& settings, const PercolationJob& job = {});

/// percolation.json, as JSON text (one compact object, keys sorted), without
/// what only the command line knows: version, input, input_kind, timings,
/// files.
std::string percolation_json(const PercolationRun& run);

}  // namespace pourpack
