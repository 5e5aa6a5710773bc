// --mixture R:F,R:F,... (parse_mixture_spec, then RadiusDistribution::mixture
// by number and by area, as make_distribution does). An accepted list must
// give a sound distribution whose radii are the ones listed.
#include <algorithm>
#include <string_view>

#include "distribution_checks.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    const std::string text(reinterpret_cast<const char*>(data), size);
    MixtureSpec m;
    if (!fuzz::accepts("--mixture", [&] { m = parse_mixture_spec(text); })) return 0;
    FUZZ_CHECK(m.radii.size() == m.fractions.size() && !m.radii.empty());
    for (const FractionBasis basis : {FractionBasis::Number, FractionBasis::Area}) {
        DistributionSpec spec;
        spec.mixture = text;
        spec.by = basis == FractionBasis::Area ? "area" : "number";
        RadiusDistribution d;
        if (!fuzz::accepts("--mixture", [&] { d = make_distribution(spec); })) continue;
        FUZZ_CHECK(d.kind() == RadiusDistribution::Kind::Mixture);
        fuzz::check_distribution(d);
        for (const double u : {0.0, 0.3, 0.7, 0.99}) {
            const double r = d.sample(u);
            FUZZ_CHECK(std::find(m.radii.begin(), m.radii.end(), r) != m.radii.end());
        }
    }
    return 0;
}
