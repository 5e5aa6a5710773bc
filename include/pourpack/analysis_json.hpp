// The JSON forms of the analysis results, as JSON text (one object, compact):
// analysis.json (`pourpack analyze`), the figures of ensemble.json
// (`pourpack ensemble`) and the "defects" object of a packing from elsewhere.
// The command line writes them (indented) and the Python module turns them
// into dicts, so both give the same keys and the same numbers. Objects keep
// their keys sorted; a NaN is null.
#pragma once

#include <string>

#include "pourpack/analysis.hpp"
#include "pourpack/container.hpp"
#include "pourpack/defects.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/folder.hpp"

namespace pourpack {

/// analysis.json: n, dimension, box, packing fractions, window, coordination,
/// wall contacts, by_radius, profiles (docs: README `pourpack analyze`).
std::string analysis_json(const AnalysisResult& a);

/// The container an analysis describes (its box, or cylinder), enough for
/// the walls' names and which of them exist (Container::name_of, has_wall):
/// the keys of analysis.json's wall_contacts.
Container container_of(const AnalysisResult& a);

/// ensemble.json without its "parameters": runs, metrics, the coordination
/// histogram, pooled profiles and boundary_width_rmax.
std::string ensemble_results_json(const Ensemble& e);

/// The "defects" object of analysis.json for a packing from elsewhere: what
/// was read (file, format, box and where it came from) and what was found,
/// particles named by their ids.
std::string defects_json(const DefectReport& d, const LoadedFolder& loaded);

}  // namespace pourpack
