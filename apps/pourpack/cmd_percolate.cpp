#include "cmd_percolate.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "options.hpp"
#include "output_folder.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/percolation/conduction.hpp"
#include "pourpack/percolation/network.hpp"
#include "pourpack/percolation/newman_ziff.hpp"
#include "pourpack/version.hpp"
#include "pourpack/wall.hpp"

namespace pourpack::cli {

namespace fs = std::filesystem;

void add_percolate_options(CLI::App& cmd, PercolateArgs& a) {
    cmd.add_option("input", a.input,
                   "output folder of `pourpack generate` (CSV or npy, 2D or 3D), a .mtx file (walls = last 4 nodes, "
                   "6 in 3D), or a packing from elsewhere (a folder without summary.json, or a particle file: .csv, "
                   ".npy, .xyz, LAMMPS .dump; contacts from the geometry)")
        ->required();
    add_packing_input_options(cmd, a.packing);
    auto* site = cmd.add_flag("--site", a.site, "site percolation: discs occupied in random order (default)");
    auto* bond = cmd.add_flag("--bond", a.bond, "bond percolation: contacts added in random order");
    site->excludes(bond);
    bond->excludes(site);
    cmd.add_option("--runs", a.runs, "random orders averaged over (default 100)");
    cmd.add_option("--seed", a.seed, "random seed, any 64-bit unsigned integer (default 1)");
    cmd.add_option("--direction", a.direction,
                   "vertical (floor-lid), horizontal (x: left-right), depth (y: front-back, 3D), both (vertical and "
                   "horizontal), all, or a comma list; along a periodic axis spanning is wrapping around the box "
                   "(default vertical)");
    cmd.add_option("--top-zone", a.top_zone,
                   "discs within Z*Rmax of the highest disc top touch the lid (default 0: off; needs positions)");
    cmd.add_option("--conducting", a.conducting,
                   "only discs with this radius conduct: r<R, r<=R, r>R, r>=R or A<=r<=B (needs radii)");
    cmd.add_option("--at", a.at, "p of the cluster-size distribution (default: the mean threshold)");
    cmd.add_option("--points", a.points, "points of the canonical curve in percolation.csv (default 201)");
    cmd.add_option("--particles", a.particles, "particles.csv with the positions of a bare .mtx input");
    cmd.add_option("--out", a.out, "output folder (default: the input's folder)");
    cmd.add_flag("--json", a.json, "print percolation.json on stdout instead of the table");
}

namespace {

/// The names of --direction, checked before anything is read: a list of
/// direction names (or "both", "all"), resolved per dimension by
/// resolve_directions once the input is loaded.
std::vector<std::string> direction_names(const std::string& text) {
    if (text == "both") return {"vertical", "horizontal"};
    std::vector<std::string> names;
    std::size_t at = 0;
    while (true) {
        const std::size_t comma = text.find(',', at);
        names.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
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

std::size_t parse_count(const std::string& text, const char* option, std::uint64_t min, std::uint64_t max) {
    const std::uint64_t v = parse_unsigned(text, option);
    if (v < min || v > max)
        throw InputError(std::string(option) + ": '" + text + "' is not in " + std::to_string(min) + ".." +
                         std::to_string(max));
    return static_cast<std::size_t>(v);
}

/// The network and what is known about its discs.
struct Input {
    std::string kind;  // "folder" or "mtx"
    fs::path folder;   // where outputs go by default
    ContactGraph graph;
    std::optional<Packing> packing;  // positions and radii
    double rmax = 0.0;               // from summary.json, else the largest radius
};

Input load_input(const PercolateArgs& a) {
    Input in;
    std::error_code ec;
    const fs::path path(a.input);
    const bool mtx = path.extension() == ".mtx";
    if (fs::is_directory(path, ec) || (!mtx && fs::exists(path, ec))) {
        if (!a.particles.empty())
            throw InputError("--particles: only for a bare .mtx input; '" + a.input + "' is " +
                             (fs::is_directory(path, ec) ? "a folder" : "a particle file"));
        in.kind = fs::is_directory(path, ec) ? "folder" : "particles";
        in.folder = in.kind == "folder" ? path : path.parent_path().empty() ? fs::path(".") : path.parent_path();
        // A folder (CSV or npy; the contacts from its file, else from the
        // geometry with the run's gap and neck) or a particle file.
        LoadedFolder folder = load_input(a.input, a.packing, stderr).loaded;
        in.graph = std::move(folder.graph);
        in.packing = std::move(folder.packing);
        if (folder.summary.present) {
            const auto s = nlohmann::json::parse(folder.summary.json);
            const auto par = s.find("parameters");
            if (par != s.end() && par->is_object() && par->contains("rmax") && (*par)["rmax"].is_number())
                in.rmax = (*par)["rmax"].get<double>();
        }
    } else if (fs::exists(path, ec)) {
        in.kind = "mtx";
        in.folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
        in.graph = io::read_contacts_mtx(path.string());
        if (!a.particles.empty()) {
            Packing p;
            io::read_particles_csv(a.particles, p);
            in.packing = std::move(p);
        }
    } else {
        throw InputError("percolate: '" + a.input + "' is neither a folder nor a file");
    }
    if (in.packing && in.packing->size() != in.graph.discs())
        throw InputError("percolate: the contacts have " + std::to_string(in.graph.discs()) +
                         " disc nodes, the particles " + std::to_string(in.packing->size()) + " discs");
    if (in.packing && !(in.rmax > 0.0)) in.rmax = in.packing->max_radius();
    return in;
}

nlohmann::json threshold_json(const ThresholdEstimate& t) {
    return {{"mean", t.mean}, {"ci95", t.ci95}, {"sd", t.sd},         {"min", t.min},
            {"max", t.max},   {"runs", t.runs}, {"defined", t.defined}};
}

nlohmann::json fit_json(const PowerLawFit& f, const char* method, const char* scale, const char* value) {
    return {{"method", method},         {"dimension", f.exponent},   {"error", f.error},
            {"runs_mean", f.runs_mean}, {"runs_ci95", f.runs_ci95}, {"runs_fitted", f.runs_fitted},
            {scale, f.scale},           {value, f.value}};
}

std::string format_number(double v) {
    if (std::isnan(v)) return "nan";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

std::string curve_csv(const Percolation& perc) {
    const PercolationCurve& c = perc.curve();
    const auto& dirs = perc.options().directions;
    std::string s = "p";
    for (SpanDirection d : dirs) {
        s += ",R_";
        s += direction_name(d);
    }
    s += ",P_inf,S\n";
    // Appended piece by piece (also dodges a false -Wrestrict of GCC 12 on
    // "," + std::string).
    auto put = [&s](double v) {
        s += ',';
        s += format_number(v);
    };
    for (std::size_t i = 0; i < c.p.size(); ++i) {
        s += format_number(c.p[i]);
        for (SpanDirection d : dirs) put(c.spanning[static_cast<std::size_t>(d)][i]);
        put(c.largest[i]);
        put(c.mean_finite[i]);
        s += '\n';
    }
    return s;
}

std::string fmt(const char* format, double v) {
    if (std::isnan(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

}  // namespace

int run_percolate(const PercolateArgs& a) {
    // Every option first, so bad input leaves nothing behind.
    PercolationOptions options;
    options.mode = a.bond ? PercolationMode::Bond : PercolationMode::Site;
    options.runs = parse_count(a.runs, "--runs", 1, 100000000);
    options.seed = parse_unsigned(a.seed, "--seed");
    const std::vector<std::string> direction_list = direction_names(a.direction);
    options.points = parse_count(a.points, "--points", 2, 10000000);
    const double zone = parse_number(a.top_zone, "--top-zone");
    if (zone < 0.0) throw InputError("--top-zone: '" + a.top_zone + "' is negative");
    if (!a.at.empty()) {
        options.cluster_sizes_at = parse_number(a.at, "--at");
        if (!(options.cluster_sizes_at >= 0.0 && options.cluster_sizes_at <= 1.0))
            throw InputError("--at: '" + a.at + "' is not in [0, 1]");
    }
    std::optional<RadiusCondition> condition;
    if (!a.conducting.empty()) condition = RadiusCondition::parse(a.conducting);

    const Input in = load_input(a);
    const int dim = in.graph.dimension();
    options.directions = resolve_directions(direction_list, dim, a.input);
    if (zone > 0.0 && !in.packing)
        throw InputError("--top-zone: '" + a.top_zone + "' needs disc positions, and '" + a.input +
                         "' has no particles.csv (give --particles FILE)");
    if (condition && !in.packing)
        throw InputError("--conducting: '" + a.conducting + "' needs the radii, and '" + a.input +
                         "' has no particles.csv (give --particles FILE)");

    const auto t0 = std::chrono::steady_clock::now();
    ContactGraph graph = in.graph;
    std::size_t zone_discs = 0;
    if (zone > 0.0) {
        const std::vector<bool> top = top_zone(*in.packing, zone, in.rmax);
        for (bool b : top) zone_discs += b;
        graph = with_lid_contacts(graph, top);
    }

    std::optional<Conduction> cond;
    // The positions of the percolated discs (and the periodic axes).
    std::optional<Packing> kept;
    if (condition) {
        std::vector<bool> mask(graph.discs());
        for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (*condition)(in.packing->r[i]);
        cond = conduction(graph, mask, NetworkGeometry::of(*in.packing));
        graph = induced_subgraph(graph, mask);
        kept = induced_packing(*in.packing, mask);
    } else if (in.packing) {
        kept = *in.packing;
    }
    NetworkGeometry geometry;
    geometry.dimension = dim;
    if (kept) geometry = NetworkGeometry::of(*kept);

    Percolation perc(options);
    perc.compute(graph, geometry);
    const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // percolation.json
    nlohmann::json j;
    j["version"] = version;
    j["input"] = a.input;
    j["input_kind"] = in.kind;
    j["mode"] = mode_name(options.mode);
    j["runs"] = options.runs;
    j["seed"] = options.seed;
    j["points"] = options.points;
    j["discs"] = in.graph.discs();
    // 2D packings with walls keep their form; 3D and periodic ones say so.
    const bool plain_2d = dim == 2 && !geometry.periodic();
    if (!plain_2d) {
        j["dimension"] = dim;
        j["periodic"] = geometry.periodic();
        nlohmann::json how = nlohmann::json::object();
        for (SpanDirection d : options.directions) {
            if (perc.wraps(d)) {
                how[direction_name(d)] = std::string("wraps around ") + "xyz"[direction_axis(d, dim)];
            } else {
                const auto w = direction_walls(d);
                how[direction_name(d)] = std::string(wall_name(w[0])) + " to " + wall_name(w[1]);
            }
        }
        j["spanning"] = how;
    }
    j["network"] = {{"discs", perc.discs()}, {"edges", graph.edges().size()}, {"elements", perc.elements()}};
    j["top_zone"] = zone > 0.0 ? nlohmann::json{{"zone", zone},
                                                {"rmax", in.rmax},
                                                {"top", in.packing->top()},
                                                {"discs", zone_discs}}
                               : nlohmann::json(nullptr);
    j["curve"] =
        "canonical: run-averaged microcanonical observables convolved with binomial weights (Newman-Ziff)";
    j["directions"] = nlohmann::json::array();
    for (SpanDirection d : options.directions) j["directions"].push_back(direction_name(d));
    j["threshold"] = threshold_json(perc.threshold());
    j["thresholds"] = nlohmann::json::object();
    for (SpanDirection d : options.directions) j["thresholds"][direction_name(d)] = threshold_json(perc.threshold(d));
    if (cond) {
        nlohmann::json c = {{"condition", condition->text()},
                            {"discs", cond->discs},
                            {"conducting", cond->conducting},
                            {"fraction", cond->fraction},
                            {"clusters", cond->clusters},
                            {"largest_cluster", cond->largest_cluster}};
        for (SpanDirection d : options.directions) {
            const auto k = static_cast<std::size_t>(d);
            c[direction_name(d)] = {
                {"spans", cond->spans[k]},
                {"spanning_cluster", cond->spanning_cluster[k]},
                {"spanning_fraction", cond->conducting > 0 ? static_cast<double>(cond->spanning_cluster[k]) /
                                                                  static_cast<double>(cond->conducting)
                                                            : 0.0}};
        }
        j["conducting"] = c;
    } else {
        j["conducting"] = nullptr;
    }
    const ClusterSizeDistribution& ns = perc.cluster_sizes();
    j["cluster_sizes"] = ns.defined ? nlohmann::json{{"p", ns.p},
                                                     {"occupied", ns.occupied},
                                                     {"mean_largest", ns.mean_largest},
                                                     {"mean_clusters", ns.mean_clusters},
                                                     {"size", ns.size},
                                                     {"count", ns.count},
                                                     {"n_s", ns.n_s}}
                                    : nlohmann::json(nullptr);
    const FractalDimension& fd = perc.fractal();
    j["fractal"] = fd.defined
                       ? nlohmann::json{{"p", fd.p},
                                        {"occupied", fd.occupied},
                                        {"spacing", fd.spacing},
                                        {"mean_mass", fd.mean_mass},
                                        {"fit", {{"min_spacings", options.fit_min}, {"max_extent", options.fit_max}}},
                                        {"mass_radius", fit_json(fd.mass_radius, "sandbox", "r", "M")},
                                        {"mass_radius_centre", fit_json(fd.mass_radius_centre, "centre of mass", "r", "M")},
                                        {"box_counting", fit_json(fd.box_counting, "box counting", "box", "N")}}
                       : nlohmann::json(nullptr);
    j["timings"] = {{"compute_s", compute_s}};
    j["files"] = {"percolation.csv", "percolation.json"};

    const std::string out_dir = a.out.empty() ? in.folder.string() : a.out;
    OutputFolder folder(out_dir);
    io::write_text_file(folder.file("percolation.csv"), curve_csv(perc));
    const std::string text = j.dump(2) + "\n";
    io::write_text_file(folder.file("percolation.json"), text);
    folder.keep();

    if (a.json) {
        std::fputs(text.c_str(), stdout);
        return 0;
    }
    const char* const noun = dim == 3 ? "spheres" : "discs";
    std::printf("%s percolation on %s: %zu %s, %zu %s, %zu runs, seed %llu\n", mode_name(options.mode),
                a.input.c_str(), perc.discs(), noun, perc.elements(),
                options.mode == PercolationMode::Site ? "sites" : "bonds", options.runs,
                static_cast<unsigned long long>(options.seed));
    if (!plain_2d) {
        std::string how;
        for (SpanDirection d : options.directions) {
            if (!how.empty()) how += ", ";
            how += direction_name(d);
            how += ": ";
            how += j["spanning"][direction_name(d)].get<std::string>();
        }
        std::printf("%dD%s; spanning %s\n", dim, geometry.periodic() ? ", periodic sides" : "", how.c_str());
    }
    if (zone > 0.0)
        std::printf("top zone %g Rmax (Rmax %g): %zu %s touch the lid\n", zone, in.rmax, zone_discs, noun);
    if (cond)
        std::printf("conducting %s: %zu of %zu %s (fraction %.4f); clusters %zu, largest %zu %s\n",
                    condition->text().c_str(), cond->conducting, cond->discs, noun, cond->fraction, cond->clusters,
                    cond->largest_cluster, noun);
    std::printf("%-11s %-8s %-8s %-8s %s\n", "direction", "p_c", "ci95", "sd", "conducts");
    for (SpanDirection d : options.directions) {
        const ThresholdEstimate& t = perc.threshold(d);
        std::string conducts = "-";
        if (cond) {
            const auto k = static_cast<std::size_t>(d);
            conducts = cond->spans[k] ? "yes, cluster of " + std::to_string(cond->spanning_cluster[k]) + " " + noun
                                      : "no";
        }
        std::printf("%-11s %-8s %-8s %-8s %s\n", direction_name(d), fmt("%.4f", t.mean).c_str(),
                    fmt("%.4f", t.ci95).c_str(), fmt("%.4f", t.sd).c_str(), conducts.c_str());
        if (!t.defined) std::printf("            never spans, even fully occupied%s\n",
                                    d == SpanDirection::Vertical && zone == 0.0 && in.packing
                                        ? " (a poured top rarely touches the lid: try --top-zone 1)"
                                        : "");
    }
    if (ns.defined)
        std::printf("clusters at p = %.4f: %.1f per run, mean largest %.1f %s (%.4f of the %s)\n", ns.p,
                    ns.mean_clusters, ns.mean_largest, noun,
                    perc.discs() > 0 ? ns.mean_largest / static_cast<double>(perc.discs()) : 0.0, noun);
    if (fd.defined) {
        std::printf("fractal dimension of the largest cluster at p = %.4f (mean %.1f %s):\n", fd.p, fd.mean_mass, noun);
        std::printf("  mass-radius (sandbox)  %s +- %s\n", fmt("%.3f", fd.mass_radius.exponent).c_str(),
                    fmt("%.3f", fd.mass_radius.error).c_str());
        std::printf("  mass-radius (centre)   %s +- %s\n", fmt("%.3f", fd.mass_radius_centre.exponent).c_str(),
                    fmt("%.3f", fd.mass_radius_centre.error).c_str());
        std::printf("  box counting           %s +- %s\n", fmt("%.3f", fd.box_counting.exponent).c_str(),
                    fmt("%.3f", fd.box_counting.error).c_str());
    }
    std::printf("-> %s, %s\n", (fs::path(out_dir) / "percolation.csv").string().c_str(),
                (fs::path(out_dir) / "percolation.json").string().c_str());
    return 0;
}

}  // namespace pourpack::cli
