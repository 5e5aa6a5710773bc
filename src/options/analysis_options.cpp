#include "pourpack/analysis_options.hpp"

#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

AnalysisOptions make_analysis_options(const AnalyzeOptions& a, double zone_default) {
    AnalysisOptions options;
    options.zone = zone_default;
    if (!a.zone.empty()) {
        options.zone = parse_option_number(a.zone, "--zone");
        if (!(options.zone >= 0 && options.zone <= 1e6)) throw InputError("--zone must be in [0, 1e6], got " + a.zone);
    }
    options.profile_bin = parse_option_number(a.profile_bin, "--profile-bin");
    if (options.profile_bin <= 0) throw InputError("--profile-bin must be > 0, got " + a.profile_bin);
    options.radial_bin = parse_option_number(a.radial_bin, "--radial-bin");
    if (!(options.radial_bin > 0)) throw InputError("--radial-bin must be > 0, got " + a.radial_bin);
    return options;
}

}  // namespace pourpack
