#include "packing_folder.hpp"

#include <filesystem>
#include <limits>

#include "pourpack/coordination.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"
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
    s["dimension"] = options.box.dimension;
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
    if (options.box.dimension == 3) s["parameters"]["depth"] = options.box.depth;
    if (options.box.periodic) s["parameters"]["periodic"] = true;
    s["n"] = packing.size();
    s["attempts"] = deposition.stats().attempts;
    s["discards"] = deposition.stats().discards;
    s["locked"] = deposition.stats().locked;
    s["segments"] = deposition.stats().events;
    if (options.box.dimension == 3) s["balances"] = deposition.stats().balances;
    s["top"] = packing.top();
    s["packing_fraction"] = packing.packing_fraction();
    s["contacts"] = graph.edges().size();
    s["wall_contacts"] = nlohmann::json::object();
    for (const Wall w : packing.box.walls()) s["wall_contacts"][wall_name(w)] = walls[static_cast<std::size_t>(w)];
    s["coordination_all"] = stats_json(all);
    s["coordination_interior"] = stats_json(interior);
    s["mean_coordination"] = all.mean;
    s["mean_coordination_interior"] = interior.mean;
    return s;
}

std::vector<std::string> write_packing_files(OutputFolder& folder, const Packing& packing, const ContactGraph& graph,
                                             bool dense, const std::string& format) {
    std::vector<std::string> names;
    auto add = [&](const char* name) {
        names.emplace_back(name);
        return folder.file(name);
    };
    if (format != "npy") {
        io::write_particles_csv(add("particles.csv"), packing);
        io::write_contacts_mtx(add("contacts.mtx"), graph);
    }
    if (format != "csv") {
        io::write_particles_npy(add("particles.npy"), packing);
        io::write_contacts_npy(add("contacts.npy"), graph);
    }
    if (dense)
        io::write_connectivity_txt(add("connectivity.txt"), packing, graph, packing.min_radius() != packing.max_radius());
    return names;
}

}  // namespace pourpack::cli
