// Command-line values turned into library objects, with errors that name the
// option and the bad value. The checks of the generate options live in the
// library (pourpack/generate_options.hpp), shared with the Python module.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <string_view>

#include "pourpack/deposition.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/generate_options.hpp"

namespace pourpack::cli {

/// A finite number, or InputError "OPTION: 'TEXT' is not a number".
double parse_number(std::string_view text, std::string_view option);
using pourpack::checked_threads;
using pourpack::parse_disc_ids;
using pourpack::parse_unsigned;

/// The size-distribution options as given (--radius, --mixture, --by,
/// --normal, --lognormal, --sieve), kept verbatim for summary.json so that
/// `validate` can rebuild the same distribution.
using DistributionArgs = DistributionSpec;

/// pourpack::make_distribution (distribution.hpp) on these texts.
using pourpack::make_distribution;
nlohmann::json to_json(const DistributionArgs& args);
DistributionArgs distribution_args_from_json(const nlohmann::json& j);

/// Everything `generate` (and `ensemble`) takes: the library's options plus
/// what only the command line has.
struct GenerateArgs : GenerateOptions {
    bool quiet = false;
    std::string out;
};

void add_generate_options(CLI::App& cmd, GenerateArgs& args);

using pourpack::contact_eps;
using pourpack::make_deposition_options;
/// The boundary zone in units of Rmax (--zone, default 4).
inline double zone(const GenerateOptions& args) { return boundary_zone(args); }

}  // namespace pourpack::cli
