// JSON forms of analysis results (analysis.json, ensemble.json): the
// library's (pourpack/analysis_json.hpp, shared with the Python module) as
// nlohmann::json, and the command line's own text forms.
#pragma once

#include <nlohmann/json.hpp>

#include "pourpack/analysis.hpp"
#include "pourpack/analysis_json.hpp"
#include "pourpack/defects.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/statistics.hpp"

namespace pourpack::cli {

/// analysis.json (pourpack::analysis_json).
nlohmann::json to_json(const AnalysisResult& a);
/// ensemble.json without its parameters (pourpack::ensemble_results_json).
nlohmann::json ensemble_json(const Ensemble& e);
/// The "defects" object of analysis.json (pourpack::defects_json).
nlohmann::json to_json(const DefectReport& d, const LoadedFolder& loaded);

/// runs.csv: run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union
std::string runs_csv(const Ensemble& e);

/// A short human-readable table of one analysis.
std::string analysis_table(const AnalysisResult& a);

}  // namespace pourpack::cli
