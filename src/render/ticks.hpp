// "Nice" axis ticks (1, 2, 5 times a power of ten), the decade ticks of log
// axes, and their labels.
#pragma once

#include <string>
#include <vector>

namespace pourpack::render::detail {

/// A tick step for [lo, hi] giving about `target` intervals; with
/// `integer`, at least 1 and a whole number.
double nice_step(double lo, double hi, int target, bool integer = false);
/// The multiples of `step` inside [lo, hi] (with a little slack at the ends).
std::vector<double> ticks_in(double lo, double hi, double step);
/// A tick label with as many decimals as the step needs.
std::string tick_label(double value, double step);

/// The ticks of a log axis on [lo, hi], 0 < lo < hi: `major` the decades
/// 10^k inside (labelled), `minor` m 10^k for m = 2..9. When fewer than two
/// decades fall inside, the 2 and 5 times of each decade are major too
/// (1-2-5), so that an axis always has labels.
struct LogTicks {
    std::vector<double> major, minor;
};
LogTicks log_ticks(double lo, double hi);
/// A log tick's label: "1", "10", "100", ..., "0.1", "0.02"; 1e6 and beyond
/// (and below 1e-4) as "1e+06".
std::string log_tick_label(double value);

}  // namespace pourpack::render::detail
