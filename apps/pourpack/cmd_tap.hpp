// `pourpack tap DIR --taps N --amplitude A --out DIR2`: compaction by tapping
// (SPEC section 8, pourpack/tapping.hpp). DIR2 is a complete packing folder
// (the last tap's packing, in its re-settling order, so `validate` holds)
// with taps.csv, one line per tap; with --every K a snapshot folder
// DIR2/tap-NNNNNN every K taps.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace pourpack::cli {

struct TapArgs {
    std::string dir;
    std::uint64_t taps = 0;      // 0: the length of an amplitude list
    std::string amplitude;       // A, A0:A1 (a ramp) or A1,A2,... (one per tap)
    std::string order = "height";
    std::uint64_t seed = 1;
    std::uint64_t every = 0;     // snapshots every K taps (0: none)
    std::string zone;            // default: the summary's
    std::string format = "csv";
    std::string out;
    bool quiet = false;
};
void add_tap_options(CLI::App& cmd, TapArgs& args);
int run_tap(const TapArgs& args);

}  // namespace pourpack::cli
