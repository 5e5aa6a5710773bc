// taps.csv (read_taps_csv, the compaction curve of `pourpack tap`). An
// accepted file must give taps 0, 1, 2, ... in order with finite amplitudes
// >= 0 and bond orders finite and >= 0 or NaN, and write back and read back
// bit for bit.
#include <cmath>

#include "fuzz_support.hpp"
#include "pourpack/tapping.hpp"

namespace {

using namespace pourpack;

bool same_record(const TapRecord& a, const TapRecord& b) {
    return a.tap == b.tap && a.raised == b.raised && fuzz::same(a.amplitude, b.amplitude) &&
           fuzz::same(a.packing_fraction_interior, b.packing_fraction_interior) &&
           fuzz::same(a.coordination_mean, b.coordination_mean) && fuzz::same(a.height, b.height) &&
           fuzz::same(a.moved_mean, b.moved_mean) && fuzz::same(a.moved_fraction, b.moved_fraction) &&
           fuzz::same(a.bond_order, b.bond_order);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string in = fuzz::scratch("taps.csv");
    static const std::string out = fuzz::scratch("taps-again.csv");
    fuzz::write_file(in, data, size);
    std::vector<TapRecord> records;
    if (!fuzz::accepts(in, [&] { records = read_taps_csv(in); })) return 0;
    FUZZ_CHECK(!records.empty());
    for (std::size_t k = 0; k < records.size(); ++k) {
        FUZZ_CHECK(records[k].tap == k);
        FUZZ_CHECK(std::isfinite(records[k].amplitude) && records[k].amplitude >= 0.0);
        FUZZ_CHECK(records[k].locked == 0);
        FUZZ_CHECK(std::isnan(records[k].bond_order) || (std::isfinite(records[k].bond_order) && records[k].bond_order >= 0.0));
    }
    write_taps_csv(out, records);
    const std::vector<TapRecord> back = read_taps_csv(out);
    FUZZ_CHECK(back.size() == records.size());
    for (std::size_t k = 0; k < back.size(); ++k) FUZZ_CHECK(same_record(back[k], records[k]));
    return 0;
}
