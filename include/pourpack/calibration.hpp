// A packing fraction the user chooses (issue 16, item 4; docs/containers.md):
// the interior packing fraction of a pour, measured against the rolling
// angle (rolling friction, deposition.hpp) by ensembles for one container and
// size distribution, is a calibration; `generate --target-eta ETA` (and
// `ensemble`) takes the angle for ETA from it, never from runs of its own.
// Calibrations of the common cases ship with the program (data/calibration,
// built in); `pourpack calibrate` makes one for any other case.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/deposition.hpp"
#include "pourpack/generate_options.hpp"

namespace pourpack {

struct CalibrationPoint {
    double rolling_angle = 0.0;  ///< degrees
    double mean = 0.0;           ///< interior packing fraction, mean over the runs
    double ci95 = 0.0;           ///< half-width of its 95 % interval (Student t)
};

struct Calibration {
    /// What the packing fraction depends on besides the angle
    /// (calibration_key): a run matches when its key is the same text.
    std::string key;
    std::size_t runs = 0;     ///< structures per angle
    std::string seed = "1";   ///< the ensembles' seed
    std::vector<CalibrationPoint> points;  ///< increasing angle, strictly decreasing mean
    std::string source;       ///< where it was read from (messages, summaries)

    /// The lowest and highest interior packing fraction it reaches.
    double lowest() const noexcept { return points.back().mean; }
    double highest() const noexcept { return points.front().mean; }
    /// The angle for `eta`, linear between the two points around it;
    /// InputError naming the reachable range when eta is outside it.
    double angle_for(double eta) const;
    /// The mean and interval at `angle`, linear between points.
    CalibrationPoint at(double angle) const;
};

/// The key of a run: dimension, box, periodicity, size distribution, count,
/// stop rule, method, neck and the interior zone (not the seed, the contact
/// gap, the formats nor the angle).
std::string calibration_key(const DepositionOptions& deposition, double zone);

/// The calibration file's text (JSON) and its strict reader (InputError
/// naming `name` and the bad value; fuzzed: tests/fuzz calibration_json).
std::string calibration_json(const Calibration& c);
Calibration parse_calibration(std::string_view text, const std::string& name);

/// The calibrations built into the program (data/calibration/*.json).
const std::vector<Calibration>& shipped_calibrations();

/// Measures a calibration: an ensemble of `runs` structures of `options`
/// (whose rolling_angle and target_eta must be empty) at each angle
/// (increasing, in [0, 90)), on `threads` threads; progress(k, n) after
/// each angle. InputError when the means do not fall strictly.
Calibration calibrate(const GenerateOptions& options, const std::vector<double>& angles, std::int64_t runs,
                      std::int64_t threads, const std::function<void(std::size_t, std::size_t)>& progress = {});

/// What a target packing fraction resolved to.
struct TargetChoice {
    double target = 0.0;         ///< the interior packing fraction asked for
    double rolling_angle = 0.0;  ///< degrees, from the calibration
    CalibrationPoint expected;   ///< the calibration's mean and interval there
    std::size_t runs = 0;        ///< the calibration's structures per angle
    std::string source;          ///< the calibration's origin
};

/// For options with a target_eta: the calibration of their key (the file
/// options.calibration, else a shipped one) and the angle it gives.
/// InputError when no calibration matches, when a rolling angle is given
/// too, or when the target lies outside the calibration's range (denser
/// than the frictionless pour: that needs compaction, not friction).
TargetChoice choose_rolling_angle(const GenerateOptions& options, const DepositionOptions& deposition);

}  // namespace pourpack
