// --conducting EXPR (RadiusCondition::parse). An accepted condition keeps
// its text, has lower <= upper, and selects exactly the radii between them.
#include <cmath>
#include <limits>
#include <string>

#include "fuzz_support.hpp"
#include "pourpack/percolation/conduction.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    const std::string text(reinterpret_cast<const char*>(data), size);
    RadiusCondition c;
    if (!fuzz::accepts("--conducting", [&] { c = RadiusCondition::parse(text); })) return 0;
    FUZZ_CHECK(c.text() == text);
    FUZZ_CHECK(!std::isnan(c.lower) && !std::isnan(c.upper) && c.lower <= c.upper);
    FUZZ_CHECK(std::isfinite(c.lower) || std::isfinite(c.upper));
    const double inf = std::numeric_limits<double>::infinity();
    for (const double r : {c.lower, c.upper, std::nextafter(c.lower, inf), std::nextafter(c.upper, -inf),
                           0.5 * c.lower + 0.5 * c.upper, 1.0, 5.0, -1.0}) {
        if (std::isnan(r)) continue;
        const bool in = r > c.lower && r < c.upper;
        const bool edge = (r == c.lower && c.lower_inclusive) || (r == c.upper && c.upper_inclusive);
        const bool excluded = (r == c.lower && !c.lower_inclusive) || (r == c.upper && !c.upper_inclusive);
        FUZZ_CHECK(c(r) == ((in || edge) && !excluded));
    }
    return 0;
}
