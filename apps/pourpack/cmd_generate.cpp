#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <numbers>

#include "commands.hpp"
#include "output_folder.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/io.hpp"
#include "pourpack/version.hpp"

namespace pourpack::cli {

namespace {

// The dense matrix is (n+4)^2 numbers: written by default only while small.
constexpr std::size_t kDenseLimit = 10000;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json stats_json(const CoordinationStats& s) {
    return {{"count", s.count}, {"mean", s.mean}, {"min", s.min}, {"max", s.max}};
}

}  // namespace

Progress::Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}

void Progress::operator()(std::uint64_t placed, std::uint64_t attempts) {
    if (!enabled_) return;
    std::fprintf(stderr, "\rpourpack: %llu discs placed, %llu attempts", static_cast<unsigned long long>(placed),
                 static_cast<unsigned long long>(attempts));
    shown_ = true;
}

void Progress::done() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
}

int run_generate(const GenerateArgs& args) {
    // Every input is checked before anything is created on disk.
    DepositionOptions options = make_deposition_options(args);
    const double eps = contact_eps(args, options.radii);
    const double zone_width = zone(args);
    Progress progress(!args.quiet);
    options.progress = [&progress](std::uint64_t placed, std::uint64_t attempts) { progress(placed, attempts); };
    OutputFolder folder(args.out);

    const auto t0 = std::chrono::steady_clock::now();
    Deposition deposition(options);
    deposition.compute();
    progress.done();
    const double deposition_s = seconds_since(t0);
    const Packing& packing = deposition.packing();

    const auto t1 = std::chrono::steady_clock::now();
    const ContactGraph graph = ContactGraph::build(packing, eps);
    const std::vector<std::uint32_t> f = graph.coordination();
    const CoordinationStats all = coordination_stats(f, {});
    const CoordinationStats interior = coordination_stats(f, interior_mask(packing, zone_width));
    const double contacts_s = seconds_since(t1);

    const auto t2 = std::chrono::steady_clock::now();
    const bool poly = !options.radii.is_monodisperse();
    io::write_particles_csv(folder.file("particles.csv"), packing);
    io::write_contacts_mtx(folder.file("contacts.mtx"), graph);
    const bool dense = args.dense || (!args.no_dense && graph.nodes() <= kDenseLimit);
    if (dense) io::write_connectivity_txt(folder.file("connectivity.txt"), packing, graph, poly);
    const double write_s = seconds_since(t2);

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
        {"method", args.method},
        {"dy", options.method == Method::Step ? (options.dy > 0 ? options.dy : 0.01 * options.radii.rmin()) : 0.0},
        {"eps", eps},
        {"zone", zone_width},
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
    s["timings"] = {{"deposition_s", deposition_s}, {"contacts_s", contacts_s}, {"write_s", write_s}};
    io::write_text_file(folder.file("summary.json"), s.dump(2) + "\n");
    folder.keep();

    if (!args.quiet)
        std::printf("%zu discs, packing fraction %.4f, mean coordination %.3f (interior %.3f over %zu discs) -> %s\n",
                    packing.size(), packing.packing_fraction(), all.mean, interior.mean, interior.count,
                    args.out.c_str());
    return 0;
}

}  // namespace pourpack::cli
