// `pourpack paper`: the paper's table reproduced. Twenty structures of each of
// its three cases in a 512 x 512 box, our mean and 95 % interval beside the
// paper's value, written as a Markdown report into the --out folder (or to
// --report FILE; scripts/make-paper-doc uses that for docs/paper-reproduction.md).
// Every output path is checked before the first structure is poured.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "analysis_json.hpp"
#include "cmd_ensemble.hpp"
#include "commands.hpp"
#include "output_folder.hpp"
#include "text_format.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/version.hpp"

namespace pourpack::cli {

namespace {

struct PaperCase {
    const char* key;
    const char* title;
    const char* option;  // the generate option that gives it
    RadiusDistribution radii;
    // The paper's figures; NaN where the paper gives none.
    double n, eta, fbar;
    int fmin, fmax;
};

std::string paper_value(double v, const char* f) { return std::isnan(v) ? "—" : format(f, v); }

std::string ours(const Estimate& e, const char* f) {
    return format(f, e.mean) + " ± " + format(f, e.ci95);
}

/// A file that will be written (through a temporary in its folder, then
/// renamed): an existing folder of that name would make the rename fail.
void check_output_file(const std::filesystem::path& file, const char* option) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw InputError(std::string(option) + ": cannot write '" + file.string() + "': it is a folder");
}

/// The folder of the report, created (with its parents) and checked like
/// --out, with the errors naming --report.
std::unique_ptr<OutputFolder> report_folder(const std::filesystem::path& report, const std::filesystem::path& dir) {
    try {
        return std::make_unique<OutputFolder>(dir.string());
    } catch (const InputError& e) {
        std::string why = e.what();
        const std::string prefix = "--out: ";
        if (why.compare(0, prefix.size(), prefix) == 0) why.erase(0, prefix.size());
        throw InputError("--report: cannot write '" + report.string() + "': " + why);
    }
}

}  // namespace

void add_paper_options(CLI::App& cmd, PaperArgs& a) {
    cmd.add_option("--runs", a.runs, "structures per case (default 20, as in the paper)");
    cmd.add_option("--threads", a.threads, "worker threads (default 2)");
    cmd.add_option("--seed", a.seed, "master seed (default 1)");
    cmd.add_option("--out", a.out,
                   "folder for the report and each case's runs.csv and ensemble.json (default paper)");
    cmd.add_option("--report", a.report, "the Markdown report elsewhere (default OUT/paper-reproduction.md)");
    cmd.add_option("--doc", a.report, "the old name of --report")->group("");
    cmd.add_flag("--quiet", a.quiet, "no progress");
    cmd.add_flag("--mpi", a.mpi,
                 "spread each case's runs over the ranks of an MPI job (mpirun -n K pourpack paper --mpi ...); the "
                 "same files as one process");
    cmd.add_flag("--verbose", a.verbose, "with --mpi: one line per rank and case on stderr");
}

int run_paper(const PaperArgs& a) {
    // With --mpi every rank checks the options alike (rank 0 reports) and
    // the runs of each case are spread over the ranks; rank 0 writes.
    StudyRunner runner("", a.mpi, a.verbose);
    unsigned threads = 1;
    std::uint64_t seed = 1;
    if (!runner.check([&] {
            if (a.runs < 2) throw InputError("--runs must be >= 2, got " + std::to_string(a.runs));
            threads = checked_threads(a.threads);
            seed = parse_unsigned(a.seed, "--seed");
        }))
        return runner.status();
    const double nan = std::nan("");
    const std::vector<PaperCase> cases{
        {"mono", "monodisperse R = 7", "--radius 7", RadiusDistribution::mono(7), 1358, 0.798, 3.96, 2, 6},
        {"poly", "polydisperse R uniform on 3…7", "--radius 3:7", RadiusDistribution::uniform(3, 7), 2908, 0.805, nan,
         -1, -1},
        {"bidisperse", "bidisperse R2/R1 = 2, 70 % small by number", "--mixture 3.5:0.7,7:0.3",
         RadiusDistribution::mixture({3.5, 7.0}, {0.7, 0.3}), nan, nan, 3.96, 2, 8},
    };
    // Every output path, checked (and its folders created) before any work:
    // a bad one is one line naming it, and nothing is left behind.
    namespace fs = std::filesystem;
    std::optional<OutputFolder> top;
    std::vector<std::unique_ptr<OutputFolder>> case_folders;
    const fs::path report = a.report.empty() ? fs::path(a.out) / "paper-reproduction.md" : fs::path(a.report);
    std::unique_ptr<OutputFolder> report_home;
    bool beside = false;
    runner.prepare([&] {
        top.emplace(a.out);
        for (const PaperCase& c : cases) {
            const fs::path dir = fs::path(a.out) / c.key;
            case_folders.push_back(std::make_unique<OutputFolder>(dir.string()));
            // (Asked of the folder just before each is written: ensemble.json,
            // the completion mark, last.)
            check_output_file(dir / "runs.csv", "--out");
            check_output_file(dir / "ensemble.json", "--out");
        }
        if (report.filename().empty() || report.filename() == "." || report.filename() == "..")
            throw InputError("--report: '" + report.string() + "' is not a file name");
        check_output_file(report, "--report");
        const fs::path report_dir = report.has_parent_path() ? report.parent_path() : fs::path(".");
        report_home = report_folder(report, report_dir);
        {
            // An existing read-only report: the rename would replace it anyway,
            // but a user who protected it does not expect that.
            std::error_code ec;
            if (fs::exists(report, ec) && access(report.c_str(), W_OK) != 0)
                throw InputError("--report: cannot write '" + report.string() + "': " + std::strerror(errno));
        }
        // Where the runs are, as the report should say it: next to the report, or
        // in the --out folder (a temporary one when scripts/make-paper-doc runs).
        std::error_code same_ec;
        beside = fs::equivalent(report_dir, fs::path(a.out), same_ec);
    });
    if (runner.status() != 0) return runner.status();

    std::vector<Ensemble> results;
    Progress progress(!a.quiet && !a.mpi);
    for (std::size_t ci = 0; ci < cases.size(); ++ci) {
        const PaperCase& c = cases[ci];
        EnsembleOptions o;
        o.base.box = {512, 512};
        o.base.radii = c.radii;
        o.base.seed = seed;
        o.runs = static_cast<std::size_t>(a.runs);
        o.threads = threads;
        const std::string label = std::string("pourpack paper: ") + c.key;
        o.progress = [&](std::size_t k, std::size_t n) { progress.bar(k, n, label.c_str()); };
        Ensemble e(o);
        if (a.mpi) {
            const std::optional<std::vector<RunRecord>> records = runner.run({o}, "paper", c.key);
            if (!records) continue;  // not rank 0
            e.adopt(*records);
        } else {
            e.compute();
        }
        progress.done();
        OutputFolder& folder = *case_folders[ci];
        io::write_text_file(folder.file("runs.csv"), runs_csv(e));
        io::write_text_file(folder.file("ensemble.json"), ensemble_json(e).dump(2) + "\n");
        results.push_back(std::move(e));
    }
    if (!runner.writer()) return 0;

    std::string md = "# The paper's results, reproduced\n\n";
    md += format("Generated by `pourpack paper --runs %lld --seed %s` (pourpack %s): %lld structures of each case in a "
              "512 × 512 box, seeds derived from the master seed and the run index; defaults otherwise (exact "
              "method, discard rule with K = 1000, contact gap ε = 1e-6·Rmin, boundary zone 4·Rmax). Our values are "
              "the mean ± the 95 %% confidence half-width of the mean (Student t); the coordination range is the "
              "smallest and largest f seen in the interior over all runs.\n\n",
              static_cast<long long>(a.runs), a.seed.c_str(), version, static_cast<long long>(a.runs));
    md += "| case | quantity | paper | pourpack |\n| --- | --- | --- | --- |\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const PaperCase& c = cases[k];
        const auto& m = results[k].metrics();
        const auto& h = results[k].coordination_histogram();
        const std::string range = h.empty() ? "—" : format("%u…%u", h.begin()->first, h.rbegin()->first);
        const std::string title = format("%s (`%s`)", c.title, c.option);
        md += "| " + title + " | discs n | " + paper_value(c.n, "%.0f") + " | " + ours(m.at("n"), "%.1f") + " |\n";
        md += "| | packing fraction η | " + paper_value(c.eta, "%.3f") + " | " + ours(m.at("packing_fraction"), "%.4f") +
              " |\n";
        md += "| | η in the interior window | — | " + ours(m.at("packing_fraction_interior"), "%.4f") + " |\n";
        md += "| | interior mean coordination f̄ | " + paper_value(c.fbar, "%.2f") + " | " + ours(m.at("f_mean"), "%.3f") +
              " |\n";
        md += "| | interior f range | " + (c.fmin < 0 ? std::string("—") : format("%d…%d", c.fmin, c.fmax)) + " | " + range +
              " |\n";
    }
    const auto& mono = results[0].metrics();
    const auto& poly = results[1].metrics();
    const auto& bi = results[2].metrics();
    md += "\n## The differences, and their likely causes\n\n";
    md += format("- **Monodisperse count and packing fraction.** We find n = %.1f ± %.1f and η = %.4f ± %.4f against the "
              "paper's 1358 and 0.798: %s. The scatter between structures (σ_n = %.1f) comes from how the first rows "
              "order themselves on the flat floor; the paper quotes its own confidence interval as ±0.01 on η.\n",
              mono.at("n").mean, mono.at("n").ci95, mono.at("packing_fraction").mean,
              mono.at("packing_fraction").ci95,
              std::abs(mono.at("packing_fraction").mean - 0.798) <= 0.01 ? "the same within the paper's ±0.01"
                                                                        : "outside the paper's ±0.01",
              mono.at("n").std);
    md += format("- **Monodisperse coordination.** Every disc brings exactly two supports, so the bulk mean is 4 plus "
              "whatever tangencies coincide: equal discs form crystalline patches where a third neighbour sits at "
              "exactly 2R, which the exact geometry counts (within ε). We get f̄ = %.3f ± %.3f; the paper's 3.96 "
              "(below 4, which two supports per disc forbid in the bulk) points to contacts its stepped geometry "
              "missed by more than its ε, or to a boundary zone that still held discs of the top surface. The "
              "paper's f = 2 minimum in the interior would be a disc with nothing resting on it.\n",
              mono.at("f_mean").mean, mono.at("f_mean").ci95);
    md += format("- **Polydisperse count.** The paper's 2908 discs cannot hold with R uniform on 3…7: their area would "
              "be 2908·π·E[R²] = %.0f, i.e. η = %.2f of the box. We find n = %.1f ± %.1f with η = %.4f ± %.4f, "
              "close to the paper's η = 0.805. Our bidisperse case gives n = %.1f ± %.1f and η = %.4f ± %.4f, "
              "close to both of the paper's figures: the paper's Fig. 3b may well show such a mixture.\n",
              2908 * std::numbers::pi * RadiusDistribution::uniform(3, 7).mean_square(),
              2908 * std::numbers::pi * RadiusDistribution::uniform(3, 7).mean_square() / (512.0 * 512.0),
              poly.at("n").mean, poly.at("n").ci95, poly.at("packing_fraction").mean,
              poly.at("packing_fraction").ci95, bi.at("n").mean, bi.at("n").ci95, bi.at("packing_fraction").mean,
              bi.at("packing_fraction").ci95);
    md += format("- **Bidisperse coordination.** We get f̄ = %.3f ± %.3f against the paper's 3.96, and the range "
              "widens as the paper says (large discs carry many small ones).\n",
              bi.at("f_mean").mean, bi.at("f_mean").ci95);
    md += format("- **Stop rule.** We discard a disc whose resting position pokes above the lid and stop after 1000 "
              "consecutive discards; the paper stops when no disc \"can still be placed\". Both fill the box to the "
              "lid up to the roughness of the last row; our monodisperse count differs from the paper's by %.1f %%.\n",
              100.0 * std::abs(mono.at("n").mean - 1358.0) / 1358.0);
    md += "\n## The boundary effect, measured\n\n";
    md += "The paper (after its ref. [7]) excludes a zone of 4·Rmax next to the walls. The pooled profiles of "
          "packing fraction and mean coordination against the distance from the nearest wall or floor (bins of "
          "0.5·Rmax) reach their bulk value (within 0.01 in η and 0.05 in f̄, or twice the bin's 95 % interval) at:\n\n";
    md += "| case | η settles at | f̄ settles at |\n| --- | --- | --- |\n";
    for (std::size_t k = 0; k < cases.size(); ++k)
        md += format("| %s | %.1f Rmax | %.1f Rmax |\n", cases[k].key, results[k].boundary_width_packing_fraction(),
                  results[k].boundary_width_coordination());
    // Which profiles settle within the paper's 4 Rmax: said from the numbers.
    std::string within, beyond;
    for (std::size_t k = 0; k < cases.size(); ++k)
        for (auto [what, w] : {std::pair{"η", results[k].boundary_width_packing_fraction()},
                               std::pair{"f̄", results[k].boundary_width_coordination()}}) {
            std::string& list = (w >= 0 && w <= 4.0) ? within : beyond;
            list += (list.empty() ? "" : ", ") + std::string(cases[k].key) + " " + what;
        }
    md += "\nWithin the paper's 4·Rmax: " + (within.empty() ? std::string("none") : within) +
          ". Beyond it: " + (beyond.empty() ? std::string("none") : beyond) + ".";
    if (results[0].boundary_width_coordination() > 4.0)
        md += " In equal discs the flat floor and walls template hexagonal order, and ordered regions carry exact "
              "third and fourth tangencies, so the monodisperse f̄ stays above its bulk value (about 4.0) for many "
              "diameters: the paper's 4·Rmax zone is enough for disordered packings, not for the coordination of "
              "monodisperse ones.";
    md += "\n";
    if (beside)
        md += "\nThe runs behind these numbers are next to this report, in `mono/`, `poly/` and `bidisperse/` "
              "(`runs.csv`, `ensemble.json`).\n";
    else
        md += "\nThe runs behind these numbers are written by `pourpack paper --out DIR` into `DIR/<case>/` "
              "(`runs.csv`, `ensemble.json`; the cases are `mono`, `poly` and `bidisperse`).\n";
    io::write_text_file(report.string(), md);
    top->keep();
    for (auto& f : case_folders) f->keep();
    report_home->keep();
    if (!a.quiet) std::printf("%s", md.c_str());
    return 0;
}

}  // namespace pourpack::cli
