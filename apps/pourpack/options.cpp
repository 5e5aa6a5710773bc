#include "options.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "pourpack/error.hpp"

namespace pourpack::cli {


double parse_number(std::string_view text, std::string_view option) { return parse_option_number(text, option); }

std::uint64_t parse_unsigned(std::string_view text, std::string_view option) {
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
        throw InputError(std::string(option) + ": '" + std::string(text) + "' is not a whole number >= 0");
    return v;
}

unsigned checked_threads(std::int64_t threads) {
    if (threads < 1 || threads > 1024) throw InputError("--threads must be 1..1024, got " + std::to_string(threads));
    return static_cast<unsigned>(threads);
}

std::vector<std::uint64_t> parse_disc_ids(std::string_view text, std::string_view option) {
    std::vector<std::uint64_t> ids;
    for (std::string_view entry : split_list(text, ',')) {
        std::uint64_t id = 0;
        const auto [ptr, ec] = std::from_chars(entry.data(), entry.data() + entry.size(), id);
        if (entry.empty() || ec != std::errc() || ptr != entry.data() + entry.size() || id == 0)
            throw InputError(std::string(option) + ": '" + std::string(entry) + "' is not a disc id (1, 2, ...)");
        ids.push_back(id);
    }
    return ids;
}

RadiusDistribution make_distribution(const DistributionArgs& a) {
    DistributionSpec spec;
    spec.radius = a.radius;
    spec.mixture = a.mixture;
    spec.by = a.by;
    spec.normal = a.normal;
    spec.lognormal = a.lognormal;
    spec.sieve = a.sieve;
    return pourpack::make_distribution(spec);
}

nlohmann::json to_json(const DistributionArgs& a) {
    nlohmann::json j;
    j["radius"] = a.radius.empty() && a.mixture.empty() && a.sieve.empty() && a.normal.empty() && a.lognormal.empty()
                      ? std::string("7")
                      : a.radius;
    j["mixture"] = a.mixture;
    j["by"] = a.by;
    j["normal"] = a.normal;
    j["lognormal"] = a.lognormal;
    j["sieve"] = a.sieve;
    return j;
}

DistributionArgs distribution_args_from_json(const nlohmann::json& j) {
    DistributionArgs a;
    auto get = [&](const char* key, std::string& out) {
        if (j.contains(key) && j[key].is_string()) out = j[key].get<std::string>();
    };
    get("radius", a.radius);
    get("mixture", a.mixture);
    get("by", a.by);
    get("normal", a.normal);
    get("lognormal", a.lognormal);
    get("sieve", a.sieve);
    return a;
}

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
    cmd.add_option("--max-failures", a.max_failures, "stop after K consecutive discarded discs (default 1000)");
    cmd.add_option("--count", a.count, "stop once N discs are placed");
    cmd.add_option("--method", a.method, "exact (event-driven, default) or step (the paper's stepped fall)");
    cmd.add_option("--dy", a.dy, "step of --method step (default 0.01 * Rmin)");
    cmd.add_option("--neck", a.neck,
                   "set overlap: touching discs share a neck of half-width r, D = sqrt(Ri^2-r^2) + sqrt(Rj^2-r^2) "
                   "(0 <= r < Rmin; exact method)");
    cmd.add_option("--trace", a.trace,
                   "record the paths (falls and rolls) of discs I,J,... (ids as in particles.csv) in trace.csv; "
                   "exact method");
    cmd.add_option("--zone", a.zone_text, "boundary zone in units of Rmax for the interior statistics (default 4)");
    cmd.add_option("--format", a.format,
                   "csv (particles.csv + contacts.mtx, default), npy (particles.npy + contacts.npy) or both");
    cmd.add_flag("--dense", a.dense, "write connectivity.txt whatever the size");
    cmd.add_flag("--no-dense", a.no_dense, "never write connectivity.txt");
    cmd.add_flag("--quiet", a.quiet, "no progress on stderr");
    cmd.add_option("--out", a.out, "output folder")->required();
}

DepositionOptions make_deposition_options(const GenerateArgs& a) {
    DepositionOptions o;
    if (a.dim != 2 && a.dim != 3) throw InputError("--dim must be 2 or 3, got " + std::to_string(a.dim));
    o.box.dimension = static_cast<int>(a.dim);
    o.box.periodic = a.periodic;
    o.box.width = parse_number(a.width, "--width");
    if (a.dim == 3) o.box.depth = a.depth.empty() ? o.box.width : parse_number(a.depth, "--depth");
    else if (!a.depth.empty()) throw InputError("--depth " + a.depth + " needs --dim 3");
    if (a.dim == 3 && a.radii.by == "area")
        throw InputError("--by area is for discs (2D); fractions of spheres by mass are --by volume");
    if (a.dim == 2 && a.radii.by == "volume")
        throw InputError("--by volume is for spheres (--dim 3); fractions of discs by mass are --by area");
    if (!a.height.empty()) o.box.height = parse_number(a.height, "--height");
    else if (a.count > 0) o.box.height = std::numeric_limits<double>::infinity();
    o.radii = make_distribution(a.radii);
    o.seed = parse_unsigned(a.seed, "--seed");
    if (a.max_failures < 1)
        throw InputError("--max-failures must be at least 1, got " + std::to_string(a.max_failures));
    if (a.count == 0 || a.count < -1) throw InputError("--count must be >= 1, got " + std::to_string(a.count));
    o.max_failures = static_cast<std::uint64_t>(a.max_failures);
    o.count = a.count > 0 ? static_cast<std::uint64_t>(a.count) : 0;
    if (a.method == "exact") o.method = Method::Exact;
    else if (a.method == "step") o.method = Method::Step;
    else throw InputError("--method: '" + a.method + "' is not 'exact' or 'step'");
    if (!a.dy.empty()) {
        o.dy = parse_number(a.dy, "--dy");
        if (o.dy <= 0.0) throw InputError("--dy must be > 0, got " + a.dy);
    }
    if (!a.neck.empty()) o.neck = parse_number(a.neck, "--neck");
    if (!a.trace.empty())
        for (const std::uint64_t id : parse_disc_ids(a.trace, "--trace")) o.trace.push_back(id - 1);
    if (a.format != "csv" && a.format != "npy" && a.format != "both")
        throw InputError("--format: '" + a.format + "' is not 'csv', 'npy' or 'both'");
    if (a.dense && a.no_dense) throw InputError("give --dense or --no-dense, not both");
    check_options(o);
    return o;
}

double contact_eps(const GenerateArgs& a, const RadiusDistribution& radii) {
    if (a.eps.empty()) return 1e-6 * radii.rmin();
    const double eps = parse_number(a.eps, "--eps");
    if (eps < 0.0) throw InputError("--eps must be >= 0, got " + a.eps);
    return eps;
}

double zone(const GenerateArgs& a) {
    const double z = parse_number(a.zone_text, "--zone");
    if (z < 0.0) throw InputError("--zone must be >= 0, got " + a.zone_text);
    return z;
}

}  // namespace pourpack::cli
