// `pourpack calibrate [generate options] --angles A,B,... --runs N --out FILE`:
// the interior packing fraction against the rolling angle, an ensemble of N
// structures at each angle (pourpack/calibration.hpp), written as the
// calibration file that `generate --target-eta ETA --calibration FILE` reads.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "options.hpp"

namespace pourpack::cli {

struct CalibrateArgs {
    GenerateArgs generate;  // its --out is the calibration file
    std::string angles = "0,5,10,15,20,25,30,40,50,60";
    std::int64_t runs = 20;
    std::int64_t threads = 1;
};
void add_calibrate_options(CLI::App& cmd, CalibrateArgs& args);
int run_calibrate(const CalibrateArgs& args);

}  // namespace pourpack::cli
