#include "cmd_calibrate.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "commands.hpp"
#include "pourpack/calibration.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack::cli {

void add_calibrate_options(CLI::App& cmd, CalibrateArgs& a) {
    add_generate_options(cmd, a.generate);
    cmd.add_option("--angles", a.angles, "rolling angles, degrees, increasing (default 0,5,10,15,20,25,30,40,50,60)");
    cmd.add_option("--runs", a.runs, "structures per angle (default 20)");
    cmd.add_option("--threads", a.threads, "worker threads (default 1); results do not depend on it");
}

int run_calibrate(const CalibrateArgs& a) {
    // The file is written at the end: its folder is checked first.
    const std::filesystem::path out(a.generate.out);
    const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir) || access(dir.c_str(), W_OK) != 0)
        throw InputError("--out " + a.generate.out + ": the folder " + dir.string() + " does not exist or is not writable");
    if (std::filesystem::is_directory(out)) throw InputError("--out " + a.generate.out + " is a folder, not a file");
    std::vector<double> angles;
    for (std::string_view item : split_list(a.angles, ',')) angles.push_back(parse_option_number(item, "--angles"));
    Progress progress(!a.generate.quiet);
    const Calibration c = calibrate(a.generate, angles, a.runs, a.threads, [&](std::size_t k, std::size_t n) {
        progress.bar(k, n, "pourpack calibrate");
    });
    progress.done();
    io::write_text_file(a.generate.out, calibration_json(c));
    if (!a.generate.quiet)
        std::printf("%zu angles, %zu structures each: interior packing fraction %.4f (angle %g) to %.4f (angle %g) -> %s\n",
                    c.points.size(), c.runs, c.highest(), c.points.front().rolling_angle, c.lowest(),
                    c.points.back().rolling_angle, a.generate.out.c_str());
    return 0;
}

}  // namespace pourpack::cli
