// Command-line values turned into library objects, with errors that name the
// option and the bad value.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <string_view>

#include "pourpack/deposition.hpp"
#include "pourpack/distribution.hpp"

namespace pourpack::cli {

/// A finite number, or InputError "OPTION: 'TEXT' is not a number".
double parse_number(std::string_view text, std::string_view option);
/// A whole number 0..2^64-1, or InputError naming the option and the text.
std::uint64_t parse_unsigned(std::string_view text, std::string_view option);
/// --threads checked to be 1..1024 (InputError naming the value).
unsigned checked_threads(std::int64_t threads);
/// A comma-separated list of disc ids, 1-based as in particles.csv
/// (InputError naming the bad entry).
std::vector<std::uint64_t> parse_disc_ids(std::string_view text, std::string_view option);

/// The size-distribution options as given, kept verbatim for summary.json so
/// that `validate` can rebuild the same distribution.
struct DistributionArgs {
    std::string radius;     // "7" or "3:7"; with --normal/--lognormal the truncation range
    std::string mixture;    // "3.5:0.7,7:0.3"
    std::string by = "number";
    std::string normal;     // "MEAN:SD"
    std::string lognormal;  // "MEDIAN:SIGMA"
    std::string sieve;      // path of a cumulative curve (CSV)
};

/// pourpack::make_distribution (distribution.hpp) on these texts.
RadiusDistribution make_distribution(const DistributionArgs& args);
nlohmann::json to_json(const DistributionArgs& args);
DistributionArgs distribution_args_from_json(const nlohmann::json& j);

/// Everything `generate` (and later `ensemble`) takes.
struct GenerateArgs {
    std::int64_t dim = 2;  // 2: discs, 3: spheres
    std::string width = "512";
    std::string depth;   // 3D: empty means the width
    std::string height;  // empty: 512, or open when --count is given
    bool periodic = false;
    DistributionArgs radii;
    std::string seed = "1";
    std::string eps;     // empty: 1e-6 * Rmin
    std::int64_t max_failures = 1000;
    std::int64_t count = -1;  // -1: not given
    std::string method = "exact";
    std::string dy;      // empty: 0.01 * Rmin
    std::string neck;    // empty: hard discs
    std::string trace;   // disc ids whose paths go to trace.csv
    std::string zone_text = "4";
    std::string format = "csv";  // csv (particles.csv + contacts.mtx), npy, or both
    bool dense = false;
    bool no_dense = false;
    bool quiet = false;
    std::string out;
};

void add_generate_options(CLI::App& cmd, GenerateArgs& args);

/// Checked deposition options (InputError on a bad value).
DepositionOptions make_deposition_options(const GenerateArgs& args);
/// The contact gap: --eps or 1e-6 * Rmin.
double contact_eps(const GenerateArgs& args, const RadiusDistribution& radii);
/// The boundary zone in units of Rmax (--zone, default 4).
double zone(const GenerateArgs& args);

}  // namespace pourpack::cli
