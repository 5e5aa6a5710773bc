#include "packing_folder.hpp"

#include <filesystem>
#include <limits>

#include "pourpack/coordination.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/version.hpp"

namespace fs = std::filesystem;

namespace pourpack::cli {

namespace {

// The dense matrix is (n+4)^2 numbers: written by default only while small.
constexpr std::size_t kDenseLimit = 10000;

nlohmann::json stats_json(const CoordinationStats& s) {
    return {{"count", s.count}, {"mean", s.mean}, {"min", s.min}, {"max", s.max}};
}

}  // namespace

bool write_dense(const GenerateArgs& args, const ContactGraph& graph) {
    return args.dense || (!args.no_dense && graph.nodes() <= kDenseLimit);
}

nlohmann::json make_summary(const GenerateArgs& args, const DepositionOptions& options, const Deposition& deposition,
                            const ContactGraph& graph, double eps, double zone, bool dense) {
    const Packing& packing = deposition.packing();
    const std::vector<std::uint32_t> f = graph.coordination();
    const CoordinationStats all = coordination_stats(f, {});
    const CoordinationStats interior = coordination_stats(f, interior_mask(packing, zone));
    const auto walls = graph.wall_contacts();
    nlohmann::json s;
    s["version"] = version;
    s["parameters"] = {
        {"width", options.box.width},
        {"height", options.box.has_lid() ? nlohmann::json(options.box.height) : nlohmann::json(nullptr)},
        {"distribution", to_json(args.radii)},
        {"distribution_description", options.radii.describe()},
        {"rmin", options.radii.rmin()},
        {"rmax", options.radii.rmax()},
        {"seed", options.seed},
        {"max_failures", options.max_failures},
        {"count", options.count},
        {"method", options.method == Method::Exact ? "exact" : "step"},
        {"dy", options.method == Method::Step ? (options.dy > 0 ? options.dy : 0.01 * options.radii.rmin()) : 0.0},
        {"eps", eps},
        {"neck", options.neck},
        {"zone", zone},
        {"dense", dense},
    };
    s["n"] = packing.size();
    s["attempts"] = deposition.stats().attempts;
    s["discards"] = deposition.stats().discards;
    s["locked"] = deposition.stats().locked;
    s["segments"] = deposition.stats().events;
    s["top"] = packing.top();
    s["packing_fraction"] = packing.packing_fraction();
    s["contacts"] = graph.edges().size();
    s["wall_contacts"] = {{"floor", walls[0]}, {"left", walls[1]}, {"right", walls[2]}, {"lid", walls[3]}};
    s["coordination_all"] = stats_json(all);
    s["coordination_interior"] = stats_json(interior);
    s["mean_coordination"] = all.mean;
    s["mean_coordination_interior"] = interior.mean;
    s["files"] = dense ? nlohmann::json{"particles.csv", "contacts.mtx", "connectivity.txt", "summary.json"}
                       : nlohmann::json{"particles.csv", "contacts.mtx", "summary.json"};
    return s;
}

void write_packing_files(OutputFolder& folder, const Packing& packing, const ContactGraph& graph, bool dense) {
    io::write_particles_csv(folder.file("particles.csv"), packing);
    io::write_contacts_mtx(folder.file("contacts.mtx"), graph);
    if (dense) io::write_connectivity_txt(folder.file("connectivity.txt"), packing, graph, packing.min_radius() != packing.max_radius());
}

LoadedPacking load_packing_folder(const std::string& dir_name, std::optional<double> width,
                                  std::optional<double> height) {
    const fs::path dir(dir_name);
    if (!fs::is_directory(dir)) throw InputError("'" + dir_name + "' is not a folder");
    LoadedPacking out;
    const fs::path summary = dir / "summary.json";
    if (fs::exists(summary)) {
        try {
            out.summary = nlohmann::json::parse(io::read_text_file(summary.string()));
            const auto& par = out.summary.at("parameters");
            out.packing.box.width = par.at("width").get<double>();
            out.packing.box.height = par.at("height").is_null() ? std::numeric_limits<double>::infinity()
                                                                 : par.at("height").get<double>();
        } catch (const nlohmann::json::exception& e) {
            throw InputError(summary.string() + ": " + e.what());
        }
    } else if (!width) {
        throw InputError("'" + dir_name + "' has no summary.json: give the box with --width (and --height)");
    } else if (!height) {
        height = std::numeric_limits<double>::infinity();
    }
    if (width) out.packing.box.width = *width;
    if (height) out.packing.box.height = *height;
    io::read_particles_csv((dir / "particles.csv").string(), out.packing);
    const fs::path mtx = dir / "contacts.mtx";
    if (fs::exists(mtx)) {
        out.graph = io::read_contacts_mtx(mtx.string());
        out.has_matrix = true;
        if (out.graph.discs() != out.packing.size())
            throw InputError(mtx.string() + " has " + std::to_string(out.graph.discs()) + " disc nodes, particles.csv " +
                             std::to_string(out.packing.size()) + " discs");
    }
    return out;
}

}  // namespace pourpack::cli
