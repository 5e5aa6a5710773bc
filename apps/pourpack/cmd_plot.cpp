#include "cmd_plot.hpp"
#include "commands.hpp"  // run_voronoi_render, run_voronoi_plot

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "options.hpp"
#include "pourpack/analysis.hpp"
#include "pourpack/analysis_json.hpp"
#include "pourpack/container.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/format.hpp"
#include "pourpack/rdf.hpp"
#include "pourpack/render/plots.hpp"
#include "pourpack/tapping.hpp"

namespace fs = std::filesystem;

namespace pourpack::cli {

namespace {

using nlohmann::json;

json read_json(const fs::path& path) {
    try {
        return json::parse(io::read_text_file(path.string()));
    } catch (const json::exception& e) {
        throw InputError(path.string() + ": " + e.what());
    }
}

/// The requested size distribution from a summary or ensemble "parameters",
/// or null when it cannot be rebuilt (a sieve file that moved, say).
std::unique_ptr<RadiusDistribution> requested_distribution(const json& doc) {
    if (!doc.is_object() || !doc.contains("parameters") || !doc["parameters"].is_object() ||
        !doc["parameters"].contains("distribution"))
        return nullptr;
    try {
        return std::make_unique<RadiusDistribution>(
            make_distribution(distribution_args_from_json(doc["parameters"]["distribution"])));
    } catch (const InputError& e) {
        std::fprintf(stderr, "pourpack: plot: the requested distribution is not drawn (%s)\n", e.what());
        return nullptr;
    } catch (const json::exception& e) {
        std::fprintf(stderr, "pourpack: plot: the requested distribution is not drawn (%s)\n", e.what());
        return nullptr;
    }
}

std::string description_of(const json& doc) {
    if (doc.is_object() && doc.contains("parameters") && doc["parameters"].is_object() &&
        doc["parameters"].contains("distribution_description") &&
        doc["parameters"]["distribution_description"].is_string())
        return doc["parameters"]["distribution_description"].get<std::string>();
    return "";
}

// ------------------------------------------------------------------ JSON -> library types

/// Reads the values of one JSON document (analysis.json, ensemble.json) into
/// library types; anything missing or of the wrong type is an InputError
/// naming the file and the key.
class JsonReader {
public:
    explicit JsonReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& why) const {
        throw InputError(file_ + ": '" + key + "' " + why);
    }

    /// obj[name], key being "parent.name" (the path shown in messages).
    const json& member(const json& obj, const std::string& key) const {
        const std::string name = key.substr(key.rfind('.') + 1);  // npos + 1 = 0
        if (!obj.is_object()) fail(key, "is missing: its parent is not an object");
        const auto it = obj.find(name);
        if (it == obj.end()) fail(key, "is missing");
        return *it;
    }
    const json& object(const json& obj, const std::string& key) const {
        const json& v = member(obj, key);
        if (!v.is_object()) fail(key, "is not an object");
        return v;
    }
    const json& array(const json& obj, const std::string& key) const {
        const json& v = member(obj, key);
        if (!v.is_array()) fail(key, "is not an array");
        return v;
    }
    /// A number; null (how NaN is written) reads as NaN.
    double number(const json& v, const std::string& key) const {
        if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
        if (!v.is_number()) fail(key, "is not a number: " + v.dump());
        return v.get<double>();
    }
    double number_at(const json& obj, const std::string& key) const { return number(member(obj, key), key); }
    std::uint64_t count(const json& v, const std::string& key) const {
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
            fail(key, "is not a whole number >= 0: " + v.dump());
        return v.get<std::uint64_t>();
    }
    std::uint64_t count_at(const json& obj, const std::string& key) const { return count(member(obj, key), key); }
    std::vector<double> numbers(const json& obj, const std::string& key) const {
        std::vector<double> out;
        for (const json& v : array(obj, key)) out.push_back(number(v, key));
        return out;
    }
    std::vector<std::uint64_t> counts(const json& obj, const std::string& key) const {
        std::vector<std::uint64_t> out;
        for (const json& v : array(obj, key)) out.push_back(count(v, key));
        return out;
    }
    /// {"3": 10, "4": 80, ...}: coordination number -> discs.
    std::map<std::uint32_t, std::size_t> histogram(const json& obj, const std::string& key) const {
        std::map<std::uint32_t, std::size_t> out;
        for (const auto& [name, value] : object(obj, key).items()) {
            std::uint32_t f = 0;
            const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), f);
            if (name.empty() || ec != std::errc() || end != name.data() + name.size())
                fail(key, "has the key '" + name + "', not a whole number");
            out[f] = static_cast<std::size_t>(count(value, key + "." + name));
        }
        return out;
    }
    /// Arrays of one length.
    void same_length(std::size_t a, std::size_t b, const std::string& key) const {
        if (a != b) fail(key, "has " + std::to_string(b) + " entries, 'd_lo' " + std::to_string(a));
    }

private:
    std::string file_;
};

CoordinationSummary coordination_from_json(const JsonReader& in, const json& doc, const std::string& key) {
    const json& j = in.object(doc, key);
    CoordinationSummary s;
    s.count = in.count_at(j, key + ".count");
    s.mean = in.number_at(j, key + ".mean");
    s.std = in.number_at(j, key + ".std");
    s.min = static_cast<std::uint32_t>(std::min<std::uint64_t>(in.count_at(j, key + ".min"), UINT32_MAX));
    s.max = static_cast<std::uint32_t>(std::min<std::uint64_t>(in.count_at(j, key + ".max"), UINT32_MAX));
    s.histogram = in.histogram(j, key + ".histogram");
    return s;
}

/// analysis.json (as `pourpack analyze` writes it) back into the result.
AnalysisResult analysis_from_json(const json& doc, const std::string& file) {
    const JsonReader in(file);
    if (!doc.is_object()) throw InputError(file + ": not a JSON object");
    AnalysisResult a;
    a.n = in.count_at(doc, "n");
    a.width = in.number_at(doc, "width");
    a.height = in.number_at(doc, "height");
    a.rmin = in.number_at(doc, "rmin");
    a.rmax = in.number_at(doc, "rmax");
    const json& poly = in.member(doc, "polydisperse");
    if (!poly.is_boolean()) in.fail("polydisperse", "is not true or false");
    a.polydisperse = poly.get<bool>();
    a.packing_fraction = in.number_at(doc, "packing_fraction");
    a.packing_fraction_union = in.number_at(doc, "packing_fraction_union");
    a.packing_fraction_interior = in.number_at(doc, "packing_fraction_interior");
    a.zone = in.number_at(doc, "zone");
    const json& window = in.object(doc, "window");
    const char* const corners[] = {"x0", "x1", "y0", "y1"};
    for (std::size_t k = 0; k < 4; ++k) a.window[k] = in.number_at(window, std::string("window.") + corners[k]);
    a.interior_n = in.count_at(doc, "interior_n");
    a.coordination = coordination_from_json(in, doc, "coordination");
    a.coordination_all = coordination_from_json(in, doc, "coordination_all");
    if (doc.contains("dimension")) {
        const std::uint64_t d = in.count_at(doc, "dimension");
        if (d != 2 && d != 3) in.fail("dimension", "is not 2 or 3");
        a.dimension = static_cast<int>(d);
    }
    if (doc.contains("container")) {
        const json& c = doc["container"];
        if (!c.is_string() || (c.get<std::string>() != "cylinder" && c.get<std::string>() != "box"))
            in.fail("container", "is not \"box\" or \"cylinder\"");
        a.cylinder = c.get<std::string>() == "cylinder";
        if (a.cylinder) {
            a.cyl_radius = in.number_at(doc, "cyl_radius");
            a.window_radius = in.number_at(window, "window.radius");
        }
    }
    // The keys analyze wrote: the container's wall names (a cylinder's curved
    // wall is "cylinder"; its unused side nodes have none).
    const Container box = container_of(a);
    const json& walls = in.object(doc, "wall_contacts");
    for (const Wall w : walls_of(a.dimension))
        if (!a.cylinder || box.has_wall(w))
            a.wall_contacts[static_cast<std::size_t>(w)] =
                in.count_at(walls, std::string("wall_contacts.") + box.name_of(w));
    for (const json& c : in.array(doc, "by_radius"))
        a.by_radius.push_back({in.number_at(c, "by_radius.r_lo"), in.number_at(c, "by_radius.r_hi"),
                               in.count_at(c, "by_radius.count"), in.number_at(c, "by_radius.mean_coordination")});
    const json& p = in.object(doc, "profiles");
    const std::vector<double> lo = in.numbers(p, "profiles.d_lo"), hi = in.numbers(p, "profiles.d_hi");
    const std::vector<double> eta = in.numbers(p, "profiles.packing_fraction");
    const std::vector<double> f = in.numbers(p, "profiles.mean_coordination");
    const std::vector<std::uint64_t> count = in.counts(p, "profiles.count");
    in.same_length(lo.size(), hi.size(), "profiles.d_hi");
    in.same_length(lo.size(), eta.size(), "profiles.packing_fraction");
    in.same_length(lo.size(), f.size(), "profiles.mean_coordination");
    in.same_length(lo.size(), count.size(), "profiles.count");
    for (std::size_t i = 0; i < lo.size(); ++i) a.profiles.push_back({lo[i], hi[i], eta[i], count[i], f[i]});
    if (a.cylinder && doc.contains("radial_profile")) {
        const json& q = in.object(doc, "radial_profile");
        const double bin = in.number_at(q, "radial_profile.bin_width");
        const std::vector<double> d = in.numbers(q, "radial_profile.distance");
        const std::vector<double> qeta = in.numbers(q, "radial_profile.packing_fraction");
        const std::vector<double> qf = in.numbers(q, "radial_profile.mean_coordination");
        const std::vector<std::uint64_t> qcount = in.counts(q, "radial_profile.count");
        in.same_length(d.size(), qeta.size(), "radial_profile.packing_fraction");
        in.same_length(d.size(), qf.size(), "radial_profile.mean_coordination");
        in.same_length(d.size(), qcount.size(), "radial_profile.count");
        // Each bin is [distance, distance + bin_width), the last cut at the axis.
        for (std::size_t i = 0; i < d.size(); ++i)
            a.radial_profile.push_back({d[i], std::min(d[i] + bin, a.cyl_radius), qeta[i], qcount[i], qf[i]});
    }
    return a;
}

Estimate estimate_from_json(const JsonReader& in, const json& j, const std::string& key) {
    Estimate e;
    e.mean = in.number_at(j, key + ".mean");
    e.std = in.number_at(j, key + ".std");
    e.ci95 = in.number_at(j, key + ".ci95");
    e.count = in.count_at(j, key + ".count");
    return e;
}

/// ensemble.json (as `pourpack ensemble` writes it) back into the pooled
/// results. Rmax is the requested distribution's (NaN when it cannot be
/// rebuilt); the profiles' standard deviations are not in the file (NaN).
EnsembleResult ensemble_from_json(const json& doc, const std::string& file) {
    const JsonReader in(file);
    if (!doc.is_object()) throw InputError(file + ": not a JSON object");
    EnsembleResult e;
    e.runs = in.count_at(doc, "runs");
    for (const auto& [name, value] : in.object(doc, "metrics").items())
        e.metrics[name] = estimate_from_json(in, value, "metrics." + name);
    e.coordination_histogram = in.histogram(doc, "coordination_histogram");
    const json& p = in.object(doc, "profiles");
    const std::vector<double> lo = in.numbers(p, "profiles.d_lo"), hi = in.numbers(p, "profiles.d_hi");
    in.same_length(lo.size(), hi.size(), "profiles.d_hi");
    e.profiles.resize(lo.size());
    for (std::size_t i = 0; i < lo.size(); ++i) {
        e.profiles[i].d_lo = lo[i];
        e.profiles[i].d_hi = hi[i];
    }
    for (auto [key, field] : {std::pair{"packing_fraction", &PooledProfileBin::packing_fraction},
                              std::pair{"mean_coordination", &PooledProfileBin::mean_coordination}}) {
        const std::string base = std::string("profiles.") + key;
        const json& q = in.object(p, base);
        const std::vector<double> mean = in.numbers(q, base + ".mean"), ci = in.numbers(q, base + ".ci95");
        const std::vector<std::uint64_t> runs = in.counts(q, base + ".runs");
        in.same_length(lo.size(), mean.size(), base + ".mean");
        in.same_length(lo.size(), ci.size(), base + ".ci95");
        in.same_length(lo.size(), runs.size(), base + ".runs");
        for (std::size_t i = 0; i < lo.size(); ++i)
            e.profiles[i].*field = {runs[i], mean[i], std::numeric_limits<double>::quiet_NaN(), ci[i]};
    }
    const json& widths = in.object(doc, "boundary_width_rmax");
    e.boundary_width_packing_fraction = in.number_at(widths, "boundary_width_rmax.packing_fraction");
    e.boundary_width_coordination = in.number_at(widths, "boundary_width_rmax.coordination");
    const json& par = in.object(doc, "parameters");
    e.zone = in.number_at(par, "parameters.zone");
    const auto requested = requested_distribution(doc);
    e.rmax = requested ? requested->rmax() : std::numeric_limits<double>::quiet_NaN();
    return e;
}

/// The analysis of a packing folder: its analysis.json when `pourpack
/// analyze` wrote one, else computed here (with the run's boundary zone) and
/// not written.
AnalysisResult folder_analysis(const fs::path& dir, const PlotArgs& a) {
    const fs::path file = dir / "analysis.json";
    if (fs::is_directory(dir) && fs::exists(file)) return analysis_from_json(read_json(file), file.string());
    const LoadedInput input = load_input(dir.string(), a.input, stderr, a.quiet);
    const LoadedFolder& in = input.loaded;
    AnalysisOptions options;
    options.zone = in.summary.zone;
    PackingAnalysis analysis(options);
    analysis.compute(in.packing, in.graph);
    return analysis.result();
}

/// The radii of a packing folder, or pooled over the run-* folders of an
/// ensemble kept with --keep.
render::Figure radius_plot(const fs::path& dir, bool ensemble, int bins, const PlotArgs& a) {
    if (!ensemble) {
        const LoadedInput input = load_input(dir.string(), a.input, stderr, a.quiet);
        const LoadedFolder& in = input.loaded;
        const json summary = in.summary.present ? json::parse(in.summary.json) : json();
        const auto requested = requested_distribution(summary);
        return render::radius_figure(in.packing.r, requested.get(), description_of(summary), bins);
    }
    std::vector<fs::path> runs;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_directory() && entry.path().filename().string().rfind("run-", 0) == 0) runs.push_back(entry.path());
    if (runs.empty())
        throw InputError("plot --what radius: the ensemble '" + dir.string() +
                         "' kept no runs (run `pourpack ensemble ... --keep`)");
    std::sort(runs.begin(), runs.end());
    std::vector<double> radii;
    for (const fs::path& run : runs) {
        const LoadedFolder in = load_folder(run.string());
        radii.insert(radii.end(), in.packing.r.begin(), in.packing.r.end());
    }
    const json doc = read_json(dir / "ensemble.json");
    const auto requested = requested_distribution(doc);
    return render::radius_figure(radii, requested.get(), description_of(doc), bins, runs.size());
}

}  // namespace

void add_plot_options(CLI::App& cmd, PlotArgs& a) {
    cmd.add_option("dir", a.dir,
                   "a packing folder (its analysis.json if there, else analysed here), an ensemble folder "
                   "(ensemble.json), or a particle file (.csv, .npy, .xyz, LAMMPS .dump)")
        ->required();
    add_packing_input_options(cmd, a.input);
    cmd.add_option("--what", a.what, "coordination|profile|radial|radius|voronoi|compaction|rdf|sweep (default coordination; "
                   "radial: a cylinder's radial profile; compaction: the "
                   "taps.csv of a folder `pourpack tap` wrote, or the file itself; rdf: the rdf.csv of "
                   "`analyze --rdf`; sweep: the sweep.csv of `pourpack sweep`)");
    cmd.add_option("--x", a.x, "--what sweep: the parameter on the x axis (default: the sweep's first)");
    cmd.add_option("--y", a.y, "--what sweep: the metric, e.g. packing_fraction_interior, f_mean (default packing_fraction)");
    cmd.add_option("--out", a.out, "FILE.png|.svg|.pdf")->required();
    cmd.add_option("--width-px", a.width_px, "plot width in pixels (default 900; the height follows)");
    cmd.add_option("--bins", a.bins, "bins of the radius histogram (default: sqrt(n), 5..30)");
    cmd.add_flag("--quiet", a.quiet, "print nothing on success");
}

int run_plot(const PlotArgs& a) {
    if (a.what == "voronoi") return run_voronoi_plot(a);  // cmd_voronoi.cpp
    const render::PlotKind kind = render::parse_plot_kind(a.what);
    render::image_format(a.out);
    const std::uint64_t width = parse_unsigned(a.width_px, "--width-px");
    if (width < 200 || width > 32767) throw InputError("--width-px: '" + a.width_px + "' is not in 200..32767");
    int bins = 0;
    if (!a.bins.empty()) {
        const std::uint64_t b = parse_unsigned(a.bins, "--bins");
        if (b < 1 || b > 1000) throw InputError("--bins: '" + a.bins + "' is not in 1..1000");
        bins = static_cast<int>(b);
    }
    if (kind != render::PlotKind::Sweep && !(a.x.empty() && a.y.empty()))
        throw InputError(std::string(a.x.empty() ? "--y " + a.y : "--x " + a.x) + ": only with --what sweep");
    const fs::path dir(a.dir);
    if (!fs::exists(dir)) throw InputError("plot: '" + a.dir + "' is neither a folder nor a file");
    const bool ensemble = fs::is_directory(dir) && fs::exists(dir / "ensemble.json");
    render::Figure figure;
    if (kind == render::PlotKind::Sweep) {
        const fs::path csv = fs::is_directory(dir) ? dir / "sweep.csv" : dir;
        if (!fs::is_regular_file(csv))
            throw InputError("plot --what sweep: '" + a.dir + "' has no sweep.csv (written by `pourpack sweep`)");
        const SweepTable table = read_sweep_csv(csv.string());
        figure = render::sweep_figure(table, a.x.empty() ? table.parameters.front() : a.x,
                                      a.y.empty() ? std::string("packing_fraction") : a.y);
    } else if (kind == render::PlotKind::Rdf) {
        // DIR/rdf.csv of `analyze --rdf` (or the file itself); the shells of
        // equal particles from DIR/analysis.json, written beside it.
        const fs::path csv = fs::is_directory(dir) ? dir / "rdf.csv" : dir;
        if (!fs::is_regular_file(csv))
            throw InputError("plot --what rdf: '" + a.dir + "' has no rdf.csv (written by `pourpack analyze --rdf`)");
        std::vector<double> r, g;
        read_rdf_csv(csv.string(), r, g);
        double diameter = 0.0;
        int dimension = 2;
        std::string title = "g(r) of " + csv.parent_path().filename().string();
        const fs::path json_file = csv.parent_path() / "analysis.json";
        if (fs::is_directory(dir) && fs::exists(json_file)) {
            const AnalysisResult an = analysis_from_json(read_json(json_file), json_file.string());
            dimension = an.dimension;
            if (an.rmin == an.rmax) diameter = 2.0 * an.rmax;
            char buf[160];
            std::snprintf(buf, sizeof buf, "g(r): %zu %s, R %s%g", an.n, dimension == 3 ? "spheres" : "discs",
                          an.rmin == an.rmax ? "= " : "", an.rmin);
            title = buf;
            if (an.rmin != an.rmax) {
                std::snprintf(buf, sizeof buf, "..%g", an.rmax);
                title += buf;
            }
        }
        figure = render::rdf_figure(r, g, diameter, dimension, title);
    } else if (kind == render::PlotKind::Compaction) {
        const fs::path csv = fs::is_directory(dir) ? dir / "taps.csv" : dir;
        if (!fs::is_regular_file(csv))
            throw InputError("plot --what compaction: '" + a.dir + "' has no taps.csv (written by `pourpack tap`)");
        figure = render::compaction_figure(read_taps_csv(csv.string()));
    } else if (kind == render::PlotKind::Radius) {
        figure = radius_plot(dir, ensemble, bins, a);
    } else if (kind == render::PlotKind::Radial) {
        if (ensemble) throw InputError("plot --what radial: '" + a.dir + "' is an ensemble; radial profiles are per packing");
        figure = render::radial_profile_figure(folder_analysis(dir, a));
    } else if (ensemble) {
        const fs::path file = dir / "ensemble.json";
        const EnsembleResult e = ensemble_from_json(read_json(file), file.string());
        figure = kind == render::PlotKind::Coordination ? render::coordination_figure(e) : render::profile_figure(e);
    } else {
        const AnalysisResult analysis = folder_analysis(dir, a);
        figure = kind == render::PlotKind::Coordination ? render::coordination_figure(analysis)
                                                        : render::profile_figure(analysis);
    }
    const fs::path out(a.out);
    if (out.has_parent_path() && !fs::exists(out.parent_path())) {
        std::error_code ec;
        fs::create_directories(out.parent_path(), ec);
        if (ec) throw InputError("--out: cannot create '" + out.parent_path().string() + "': " + ec.message());
    }
    render::write_figure(figure, a.out, static_cast<int>(width));
    if (!a.quiet) std::printf("%s: %s plot of %s\n", a.out.c_str(), a.what.c_str(), a.dir.c_str());
    return 0;
}

}  // namespace pourpack::cli
