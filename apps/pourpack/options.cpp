#include "options.hpp"

#include "pourpack/packing_writer.hpp"

namespace pourpack::cli {

double parse_number(std::string_view text, std::string_view option) { return parse_option_number(text, option); }

nlohmann::json to_json(const DistributionArgs& a) { return nlohmann::json::parse(distribution_json(a)); }

DistributionArgs distribution_args_from_json(const nlohmann::json& j) { return distribution_spec_from_json(j.dump()); }

namespace {

// An option given with an empty value ("--radius ''") is an error, not the
// default.
const CLI::Validator kNotEmpty(
    [](std::string& value) { return value.empty() ? std::string("an empty value") : std::string(); }, "", "NOT_EMPTY");

}  // namespace

void add_generate_options(CLI::App& cmd, GenerateArgs& a) {
    cmd.add_option("--dim", a.dim, "2 (discs, default) or 3 (spheres, gravity along -z)");
    cmd.add_option("--width", a.width, "container width L along x (default 512)");
    cmd.add_option("--depth", a.depth, "3D: container depth W along y (default: the width)");
    cmd.add_option("--height", a.height, "container height H (default 512; with --count and no --height the top is open)");
    cmd.add_flag("--periodic", a.periodic, "periodic side boundaries instead of side walls (x, and y in 3D)");
    cmd.add_option("--container", a.container,
                   "box (default) or cylinder: 3D, a vertical cylinder of radius --cyl-radius RC, axis through (RC, RC); "
                   "its wall is node n+2 (docs/containers.md)")
        ->check(kNotEmpty);
    cmd.add_option("--cyl-radius", a.cyl_radius, "--container cylinder: its radius RC (> Rmax)")->check(kNotEmpty);
    cmd.add_option("--radius", a.radii.radius,
                   "R (monodisperse) or RMIN:RMAX (uniform); with --normal/--lognormal the truncation range (default 7)")
        ->check(kNotEmpty);
    cmd.add_option("--mixture", a.radii.mixture, "discrete mixture R:FRACTION,R:FRACTION,... (e.g. 3.5:0.7,7:0.3)")->check(kNotEmpty);
    cmd.add_option("--by", a.radii.by,
                   "fractions of --mixture/--sieve are by 'number' (default), 'area' (2D) or 'volume' (3D: mass)");
    cmd.add_option("--normal", a.radii.normal, "truncated normal MEAN:SD (range --radius, default mean +- 3 sd)")->check(kNotEmpty);
    cmd.add_option("--lognormal", a.radii.lognormal,
                   "truncated log-normal MEDIAN:SIGMA of ln R (range --radius, default median * exp(+-3 sigma))")->check(kNotEmpty);
    cmd.add_option("--sieve", a.radii.sieve, "CSV file of a cumulative size curve: radius,cumulative fraction or %")->check(kNotEmpty);
    cmd.add_option("--seed", a.seed, "random seed (default 1)");
    cmd.add_option("--eps", a.eps, "contact gap of the matrix, absolute (default 1e-6 * Rmin)");
    cmd.add_option("--max-failures", a.max_failures,
                   "stop after K consecutive discarded discs (default 1000); with --method rsa, K consecutive "
                   "rejections (overlaps)");
    cmd.add_option("--count", a.count, "stop once N discs are placed");
    cmd.add_option("--method", a.method,
                   "exact (event-driven, default), step (the paper's stepped fall) or rsa (random sequential "
                   "addition: uniform random places rejected on overlap, no gravity; needs --height)");
    cmd.add_option("--target-fraction", a.target_fraction,
                   "--method rsa: stop once the packing fraction reaches ETA (0 < ETA < 1); also stops at --count N "
                   "or after --max-failures K consecutive rejections")
        ->check(kNotEmpty);
    cmd.add_option("--dy", a.dy, "step of --method step (default 0.01 * Rmin)");
    cmd.add_option("--neck", a.neck,
                   "set overlap: touching discs share a neck of half-width r, D = sqrt(Ri^2-r^2) + sqrt(Rj^2-r^2) "
                   "(0 <= r < Rmin; exact method)");
    cmd.add_option("--rolling-angle", a.rolling_angle,
                   "rolling friction, degrees (0 <= A < 90, default 0): a particle also rests where up is within A of "
                   "the cone of its contact normals, so rolls stop on slopes below A: looser packings, fewer "
                   "contacts (exact method)")
        ->check(kNotEmpty);
    cmd.add_option("--target-eta", a.target_eta,
                   "the interior packing fraction wanted: the rolling angle comes from the calibration of this box and "
                   "size distribution (shipped, or --calibration FILE; docs/containers.md)")
        ->check(kNotEmpty);
    cmd.add_option("--calibration", a.calibration, "with --target-eta: a calibration file of `pourpack calibrate`")
        ->check(kNotEmpty);
    cmd.add_option("--trace", a.trace,
                   "record the paths (falls and rolls) of discs or spheres I,J,... (ids as in particles.csv) in trace.csv; "
                   "exact method");
    cmd.add_option("--zone", a.zone_text, "boundary zone in units of Rmax for the interior statistics (default 4)");
    cmd.add_option("--format", a.format,
                   "csv (particles.csv + contacts.mtx, default), npy (particles.npy + contacts.npy) or both; "
                   "a comma-separated list may add exchange formats: mat, xyz, lammps, vtp (docs/formats.md); "
                   "none: no particle or contact files, summary.json only");
    cmd.add_flag("--dense", a.dense, "write connectivity.txt whatever the size");
    cmd.add_flag("--no-dense", a.no_dense, "never write connectivity.txt");
    cmd.add_flag("--no-stream", a.no_stream,
                 "keep every particle in memory: no streaming of a long pour (same files, more memory)");
    cmd.add_option("--stream-window", a.stream_window,
                   "particles a streaming run holds before it forgets any (>= 16384, default 1048576): more memory, "
                   "less work for the second thread");
    cmd.add_flag("--quiet", a.quiet, "no progress on stderr");
    cmd.add_option("--out", a.out, "output folder")->required();
}

}  // namespace pourpack::cli
