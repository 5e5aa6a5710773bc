#include "cmd_percolate.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <stdexcept>
#include <vector>

#include "cmd_ensemble.hpp"
#include "commands.hpp"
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
#include "pourpack/percolation_run.hpp"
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
    cmd.add_option("--threads", a.threads, "worker threads (default 1); results do not depend on it");
    cmd.add_flag("--mpi", a.mpi,
                 "spread the runs over the ranks of an MPI job (mpirun -n K pourpack percolate --mpi ...); the same "
                 "files as one process");
    cmd.add_flag("--verbose", a.verbose, "with --mpi: one line per rank on stderr");
}

namespace {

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
    // Every option first, so bad input leaves nothing behind; with --mpi
    // every rank checks them alike and rank 0 alone reports.
    StudyRunner runner("", a.mpi, a.verbose);
    PercolateSettings settings;
    std::optional<Input> loaded;
    unsigned threads = 1;
    if (!runner.check([&] {
            PercolateOptions texts;
            texts.mode = a.bond ? "bond" : "site";
            texts.runs = a.runs;
            texts.seed = a.seed;
            texts.direction = a.direction;
            texts.top_zone = a.top_zone;
            texts.conducting = a.conducting;
            texts.at = a.at;
            texts.points = a.points;
            settings = check_percolate_options(texts);
            threads = checked_threads(a.threads);
            loaded.emplace(load_input(a));
            settings.percolation.directions = resolve_directions(settings.directions, loaded->graph.dimension(), a.input);
            if (loaded->packing && loaded->packing->box.cylinder) {
                // A cylinder has one side wall, the curved one (node n+2); the
                // nodes of right, front and back touch nothing, so only the
                // vertical direction can span ("all" is that one).
                auto& dirs = settings.percolation.directions;
                const bool all = settings.directions.size() == 1 && settings.directions[0] == "all";
                for (const SpanDirection d : dirs)
                    if (d != SpanDirection::Vertical && !all)
                        throw InputError(std::string("--direction: '") + direction_name(d) + "' needs walls at both ends, and '" +
                                         a.input + "' is a cylinder (its one side wall is the curved one): only vertical");
                dirs.assign(1, SpanDirection::Vertical);
            }
            if (settings.top_zone > 0.0 && !loaded->packing)
                throw InputError("--top-zone: '" + a.top_zone + "' needs disc positions, and '" + a.input +
                                 "' has no particles.csv (give --particles FILE)");
            if (settings.conducting && !loaded->packing)
                throw InputError("--conducting: '" + a.conducting + "' needs the radii, and '" + a.input +
                                 "' has no particles.csv (give --particles FILE)");
        }))
        return runner.status();
    const Input& in = *loaded;
    const double zone = settings.top_zone;
    const int dim = in.graph.dimension();
    const PercolationOptions& options = settings.percolation;
    const std::string out_dir = a.out.empty() ? in.folder.string() : a.out;
    runner.open(out_dir);
    if (runner.status() != 0) return runner.status();

    // The runs of this process: all of them, or this rank's block.
    PercolationJob job;
    job.threads = threads;
    const MpiJob* mpi = runner.job();
    if (mpi) {
        const std::vector<std::size_t> mine =
            shard_tasks(options.runs, Shard{static_cast<std::size_t>(mpi->rank()) + 1, static_cast<std::size_t>(mpi->size())});
        job.first = mine.empty() ? 0 : mine.front();
        job.last = mine.empty() ? 0 : mine.back() + 1;
        job.all_gather = [mpi](const std::string& bytes) { return mpi->all_gather(bytes); };
    }
    const std::size_t mine_total = std::min(job.last, options.runs) - std::min(job.first, options.runs);
    Progress progress(!a.json && !a.mpi);
    std::size_t swept = 0;
    const std::size_t fail = injected_failure();
    job.on_run = [&](std::size_t run) {
        if (run + 1 == fail) throw std::runtime_error("run " + std::to_string(fail) + " failed (POURPACK_FAIL_TASK)");
        progress.bar(swept++, mine_total, "pourpack percolate");
    };

    const auto t0 = std::chrono::steady_clock::now();
    std::optional<PercolationRun> computed;
    try {
        computed.emplace(run_percolation(in.graph, in.packing ? &*in.packing : nullptr, in.rmax, settings, job));
    } catch (const InputError&) {
        // Bad input, and a failed process, fail every rank alike
        // (newman_ziff.hpp): rank 0 says so.
        if (!runner.writer()) return 2;
        throw;
    } catch (const std::runtime_error&) {
        if (!runner.writer()) return 1;
        throw;
    }
    const PercolationRun& run = *computed;
    const double compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.done();
    if (mpi && a.verbose) {
        char host[256] = "?";
        gethostname(host, sizeof host - 1);
        const std::string runs = mine_total == 0 ? "no runs"
                                                 : "runs " + std::to_string(job.first + 1) + ".." +
                                                       std::to_string(std::min(job.last, options.runs)) + " (" +
                                                       std::to_string(mine_total) + ")";
        std::fprintf(stderr, "pourpack: rank %d of %d on %s: %s in %.3f s\n", mpi->rank(), mpi->size(), host,
                     runs.c_str(), compute_s);
    }
    if (!runner.writer()) return 0;
    const Percolation& perc = run.percolation;
    const std::optional<Conduction>& cond = run.conduction;
    const std::optional<RadiusCondition>& condition = run.condition;
    const std::size_t zone_discs = run.zone_discs;

    // percolation.json: the library's figures, and what the command knows.
    nlohmann::json j = nlohmann::json::parse(percolation_json(run));
    j["version"] = version;
    j["input"] = a.input;
    j["input_kind"] = in.kind;
    const bool plain_2d = dim == 2 && !run.periodic;
    const ClusterSizeDistribution& ns = perc.cluster_sizes();
    const FractalDimension& fd = perc.fractal();
    j["timings"] = {{"compute_s", compute_s}};
    j["files"] = {"percolation.csv", "percolation.json"};

    OutputFolder& folder = runner.folder();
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
        std::printf("%dD%s; spanning %s\n", dim, run.periodic ? ", periodic sides" : "", how.c_str());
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
