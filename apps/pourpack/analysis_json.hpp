// JSON forms of analysis results (analysis.json, ensemble.json).
#pragma once

#include <nlohmann/json.hpp>

#include "pourpack/analysis.hpp"
#include "pourpack/defects.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/statistics.hpp"

namespace pourpack::cli {

nlohmann::json to_json(const CoordinationSummary& s);
nlohmann::json to_json(const AnalysisResult& a);
nlohmann::json to_json(const Estimate& e);
nlohmann::json ensemble_json(const Ensemble& e);
/// The "defects" object of analysis.json for a packing from elsewhere: what
/// was read (file, format, box and where it came from) and what was found,
/// particles named by their ids.
nlohmann::json to_json(const DefectReport& d, const LoadedFolder& loaded);

/// runs.csv: run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union
std::string runs_csv(const Ensemble& e);

/// A short human-readable table of one analysis.
std::string analysis_table(const AnalysisResult& a);

}  // namespace pourpack::cli
