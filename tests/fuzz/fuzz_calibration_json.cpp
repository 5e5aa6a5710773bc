// Calibration files (parse_calibration, calibration.hpp: what generate
// --target-eta reads). An accepted file has 2 or more points, angles in
// [0, 90) strictly increasing, means in (0, 1) strictly falling, intervals
// in [0, 1); every target in its range gives an angle within the points'
// angles, and its written text reads back to the same calibration.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "fuzz_support.hpp"
#include "pourpack/calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Calibration c;
    if (!fuzz::accepts("calibration.json", [&] { c = parse_calibration(text, "calibration.json"); })) return 0;
    FUZZ_CHECK(c.points.size() >= 2);
    for (std::size_t k = 0; k < c.points.size(); ++k) {
        const CalibrationPoint& p = c.points[k];
        FUZZ_CHECK(p.rolling_angle >= 0.0 && p.rolling_angle < 90.0);
        FUZZ_CHECK(p.mean > 0.0 && p.mean < 1.0 && p.ci95 >= 0.0 && p.ci95 < 1.0);
        if (k) FUZZ_CHECK(p.rolling_angle > c.points[k - 1].rolling_angle && p.mean < c.points[k - 1].mean);
    }
    for (const double f : {0.0, 0.3, 0.5, 0.9, 1.0}) {
        const double eta = std::clamp(c.lowest() + f * (c.highest() - c.lowest()), c.lowest(), c.highest());
        const double a = c.angle_for(eta);
        FUZZ_CHECK(a >= c.points.front().rolling_angle && a <= c.points.back().rolling_angle);
        const CalibrationPoint at = c.at(a);
        FUZZ_CHECK(std::isfinite(at.mean) && std::isfinite(at.ci95));
    }
    const Calibration back = parse_calibration(calibration_json(c), "written");
    FUZZ_CHECK(back.key == c.key && back.runs == c.runs && back.seed == c.seed && back.points.size() == c.points.size());
    for (std::size_t k = 0; k < c.points.size(); ++k)
        FUZZ_CHECK(back.points[k].rolling_angle == c.points[k].rolling_angle && back.points[k].mean == c.points[k].mean &&
                   back.points[k].ci95 == c.points[k].ci95);
    return 0;
}
