#include <cmath>
#include "pourpack/generate_options.hpp"

#include <charconv>
#include <limits>

#include "pourpack/calibration.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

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

bool generate_streams(const GenerateOptions& a, const DepositionOptions& o) {
    if (o.method != Method::Exact || a.dense || a.no_stream) return false;
    for (const std::string& f : format_list(a.format))
        if (f != "csv" && f != "npy") return false;
    // The flood fill's margin (1e-6 of the smallest contact radius) must
    // exceed the engines' tolerance (1e-10 Rmax; streaming/reachable_floor.hpp).
    return contact_radius(o.radii.rmin(), o.neck) >= 1e-3 * o.radii.rmax();
}

DepositionOptions make_deposition_options(const GenerateOptions& a, bool for_generate, TargetChoice* target) {
    DepositionOptions o;
    if (a.dim != 2 && a.dim != 3) throw InputError("--dim must be 2 or 3, got " + std::to_string(a.dim));
    o.box.dimension = static_cast<int>(a.dim);
    o.box.periodic = a.periodic;
    if (a.container == "cylinder") {
        // A vertical cylinder of radius Rc, axis through (Rc, Rc): its
        // bounding box is the width and depth.
        if (a.dim != 3) throw InputError("--container cylinder needs --dim 3 (spheres), got --dim " + std::to_string(a.dim));
        if (a.cyl_radius.empty()) throw InputError("--container cylinder needs --cyl-radius RC");
        if (!a.depth.empty()) throw InputError("--depth " + a.depth + " does not apply to a cylinder (its depth is 2 RC)");
        o.box.cylinder = true;
        o.box.cyl_radius = parse_option_number(a.cyl_radius, "--cyl-radius");
        if (!(std::isfinite(o.box.cyl_radius) && o.box.cyl_radius > 0.0))
            throw InputError("--cyl-radius must be a finite number > 0, got " + a.cyl_radius);
        o.box.width = o.box.depth = 2.0 * o.box.cyl_radius;
    } else if (a.container != "box") {
        throw InputError("--container: '" + a.container + "' is not 'box' or 'cylinder'");
    } else {
        if (!a.cyl_radius.empty()) throw InputError("--cyl-radius " + a.cyl_radius + " needs --container cylinder");
        o.box.width = parse_option_number(a.width, "--width");
        if (a.dim == 3) o.box.depth = a.depth.empty() ? o.box.width : parse_option_number(a.depth, "--depth");
        else if (!a.depth.empty()) throw InputError("--depth " + a.depth + " needs --dim 3");
    }
    if (a.dim == 3 && a.radii.by == "area")
        throw InputError("--by area is for discs (2D); fractions of spheres by mass are --by volume");
    if (a.dim == 2 && a.radii.by == "volume")
        throw InputError("--by volume is for spheres (--dim 3); fractions of discs by mass are --by area");
    if (!a.height.empty()) o.box.height = parse_option_number(a.height, "--height");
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
    else if (a.method == "rsa") o.method = Method::Rsa;
    else throw InputError("--method: '" + a.method + "' is not 'exact', 'step' or 'rsa'");
    if (!a.target_fraction.empty()) {
        o.target_fraction = parse_option_number(a.target_fraction, "--target-fraction");
        if (!(o.target_fraction > 0.0 && o.target_fraction < 1.0))
            throw InputError("--target-fraction must be > 0 and < 1, got " + a.target_fraction);
        if (o.method != Method::Rsa)
            throw InputError("--target-fraction " + a.target_fraction + " needs --method rsa, got --method " + a.method);
    }
    if (!a.dy.empty()) {
        o.dy = parse_option_number(a.dy, "--dy");
        if (o.dy <= 0.0) throw InputError("--dy must be > 0, got " + a.dy);
    }
    if (!a.neck.empty()) o.neck = parse_option_number(a.neck, "--neck");
    if (!a.rolling_angle.empty()) {
        o.rolling_angle = parse_option_number(a.rolling_angle, "--rolling-angle");
        if (!(o.rolling_angle >= 0.0 && o.rolling_angle < 90.0))
            throw InputError("--rolling-angle must be >= 0 and below 90 (degrees), got " + a.rolling_angle);
    }
    if (!a.trace.empty())
        for (const std::uint64_t id : parse_disc_ids(a.trace, "--trace")) o.trace.push_back(id - 1);
    // A target packing fraction: the rolling angle from its calibration.
    if (!a.target_eta.empty()) {
        const TargetChoice chosen = choose_rolling_angle(a, o);
        o.rolling_angle = chosen.rolling_angle;
        if (target) *target = chosen;
    } else if (!a.calibration.empty()) throw InputError("--calibration " + a.calibration + " needs --target-eta");
    format_list(a.format);  // checked here, so nothing is written before
    stream_window(a);
    if (a.dense && a.no_dense) throw InputError("give --dense or --no-dense, not both");
    // A streaming run is checked for the memory of its window: a stand-in
    // that evicts nothing, until `generate` sets its stream's.
    if (for_generate && generate_streams(a, o)) o.evictable = [] { return Evictable{}; };
    check_options(o);
    return o;
}

double contact_eps(const GenerateOptions& a, const RadiusDistribution& radii) {
    if (a.eps.empty()) return 1e-6 * radii.rmin();
    const double eps = parse_option_number(a.eps, "--eps");
    if (eps < 0.0) throw InputError("--eps must be >= 0, got " + a.eps);
    return eps;
}

std::size_t stream_window(const GenerateOptions& a) {
    if (a.stream_window.empty()) return std::size_t{1} << 20;
    const std::uint64_t w = parse_unsigned(a.stream_window, "--stream-window");
    if (w < 16384 || w > (std::uint64_t{1} << 31))
        throw InputError("--stream-window must be between 16384 and 2^31 particles, got " + a.stream_window);
    return static_cast<std::size_t>(w);
}

double boundary_zone(const GenerateOptions& a) {
    const double z = parse_option_number(a.zone_text, "--zone");
    if (z < 0.0) throw InputError("--zone must be >= 0, got " + a.zone_text);
    return z;
}

PackingFiles packing_files(const GenerateOptions& a, std::size_t nodes) {
    PackingFiles files;
    files.formats = format_list(a.format);
    files.dense = a.dense || (!a.no_dense && dense_by_default(nodes));
    return files;
}

EnsembleOptions make_ensemble_options(const GenerateOptions& a, std::int64_t runs, std::int64_t threads) {
    if (runs < 1) throw InputError("--runs must be >= 1, got " + std::to_string(runs));
    EnsembleOptions options;
    options.threads = checked_threads(threads);
    options.base = make_deposition_options(a);
    options.eps = contact_eps(a, options.base.radii);
    options.analysis.zone = boundary_zone(a);
    options.runs = static_cast<std::size_t>(runs);
    return options;
}

}  // namespace pourpack
