// "Nice" axis ticks (1, 2, 5 times a power of ten) and their labels.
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

}  // namespace pourpack::render::detail
