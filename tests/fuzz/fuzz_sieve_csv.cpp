// A sieve curve CSV (RadiusDistribution::from_sieve_file, --sieve), by number
// and by area. An accepted file must give a sound distribution.
#include "distribution_checks.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    static const std::string in = fuzz::scratch("sieve.csv");
    fuzz::write_file(in, data, size);
    for (const FractionBasis basis : {FractionBasis::Number, FractionBasis::Area}) {
        RadiusDistribution d;
        if (fuzz::accepts(in, [&] { d = RadiusDistribution::from_sieve_file(in, basis); }))
            fuzz::check_distribution(d);
    }
    return 0;
}
