// The options of `pourpack analyze` as the command line spells them (texts),
// and their one checked conversion into AnalysisOptions. The command line and
// the Python module both go through it, so a bad value gets the same one-line
// message naming the option (--zone, --profile-bin, --radial-bin) wherever it comes from.
#pragma once

#include <string>

#include "pourpack/analysis.hpp"

namespace pourpack {

struct AnalyzeOptions {
    std::string zone;                 ///< boundary zone in units of Rmax; empty: the default
    std::string profile_bin = "0.5";  ///< profile bin width in units of Rmax
    std::string radial_bin = "0.25";  ///< cylinder: radial profile bin width in units of Rmax
};

/// Checked analysis options (InputError naming the option and its text):
/// zone in [0, 1e6] (`zone_default` when empty: the run's, else 4), profile
/// bin > 0.
AnalysisOptions make_analysis_options(const AnalyzeOptions& options, double zone_default = 4.0);

}  // namespace pourpack
