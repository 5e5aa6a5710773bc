#include <string>

#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/percolation_run.hpp"

namespace pourpack {

namespace {

/// The names of --direction: a list of direction names (or "both", "all").
std::vector<std::string> direction_names(const std::string& text) {
    if (text == "both") return {"vertical", "horizontal"};
    std::vector<std::string> names;
    for (const std::string_view n : split_list(text, ',')) names.emplace_back(n);
    for (const std::string& n : names) {
        if (n == "all" && names.size() == 1) continue;
        if (!parse_direction(n, 3))
            throw InputError("--direction: '" + text + "' is not vertical, horizontal, depth, both or all");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (parse_direction(names[i], 3) == parse_direction(names[j], 3))
                throw InputError("--direction: '" + text + "' names one direction twice");
    return names;
}

std::size_t parse_count(const std::string& text, const char* option, std::uint64_t min, std::uint64_t max) {
    const std::uint64_t v = parse_unsigned(text, option);
    if (v < min || v > max)
        throw InputError(std::string(option) + ": '" + text + "' is not in " + std::to_string(min) + ".." +
                         std::to_string(max));
    return static_cast<std::size_t>(v);
}

}  // namespace

PercolateSettings check_percolate_options(const PercolateOptions& a) {
    PercolateSettings s;
    PercolationOptions& o = s.percolation;
    if (a.mode == "site") o.mode = PercolationMode::Site;
    else if (a.mode == "bond") o.mode = PercolationMode::Bond;
    else throw InputError("mode: '" + a.mode + "' is not 'site' or 'bond'");
    o.runs = parse_count(a.runs, "--runs", 1, 100000000);
    o.seed = parse_unsigned(a.seed, "--seed");
    s.directions = direction_names(a.direction);
    o.points = parse_count(a.points, "--points", 2, 10000000);
    s.top_zone = parse_option_number(a.top_zone, "--top-zone");
    if (s.top_zone < 0.0) throw InputError("--top-zone: '" + a.top_zone + "' is negative");
    if (!a.at.empty()) {
        o.cluster_sizes_at = parse_option_number(a.at, "--at");
        if (!(o.cluster_sizes_at >= 0.0 && o.cluster_sizes_at <= 1.0))
            throw InputError("--at: '" + a.at + "' is not in [0, 1]");
    }
    if (!a.conducting.empty()) s.conducting = RadiusCondition::parse(a.conducting);
    return s;
}

std::vector<SpanDirection> resolve_directions(const std::vector<std::string>& names, int dimension,
                                              const std::string& input) {
    if (names.size() == 1 && names[0] == "all") {
        if (dimension == 3) return {SpanDirection::Vertical, SpanDirection::Horizontal, SpanDirection::Depth};
        return {SpanDirection::Vertical, SpanDirection::Horizontal};
    }
    std::vector<SpanDirection> dirs;
    for (const std::string& n : names) {
        const std::optional<SpanDirection> d = parse_direction(n, dimension);
        if (!d)
            throw InputError("--direction: '" + n + "' needs a 3D packing, and '" + input + "' is " +
                             std::to_string(dimension) + "D");
        for (SpanDirection e : dirs)
            if (e == *d) throw InputError("--direction: '" + n + "' repeats direction " + direction_name(*d));
        dirs.push_back(*d);
    }
    return dirs;
}

}  // namespace pourpack
