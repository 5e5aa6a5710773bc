// sweep.csv (read_sweep_csv, sweep.hpp: the table `plot --what sweep` draws).
// An accepted file must give at least one distinct named parameter, one
// value of each per point, runs >= 1 per point, and the mean and ci95 of
// every ensemble metric for every point.
#include <algorithm>

#include "fuzz_support.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("sweep.csv");
    fuzz::write_file(in, data, size);
    SweepTable t;
    if (!fuzz::accepts(in, [&] { t = read_sweep_csv(in); })) return 0;
    FUZZ_CHECK(!t.parameters.empty() && !t.values.empty());
    for (std::size_t j = 0; j < t.parameters.size(); ++j) {
        FUZZ_CHECK(!t.parameters[j].empty() && t.parameters[j] != "runs");
        FUZZ_CHECK(std::count(t.parameters.begin(), t.parameters.end(), t.parameters[j]) == 1);
    }
    FUZZ_CHECK(t.metrics == ensemble_metric_names());
    FUZZ_CHECK(t.runs.size() == t.values.size());
    for (std::size_t i = 0; i < t.values.size(); ++i) {
        FUZZ_CHECK(t.values[i].size() == t.parameters.size());
        FUZZ_CHECK(t.runs[i] >= 1);
    }
    FUZZ_CHECK(t.mean.size() == t.metrics.size() && t.ci95.size() == t.metrics.size());
    for (std::size_t m = 0; m < t.metrics.size(); ++m)
        FUZZ_CHECK(t.mean[m].size() == t.values.size() && t.ci95[m].size() == t.values.size());
    return 0;
}
