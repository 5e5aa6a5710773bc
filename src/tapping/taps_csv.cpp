// taps.csv: the compaction curve of `pourpack tap`, written and read back
// (tapping.hpp). One writer and one reader, side by side, so the columns
// cannot drift apart.
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/tapping.hpp"

namespace pourpack {

namespace {

constexpr std::string_view kTapsHeader =
    "tap,amplitude,packing_fraction_interior,coordination_mean,height,moved_mean,moved_fraction,raised,bond_order";
constexpr std::size_t kTapsColumns = 9;

}  // namespace

std::string taps_csv_text(const std::vector<TapRecord>& records) {
    std::string out(kTapsHeader);
    out += '\n';
    char line[256];
    for (const TapRecord& r : records) {
        std::snprintf(line, sizeof line, "%llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%llu,%.17g\n",
                      static_cast<unsigned long long>(r.tap), r.amplitude, r.packing_fraction_interior,
                      r.coordination_mean, r.height, r.moved_mean, r.moved_fraction,
                      static_cast<unsigned long long>(r.raised), r.bond_order);
        out += line;
    }
    return out;
}

void write_taps_csv(const std::string& path, const std::vector<TapRecord>& records) {
    io::write_text_file(path, taps_csv_text(records));
}

std::vector<TapRecord> read_taps_csv(const std::string& path) {
    using io::detail::bad_line;
    using io::detail::quote;
    io::detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) throw InputError(path + ": empty file (taps.csv starts with its header)");
    if (line != kTapsHeader)
        bad_line(path, 1, "the header is " + quote(line) + ", expected '" + std::string(kTapsHeader) + "'");
    std::vector<TapRecord> out;
    std::string_view f[kTapsColumns];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        const std::size_t count = io::detail::split_fields(line, f, kTapsColumns);
        if (count > kTapsColumns) bad_line(path, k, "more than " + std::to_string(kTapsColumns) + " columns");
        if (count < kTapsColumns)
            bad_line(path, k, "expected " + std::to_string(kTapsColumns) + " columns, found " + std::to_string(count));
        TapRecord r;
        if (!io::detail::parse_uint(f[0], r.tap)) bad_line(path, k, "tap " + quote(f[0]) + " is not a whole number");
        if (r.tap != out.size())
            bad_line(path, k, "tap " + quote(f[0]) + " out of order: expected " + std::to_string(out.size()));
        if (!io::detail::parse_double(f[1], r.amplitude) || !std::isfinite(r.amplitude) || r.amplitude < 0.0)
            bad_line(path, k, "amplitude " + quote(f[1]) + " is not a finite number >= 0");
        static constexpr const char* names[] = {"packing_fraction_interior", "coordination_mean", "height",
                                                "moved_mean", "moved_fraction"};
        double* const values[] = {&r.packing_fraction_interior, &r.coordination_mean, &r.height, &r.moved_mean,
                                  &r.moved_fraction};
        for (std::size_t j = 0; j < 5; ++j)
            if (!io::detail::parse_double(f[2 + j], *values[j]))
                bad_line(path, k, std::string(names[j]) + " " + quote(f[2 + j]) + " is not a number");
        if (!io::detail::parse_uint(f[7], r.raised))
            bad_line(path, k, "raised " + quote(f[7]) + " is not a whole number");
        // NaN allowed (no interior particle); else finite and >= 0.
        if (!io::detail::parse_double(f[8], r.bond_order) ||
            (!std::isnan(r.bond_order) && !(std::isfinite(r.bond_order) && r.bond_order >= 0.0)))
            bad_line(path, k, "bond_order " + quote(f[8]) + " is not a finite number >= 0 (or nan)");
        out.push_back(r);
    }
    if (out.empty()) throw InputError(path + ": no line after the header (tap 0, the start, is missing)");
    return out;
}

}  // namespace pourpack
