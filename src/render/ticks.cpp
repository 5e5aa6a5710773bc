#include "ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pourpack::render::detail {

double nice_step(double lo, double hi, int target, bool integer) {
    double span = hi - lo;
    if (!(span > 0.0)) span = std::max(1.0, std::abs(hi));
    const double raw = span / std::max(1, target);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / power;
    const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    double step = nice * power;
    if (integer) step = std::max(1.0, std::round(step));
    return step;
}

std::vector<double> ticks_in(double lo, double hi, double step) {
    std::vector<double> out;
    if (!(step > 0.0) || !(hi >= lo)) return out;
    const double slack = 1e-9 * std::max(step, hi - lo);
    for (double k = std::ceil((lo - slack) / step); k * step <= hi + slack && out.size() < 1000; k += 1.0)
        out.push_back(std::abs(k * step) < slack ? 0.0 : k * step);
    return out;
}

std::string tick_label(double value, double step) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

LogTicks log_ticks(double lo, double hi) {
    LogTicks out;
    if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return out;
    const double slack = 1e-9;
    const int k0 = static_cast<int>(std::floor(std::log10(lo))), k1 = static_cast<int>(std::ceil(std::log10(hi)));
    auto inside = [&](double v) { return v >= lo * (1.0 - slack) && v <= hi * (1.0 + slack); };
    int decades = 0;
    for (int k = k0; k <= k1; ++k) decades += inside(std::pow(10.0, k)) ? 1 : 0;
    for (int k = k0; k <= k1 && k - k0 < 400; ++k) {
        const double p = std::pow(10.0, k);
        for (int m = 1; m <= 9; ++m) {
            const double v = m * p;
            if (!inside(v)) continue;
            const bool major = m == 1 || (decades < 2 && (m == 2 || m == 5));
            (major ? out.major : out.minor).push_back(v);
        }
    }
    return out;
}

std::string log_tick_label(double value) {
    char buf[48];
    if (value >= 1e6 || value < 1e-4) std::snprintf(buf, sizeof buf, "%.0e", value);
    else if (value >= 1.0) std::snprintf(buf, sizeof buf, "%.0f", value);
    else std::snprintf(buf, sizeof buf, "%.*f", std::clamp(static_cast<int>(std::ceil(-std::log10(value) - 1e-9)), 1, 9), value);
    return buf;
}

}  // namespace pourpack::render::detail
