#include "pourpack/packing_writer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>

#include "pourpack/coordination.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"
#include "pourpack/export.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
#include "pourpack/version.hpp"

namespace pourpack {

namespace {

// The dense matrix is (n+4)^2 numbers: written by default only while small.
constexpr std::size_t kDenseLimit = 10000;

nlohmann::json stats_json(const CoordinationStats& s) {
    return {{"count", s.count}, {"mean", s.mean}, {"min", s.min}, {"max", s.max}};
}

// What a format writes from: the packing, its contacts, and its summary (the
// parameters: eps, neck, seed, the size distribution, for formats that keep
// metadata).
struct FormatInput {
    const Packing& packing;
    const ContactGraph& graph;
    const nlohmann::json& summary;
};

// Names a file of the folder: registers it with the folder (clean-up,
// completion mark) and the list of names written, and returns its path.
struct NamedFile {
    OutputFolder& folder;
    std::vector<std::string>& names;
    std::string operator()(const char* name) {
        names.emplace_back(name);
        return folder.file(name);
    }
};

struct Format {
    const char* name;
    void (*write)(NamedFile& file, const FormatInput& in);
};

// An exchange format (export.hpp) beside the packing's own files, with what
// the summary records of the run.
template <io::ExportFormat F>
void write_exchange(NamedFile& file, const FormatInput& in) {
    FolderSummary summary = parse_summary(in.summary.dump(), "summary.json");
    summary.present = true;
    io::write_export(F, file(io::export_file_name(F)), in.packing, in.graph, in.packing.box,
                     io::export_metadata(summary));
}

// The table of formats; a new format (SPEC section 10) is a new row.
constexpr std::array<Format, 6> kFormats{{
    {"csv",
     [](NamedFile& file, const FormatInput& in) {
         io::write_particles_csv(file("particles.csv"), in.packing);
         io::write_contacts_mtx(file("contacts.mtx"), in.graph);
     }},
    {"npy",
     [](NamedFile& file, const FormatInput& in) {
         io::write_particles_npy(file("particles.npy"), in.packing);
         io::write_contacts_npy(file("contacts.npy"), in.graph);
     }},
    {"mat", write_exchange<io::ExportFormat::Mat>},
    {"xyz", write_exchange<io::ExportFormat::Xyz>},
    {"lammps", write_exchange<io::ExportFormat::Lammps>},
    {"vtp", write_exchange<io::ExportFormat::Vtp>},
}};

const Format& find_format(std::string_view name) {
    for (const Format& f : kFormats)
        if (name == f.name) return f;
    std::string known;
    for (const Format& f : kFormats) known += (known.empty() ? "'" : ", '") + std::string(f.name) + "'";
    throw InputError("format '" + std::string(name) + "' is none of " + known);
}

}  // namespace

PackingRun packing_run(const Deposition& deposition, const DistributionSpec& distribution, double eps, double zone) {
    PackingRun run;
    run.options = deposition.options();
    run.options.progress = nullptr;
    run.distribution = distribution;
    run.stats = deposition.stats();
    for (const DiscTrace& t : deposition.traces()) run.traced.push_back(t.disc);
    run.eps = eps;
    run.zone = zone;
    return run;
}

std::string distribution_json(const DistributionSpec& a) {
    nlohmann::json j;
    j["radius"] = a.radius.empty() && a.mixture.empty() && a.sieve.empty() && a.normal.empty() && a.lognormal.empty()
                      ? std::string("7")
                      : a.radius;
    j["mixture"] = a.mixture;
    j["by"] = a.by;
    j["normal"] = a.normal;
    j["lognormal"] = a.lognormal;
    j["sieve"] = a.sieve;
    return j.dump();
}

DistributionSpec distribution_spec_from_json(std::string_view object_json) {
    const nlohmann::json j = nlohmann::json::parse(object_json, nullptr, false);
    if (!j.is_object()) throw InputError("the size distribution is not a JSON object");
    DistributionSpec a;
    for (auto [key, field] : {std::pair{"radius", &a.radius}, std::pair{"mixture", &a.mixture},
                              std::pair{"by", &a.by}, std::pair{"normal", &a.normal},
                              std::pair{"lognormal", &a.lognormal}, std::pair{"sieve", &a.sieve}})
        if (j.contains(key) && j[key].is_string()) *field = j[key].get<std::string>();
    return a;
}

std::string packing_summary(const Packing& packing, const ContactGraph& graph, const PackingRun& run, bool dense) {
    return packing_summary(packing_figures(packing, graph, run.zone), run, dense);
}

std::string packing_summary(const PackingFigures& figures, const PackingRun& run, bool dense) {
    const DepositionOptions& options = run.options;
    const CoordinationStats& all = figures.all;
    const CoordinationStats& interior = figures.interior;
    nlohmann::json s;
    s["version"] = version;
    s["dimension"] = options.box.dimension;
    s["parameters"] = {
        {"width", options.box.width},
        {"height", options.box.has_lid() ? nlohmann::json(options.box.height) : nlohmann::json(nullptr)},
        {"distribution", nlohmann::json::parse(distribution_json(run.distribution))},
        {"distribution_description", options.radii.describe()},
        {"rmin", options.radii.rmin()},
        {"rmax", options.radii.rmax()},
        {"seed", options.seed},
        {"max_failures", options.max_failures},
        {"count", options.count},
        {"method", options.method == Method::Exact ? "exact" : options.method == Method::Step ? "step" : "rsa"},
        {"dy", options.method == Method::Step ? (options.dy > 0 ? options.dy : 0.01 * options.radii.rmin()) : 0.0},
        {"eps", run.eps},
        {"neck", options.neck},
        {"zone", run.zone},
        {"dense", dense},
    };
    if (options.box.dimension == 3) s["parameters"]["depth"] = options.box.depth;
    if (options.box.periodic) s["parameters"]["periodic"] = true;
    if (options.box.cylinder) {
        s["parameters"]["container"] = "cylinder";
        s["parameters"]["cyl_radius"] = options.box.cyl_radius;
    }
    // Only when set: summaries without rolling friction stay as they were.
    if (options.rolling_angle > 0.0) s["parameters"]["rolling_angle"] = options.rolling_angle;
    s["n"] = figures.n;
    s["attempts"] = run.stats.attempts;
    s["discards"] = run.stats.discards;
    s["locked"] = run.stats.locked;
    s["segments"] = run.stats.events;
    if (options.box.dimension == 3) s["balances"] = run.stats.balances;
    if (options.method == Method::Rsa) {
        // Random sequential addition (deposition/rsa.hpp): how it stopped.
        const double target = options.target_fraction;
        const double eta = figures.packing_fraction;
        const bool reached = target > 0.0 && eta >= target;
        s["parameters"]["target_fraction"] = target > 0.0 ? nlohmann::json(target) : nlohmann::json(nullptr);
        s["rsa"] = {
            {"target_fraction", s["parameters"]["target_fraction"]},
            {"reached_fraction", eta},
            {"target_reached", target > 0.0 ? nlohmann::json(reached) : nlohmann::json(nullptr)},
            {"attempts", run.stats.attempts},
            {"rejections", run.stats.discards},
            {"last_rejections", run.stats.last_rejections},
            {"stopped_by", reached                                         ? "target"
                           : options.count && figures.n >= options.count ? "count"
                                                                              : "max_failures"},
        };
    }
    s["top"] = figures.top;
    s["packing_fraction"] = figures.packing_fraction;
    s["contacts"] = figures.contacts;
    s["wall_contacts"] = nlohmann::json::object();
    // A cylinder names its curved wall "cylinder" and leaves out the three
    // side nodes that touch nothing.
    for (const Wall w : options.box.walls())
        if (options.box.has_wall(w) || !options.box.cylinder)
            s["wall_contacts"][options.box.name_of(w)] = figures.walls[static_cast<std::size_t>(w)];
    s["coordination_all"] = stats_json(all);
    s["coordination_interior"] = stats_json(interior);
    s["mean_coordination"] = all.mean;
    s["mean_coordination_interior"] = interior.mean;
    if (!options.trace.empty()) {
        s["traced"] = nlohmann::json::array();
        for (const std::uint64_t i : run.traced) s["traced"].push_back(i + 1);
    }
    return s.dump();
}

std::vector<std::string> packing_formats() {
    std::vector<std::string> names;
    for (const Format& f : kFormats) names.emplace_back(f.name);
    return names;
}

std::vector<std::string> format_list(std::string_view format_option) {
    // A comma-separated list; "both" is csv,npy. Each format once, in the
    // order given; one of csv and npy at least (the folder's own files).
    // "none": no particle or contact files (summary.json only; statistics
    // of a run whose particles are not wanted).
    if (format_option == "none") return {};
    std::vector<std::string> out;
    auto add = [&](std::string_view name) {
        for (const std::string& f : out)
            if (f == name) return;
        out.emplace_back(name);
    };
    for (std::string_view name : split_list(format_option, ',')) {
        if (name == "both") {
            add("csv");
            add("npy");
            continue;
        }
        bool known = false;
        for (const Format& f : kFormats) known = known || name == f.name;
        if (name == "none")
            throw InputError("--format: 'none' (no particle files) cannot be combined with others, got '" +
                             std::string(format_option) + "'");
        if (!known)
            throw InputError("--format: '" + std::string(name) +
                             "' is not 'csv', 'npy', 'both', 'none', 'mat', 'xyz', 'lammps' or 'vtp'");
        add(name);
    }
    const bool own = std::find(out.begin(), out.end(), "csv") != out.end() ||
                     std::find(out.begin(), out.end(), "npy") != out.end();
    if (!own) throw InputError("--format: '" + std::string(format_option) + "' has neither csv nor npy (or both)");
    return out;
}

bool dense_by_default(std::size_t nodes) { return nodes <= kDenseLimit; }

bool dense_by_default(const ContactGraph& graph) { return dense_by_default(graph.nodes()); }

std::string write_packing_folder(OutputFolder& folder, const Packing& packing, const ContactGraph& graph,
                                 std::string_view summary, const PackingFiles& files) {
    nlohmann::json s = nlohmann::json::parse(summary, nullptr, false);
    if (!s.is_object()) throw InputError("write_packing_folder: the summary is not a JSON object");
    std::vector<const Format*> formats;
    for (const std::string& name : files.formats) formats.push_back(&find_format(name));

    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> names;
    NamedFile file{folder, names};
    const FormatInput input{packing, graph, s};
    for (const Format* f : formats) {
        const std::vector<std::string> done = files.streamed ? files.streamed->names(f->name) : std::vector<std::string>{};
        if (done.empty()) f->write(file, input);
        for (const std::string& name : done) file(name.c_str());
    }
    if (files.dense)
        io::write_connectivity_txt(file("connectivity.txt"), packing, graph,
                                   packing.min_radius() != packing.max_radius());
    if (files.traces) io::write_trace_csv(file("trace.csv"), *files.traces, packing.dimension());
    const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    names.emplace_back("summary.json");
    s["files"] = names;
    if (s.contains("timings") && s["timings"].is_object())
        s["timings"]["write_s"] = write_s + s["timings"].value("write_s", 0.0);  // plus a stream's
    const std::string text = s.dump(2) + "\n";
    io::write_text_file(folder.file("summary.json"), text);
    return text;
}

}  // namespace pourpack
