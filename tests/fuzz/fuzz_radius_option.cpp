// The size-distribution options as text (make_distribution): --radius and,
// with it, --normal, --lognormal, --by and --mixture. The input's lines are
// the options' values in that order (missing lines: not given):
//   line 1 --radius, 2 --normal, 3 --lognormal, 4 --by (empty: number), 5 --mixture.
// --sieve (a path) is never given: the sieve_csv harness reads the files.
// An accepted set must give a sound distribution; a rejection names an option.
#include <string_view>

#include "distribution_checks.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    std::string_view text(reinterpret_cast<const char*>(data), size);
    DistributionSpec spec;
    std::string* const fields[5] = {&spec.radius, &spec.normal, &spec.lognormal, &spec.by, &spec.mixture};
    for (std::string* f : fields) {
        const std::size_t nl = text.find('\n');
        *f = std::string(text.substr(0, nl));
        if (nl == std::string_view::npos) {
            text = {};
            break;
        }
        text.remove_prefix(nl + 1);
    }
    if (spec.by.empty()) spec.by = "number";
    RadiusDistribution d;
    if (fuzz::accepts("--", [&] { d = make_distribution(spec); })) fuzz::check_distribution(d);
    return 0;
}
