// Parameter sweeps: `pourpack sweep --param radius=3:7 --param radius=3:5
// --param neck=0 --param neck=0.5 ... --runs M`. Each --param adds one value
// of one generate option (so a value may hold commas, as mixtures do); the
// grid is the product of each parameter's values, the first parameter
// varying slowest, and every point is an ensemble of M runs with the same
// master seed (so a point's figures are those of `pourpack ensemble` with its
// options).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pourpack/ensemble.hpp"
#include "pourpack/generate_options.hpp"

namespace pourpack {

struct SweepParameter {
    std::string name;                 ///< a generate option without "--", e.g. "radius"
    std::vector<std::string> values;  ///< in the order given
};

/// The generate options a sweep may vary: dim, width, depth, height, radius,
/// mixture, by, normal, lognormal, sieve, eps, max-failures, count, method,
/// target-fraction, dy, neck, zone.
const std::vector<std::string>& sweep_parameter_names();

/// NAME=VALUE texts grouped by name in the order of first appearance.
/// InputError naming every unknown name, a text without '=' or an empty
/// value, or a value given twice.
std::vector<SweepParameter> parse_sweep_parameters(const std::vector<std::string>& texts);

struct SweepPoint {
    std::vector<std::string> values;  ///< one per parameter
    GenerateOptions generate;         ///< the base options with those values
};

/// The product grid (first parameter slowest). Each point's options are
/// checked (make_deposition_options): InputError naming the point's values.
std::vector<SweepPoint> sweep_grid(const GenerateOptions& base, const std::vector<SweepParameter>& parameters);

/// The study key of a sweep (shards): base options, parameters, runs.
std::string sweep_key_json(const GenerateOptions& base, const std::vector<SweepParameter>& parameters, std::size_t runs);
/// The inverse (InputError naming `file`).
void sweep_from_key(const std::string& key, const std::string& file, GenerateOptions& base,
                    std::vector<SweepParameter>& parameters, std::size_t& runs);

/// sweep.csv: one row per point, the parameters as columns (quoted when they
/// hold a comma or a quote), then runs and METRIC_mean, METRIC_ci95 of every
/// ensemble metric (ensemble_metric_names), numbers as %.17g.
std::string sweep_csv(const std::vector<SweepParameter>& parameters, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleResult>& results);

/// sweep.csv read back (`plot --what sweep`): the parameter columns (their
/// names and each point's values as text), the runs, and per metric the mean
/// and ci95 of every point.
struct SweepTable {
    std::vector<std::string> parameters;           ///< the columns before `runs`
    std::vector<std::vector<std::string>> values;  ///< values[point][parameter]
    std::vector<std::uint64_t> runs;               ///< per point
    std::vector<std::string> metrics;              ///< ensemble_metric_names()
    std::vector<std::vector<double>> mean, ci95;   ///< [metric][point]
};

/// Reads sweep.csv. Strict: the header is at least one parameter (distinct
/// names, none of them `runs`), then `runs` and METRIC_mean,METRIC_ci95 for
/// every metric of ensemble_metric_names() in order; every row has the
/// header's number of fields, a field quoted only as sweep_csv quotes it;
/// runs a whole number >= 1, the other figures numbers (nan allowed); at
/// least one row. InputError naming the file and the line otherwise.
SweepTable read_sweep_csv(const std::string& path);

}  // namespace pourpack
