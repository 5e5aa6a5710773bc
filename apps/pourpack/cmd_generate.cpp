#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "output_folder.hpp"
#include "pourpack/analysis.hpp"
#include "pourpack/calibration.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/packing_stream.hpp"
#include "pourpack/packing_writer.hpp"

namespace pourpack::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A guess of how many particles a run places, for the streamed files'
// headers (only its number of digits matters): the count, or what fills the
// box under the lid at a packing fraction of 0.8 (2D) or 0.6 (3D).
std::uint64_t expected_particles(const DepositionOptions& o) {
    if (o.count) return o.count;
    const double r = 0.5 * (o.radii.rmin() + o.radii.rmax());
    const double pi = std::numbers::pi;
    const double fill = o.box.dimension == 3 ? 0.6 * o.box.width * o.box.depth * o.box.height / (4.0 / 3.0 * pi * r * r * r)
                                             : 0.8 * o.box.width * o.box.height / (pi * r * r);
    return fill >= 1.0 && fill < 1e15 ? static_cast<std::uint64_t>(fill) : 1;
}

}  // namespace

Progress::Progress(bool enabled, const char* what) : enabled_(enabled && isatty(STDERR_FILENO)), what_(what) {}

void Progress::operator()(std::uint64_t placed, std::uint64_t attempts) {
    if (!enabled_) return;
    std::fprintf(stderr, "\rpourpack: %llu %s placed, %llu attempts", static_cast<unsigned long long>(placed), what_,
                 static_cast<unsigned long long>(attempts));
    shown_ = true;
}

void Progress::bar(std::size_t k, std::size_t n, const char* what) {
    if (!enabled_ || n == 0) return;
    const int width = 40;
    const int filled = static_cast<int>(static_cast<double>(width) * static_cast<double>(k) / static_cast<double>(n));
    std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", what, filled, "########################################",
                 width - filled, "", k, n);
    shown_ = true;
}

void Progress::done() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
}

namespace {

// summary.json's "target": the packing fraction asked for, the angle the
// calibration gave and the mean it expects there, and this packing's
// interior packing fraction (null when streamed: the particles are gone).
nlohmann::json target_json(const TargetChoice& t, const Packing& packing, const ContactGraph& graph,
                           double zone_width, bool streamed) {
    nlohmann::json j = {{"eta_interior", t.target},
                        {"rolling_angle", t.rolling_angle},
                        {"calibration", t.source},
                        {"calibration_runs", t.runs},
                        {"expected_mean", t.expected.mean},
                        {"expected_ci95", t.expected.ci95},
                        {"reached", nullptr}};
    if (!streamed) {
        AnalysisOptions a;
        a.zone = zone_width;
        a.profiles = a.bond_order = false;
        PackingAnalysis analysis(a);
        analysis.compute(packing, graph);
        j["reached"] = analysis.result().packing_fraction_interior;
    }
    return j;
}

}  // namespace

int run_generate(const GenerateArgs& args) {
    // Every input is checked before anything is created on disk.
    TargetChoice chosen;  // with --target-eta
    DepositionOptions options = make_deposition_options(args, /*for_generate=*/true, &chosen);
    const double eps = contact_eps(args, options.radii);
    const double zone_width = zone(args);
    const char* const noun = options.box.dimension == 3 ? "spheres" : "discs";
    Progress progress(!args.quiet, noun);
    options.progress = [&progress](std::uint64_t placed, std::uint64_t attempts) { progress(placed, attempts); };
    const std::vector<std::string> formats = format_list(args.format);
    OutputFolder folder(args.out);

    // The contacts are found, and the csv / npy files written, on a second
    // thread while the deposition runs (packing_stream.hpp).
    const auto t0 = std::chrono::steady_clock::now();
    const PackingStream::Eviction eviction{options.radii.rmin(), zone_width, stream_window(args)};
    const bool streaming = generate_streams(args, options);
    PackingStream stream(folder, formats, options.box, eps, options.neck, options.radii.rmax(),
                         expected_particles(options), streaming ? &eviction : nullptr);
    options.on_placed = [&stream](const PlacedBlock& block) { stream.add(block); };
    options.keep_particles = false;  // the stream's copy is the one kept
    if (streaming) options.evictable = [&stream] { return stream.evictable(); };
    Deposition deposition(options);
    deposition.compute();
    progress.done();
    const double deposition_s = seconds_since(t0);
    stream.finish();
    // Streamed: the particles and the graph are in the files only (the
    // summary's figures were kept as they went); else both are at hand.
    const Packing packing = stream.evicted() ? deposition.packing() : stream.take_particles(deposition.packing().box);
    const PackingRun run = packing_run(deposition, args.radii, eps, zone_width);
    const PackingFigures figures =
        stream.evicted() ? stream.figures()
                         : packing_figures(packing, stream.coordination(), stream.contact_count(), stream.wall_counts(),
                                           zone_width);

    PackingFiles files = packing_files(args, figures.n + static_cast<std::size_t>(wall_count(options.box.dimension)));
    if (stream.evicted()) files.dense = false;  // more particles than dense_by_default allows (kMinWindow)
    files.streamed = &stream;
    // The graph is built only for the files that need it: connectivity.txt
    // and the exchange formats (the stream wrote csv and npy itself).
    const bool target = !args.target_eta.empty();
    const bool graph_needed =
        !stream.evicted() && (target || files.dense ||
                              std::any_of(files.formats.begin(), files.formats.end(),
                                          [&](const std::string& f) { return stream.names(f).empty(); }));
    const ContactGraph graph = graph_needed ? stream.graph() : ContactGraph{};
    if (!options.trace.empty()) {
        files.traces = &deposition.traces();
        for (const std::uint64_t i : options.trace)
            if (i >= figures.n)
                std::fprintf(stderr, "pourpack: --trace: disc %llu was not placed (%zu discs), not traced\n",
                             static_cast<unsigned long long>(i + 1), figures.n);
    }
    nlohmann::json s = nlohmann::json::parse(packing_summary(figures, run, files.dense));
    // How many particles a streamed run held at most (the finder's window).
    if (stream.evicted()) s["streaming"] = {{"peak_window", stream.peak_window()}};
    // contacts_s and the streamed part of write_s ran on the second thread,
    // during deposition_s; write_packing_folder adds the other files' time.
    if (target) s["target"] = target_json(chosen, packing, graph, zone_width, stream.evicted());
    s["timings"] = {{"deposition_s", deposition_s},
                    {"contacts_s", stream.contact_seconds()},
                    {"write_s", stream.write_seconds()}};
    write_packing_folder(folder, packing, graph, s.dump(), files);
    folder.keep();

    if (!args.quiet && options.method == Method::Rsa) {
        // Random sequential addition: no contacts to speak of; how it stopped.
        const auto& rsa = s["rsa"];
        std::string target = "no target";
        if (options.target_fraction > 0.0)
            target = std::string("target ") + args.target_fraction +
                     (rsa["target_reached"].get<bool>() ? " reached" : " not reached: a larger --max-failures gets closer");
        std::printf("%zu %s, packing fraction %.4f (rsa, %s), %llu attempts, stopped by %s after a run of %llu "
                    "rejections -> %s\n",
                    figures.n, noun, figures.packing_fraction, target.c_str(),
                    static_cast<unsigned long long>(deposition.stats().attempts),
                    rsa["stopped_by"].get<std::string>().c_str(),
                    static_cast<unsigned long long>(deposition.stats().last_rejections), args.out.c_str());
    } else if (!args.quiet && target) {
        const auto& t = s["target"];
        char reached[64] = "not measured (streamed)";
        if (!t["reached"].is_null()) std::snprintf(reached, sizeof reached, "%.4f", t["reached"].get<double>());
        std::printf("%zu %s, interior packing fraction %s (target %s: rolling angle %.4g, expected %.4f +- %.4f over "
                    "%zu structures) -> %s\n",
                    figures.n, noun, reached, args.target_eta.c_str(), t["rolling_angle"].get<double>(),
                    t["expected_mean"].get<double>(), t["expected_ci95"].get<double>(),
                    t["calibration_runs"].get<std::size_t>(), args.out.c_str());
    } else if (!args.quiet)
        std::printf("%zu %s, packing fraction %.4f, mean coordination %.3f (interior %.3f over %zu %s) -> %s\n",
                    figures.n, noun, figures.packing_fraction, s["mean_coordination"].get<double>(),
                    s["mean_coordination_interior"].get<double>(),
                    s["coordination_interior"]["count"].get<std::size_t>(), noun, args.out.c_str());
    return 0;
}

}  // namespace pourpack::cli
