#include "cmd_tap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/analysis_options.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing_writer.hpp"
#include "pourpack/tapping.hpp"

namespace pourpack::cli {

namespace {

// summary.json of a tapped packing: the source's parameters, the figures of
// the new packing, and a "tapping" record. No "attempts": the radii are the
// source's in a new order, so validate checks their range and distribution
// rather than recomputing the draws of a pour.
std::string tapped_summary(const Packing& packing, const ContactGraph& graph, const nlohmann::json& source,
                           const TapArgs& a, const TapOptions& o, const std::vector<TapRecord>& records, bool dense) {
    const nlohmann::json& par = source.at("parameters");
    PackingRun run;
    run.distribution = distribution_args_from_json(par.at("distribution"));
    run.options.radii = make_distribution(run.distribution);
    run.options.box = packing.box;
    run.options.seed = par.value("seed", std::uint64_t{1});
    run.options.max_failures = par.value("max_failures", std::uint64_t{1});
    run.options.count = par.value("count", std::uint64_t{0});
    run.options.neck = o.neck;
    run.options.rolling_angle = o.rolling_angle;
    run.eps = o.eps;
    run.zone = o.zone;
    nlohmann::json s = nlohmann::json::parse(packing_summary(packing, graph, run, dense));
    s["parameters"]["method"] = par.value("method", std::string("exact"));
    for (const char* key : {"attempts", "discards", "segments", "balances"}) s.erase(key);
    std::uint64_t locked = 0, raised = 0;
    for (const TapRecord& r : records) locked += r.locked, raised += r.raised;
    s["locked"] = locked;
    s["tapping"] = {
        {"source", a.dir},
        {"taps", o.amplitudes.size()},
        {"amplitude", a.amplitude},
        {"amplitude_first", o.amplitudes.front()},
        {"amplitude_last", o.amplitudes.back()},
        {"order", a.order},
        {"seed", o.seed},
        {"raised", raised},
        {"packing_fraction_interior_start", records.front().packing_fraction_interior},
        {"packing_fraction_interior_end", records.back().packing_fraction_interior},
        {"coordination_mean_start", records.front().coordination_mean},
        {"coordination_mean_end", records.back().coordination_mean},
    };
    // The Knight et al. law fitted to the compaction curve (5 points at least).
    std::vector<double> t, rho;
    for (const TapRecord& r : records) t.push_back(static_cast<double>(r.tap)), rho.push_back(r.packing_fraction_interior);
    const KnightFit fit = fit_knight(t, rho);
    s["tapping"]["knight_fit"] = fit.ok ? nlohmann::json{{"rho_f", fit.rho_f}, {"delta", fit.delta}, {"B", fit.B},
                                                         {"tau", fit.tau}, {"rms", fit.rms}}
                                        : nlohmann::json(nullptr);
    return s.dump();
}

// Whether `name` is a snapshot folder's name: "tap-" and 6 or more digits.
bool snapshot_name(const std::string& name) {
    if (name.size() < 10 || name.compare(0, 4, "tap-") != 0) return false;
    return std::all_of(name.begin() + 4, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Removes the snapshot folders of earlier runs from OUT, those not in
// `written`, so that OUT describes one run. Only folders named tap-NNNNNN.
void remove_stale_snapshots(const std::string& out, const std::set<std::string>& written) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (snapshot_name(name) && !written.count(name) && it->is_directory(ec) && !it->is_symlink(ec))
            stale.push_back(it->path());
    }
    for (const fs::path& dir : stale) {
        fs::remove_all(dir, ec);
        if (ec) throw InputError("--out: cannot remove the earlier snapshot '" + dir.string() + "': " + ec.message());
    }
}

}  // namespace

void add_tap_options(CLI::App& cmd, TapArgs& a) {
    cmd.add_option("dir", a.dir, "a packing folder of pourpack's (poured, or tapped before)")->required();
    cmd.add_option("--taps", a.taps, "number of taps (default: the length of an --amplitude list)");
    cmd.add_option("--amplitude", a.amplitude,
                   "tap amplitude in units of Rmax: A, A0:A1 (a linear ramp over the taps: annealing) or "
                   "A1,A2,... (one per tap)")
        ->required();
    cmd.add_option("--order", a.order, "re-settling order: height (of the start points, default) or placement");
    cmd.add_option("--seed", a.seed, "seed of the taps' random streams (default 1)");
    cmd.add_option("--every", a.every, "write a snapshot folder OUT/tap-NNNNNN every K taps (default: none)");
    cmd.add_option("--zone", a.zone, "boundary zone in Rmax of the per-tap statistics (default: the summary's)");
    cmd.add_option("--format", a.format, "the packing files, as generate's --format (default csv)");
    cmd.add_flag("--quiet", a.quiet, "print nothing on success, no progress");
    cmd.add_option("--out", a.out, "output folder")->required();
}

int run_tap(const TapArgs& a) {
    // Every input is checked before anything is created on disk.
    TapOptions o;
    o.amplitudes = amplitude_schedule(a.amplitude, a.taps);
    if (a.order == "height") o.order = TapOrder::Height;
    else if (a.order == "placement") o.order = TapOrder::Placement;
    else throw InputError("--order must be height or placement, got '" + a.order + "'");
    o.seed = a.seed;
    const std::vector<std::string> formats = format_list(a.format);
    const LoadedFolder loaded = load_folder(a.dir);
    if (!loaded.summary.present || loaded.foreign)
        throw InputError("tap: '" + a.dir + "' has no summary.json: tapping needs a packing folder of pourpack's");
    const nlohmann::json source = nlohmann::json::parse(loaded.summary.json);
    o.eps = loaded.eps;
    o.neck = loaded.neck;
    o.rolling_angle = loaded.summary.rolling_angle;  // a tap re-pours by the packing's own rule
    AnalyzeOptions zone;
    zone.zone = a.zone;
    o.zone = make_analysis_options(zone, loaded.summary.zone).zone;
    if (a.every > o.amplitudes.size())
        throw InputError("--every " + std::to_string(a.every) + " is more than the " +
                         std::to_string(o.amplitudes.size()) + " taps");
    check_tap_options(o);

    OutputFolder folder(a.out);
    Progress progress(!a.quiet, "taps");
    const std::size_t total = o.amplitudes.size();
    const Tapping* running = nullptr;  // its records so far name a snapshot's summary
    // One tapped folder: its packing files and summary (a snapshot, or OUT),
    // with the contact graph the tap's statistics were computed on.
    auto write_tapped = [&](OutputFolder& out, const Packing& p, const ContactGraph& g,
                            const std::vector<TapRecord>& records, const nlohmann::json* timings) {
        PackingFiles files;
        files.formats = formats;
        files.dense = dense_by_default(g);
        nlohmann::json s = nlohmann::json::parse(tapped_summary(p, g, source, a, o, records, files.dense));
        if (timings) s["timings"] = *timings;
        write_packing_folder(out, p, g, s.dump(), files);
        out.keep();
    };
    std::set<std::string> snapshots;  // the tap-NNNNNN folders of this run
    o.after_tap = [&](std::uint64_t tap, const Packing& p, const ContactGraph& g) {
        progress.bar(tap, total, "pourpack tap");
        if (a.every == 0 || tap % a.every != 0 || tap == total) return;
        char name[32];
        std::snprintf(name, sizeof name, "tap-%06llu", static_cast<unsigned long long>(tap));
        snapshots.insert(name);
        const std::string dir = (std::filesystem::path(a.out) / name).string();
        OutputFolder snap(dir, "--every");
        write_tapped(snap, p, g, running->records(), nullptr);
    };
    const auto t0 = std::chrono::steady_clock::now();
    Tapping tapping(o);
    running = &tapping;
    tapping.compute(loaded.packing);
    progress.done();
    const double tap_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    remove_stale_snapshots(a.out, snapshots);

    const Packing& packing = tapping.packing();
    write_taps_csv(folder.file("taps.csv"), tapping.records());
    const nlohmann::json timings = {{"tapping_s", tap_s}};
    write_tapped(folder, packing, tapping.graph(), tapping.records(), &timings);
    if (!a.quiet) {
        const TapRecord& first = tapping.records().front();
        const TapRecord& last = tapping.records().back();
        std::printf("%zu taps of %zu %s in %.3f s: interior packing fraction %.4f -> %.4f, mean coordination %.3f -> %.3f\n",
                    total, packing.size(), packing.dimension() == 3 ? "spheres" : "discs", tap_s,
                    first.packing_fraction_interior, last.packing_fraction_interior, first.coordination_mean,
                    last.coordination_mean);
    }
    return 0;
}

}  // namespace pourpack::cli
