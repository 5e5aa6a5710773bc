#include "cmd_ensemble.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "analysis_json.hpp"
#include "commands.hpp"
#include "pourpack/ensemble_folders.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/packing_writer.hpp"

namespace pourpack::cli {

void add_ensemble_options(CLI::App& cmd, EnsembleArgs& a) {
    add_generate_options(cmd, a.generate);
    cmd.add_option("--runs", a.runs, "number of independent structures (default 20)");
    cmd.add_option("--threads", a.threads, "worker threads (default 1); results do not depend on it");
    cmd.add_flag("--keep", a.keep, "keep each run's packing folder (run-0001, ...)");
    cmd.add_option("--shard", a.shard,
                   "I/K: run only shard I of K (runs in K contiguous blocks) into a shard folder --out; rerun to "
                   "resume; `pourpack merge` joins the shards (docs/cluster.md)");
    cmd.add_flag("--mpi", a.mpi, "spread the runs over the ranks of an MPI job (mpirun -n K pourpack ensemble --mpi ...)");
    cmd.add_flag("--verbose", a.verbose, "with --shard or --mpi: one line per shard or rank on stderr");
}

nlohmann::json ensemble_parameters(const GenerateOptions& g, const EnsembleOptions& options) {
    nlohmann::json j = {{"width", options.base.box.width},
            {"height", options.base.box.has_lid() ? nlohmann::json(options.base.box.height) : nlohmann::json()},
            {"distribution", nlohmann::json::parse(distribution_json(g.radii))},
            {"distribution_description", options.base.radii.describe()},
            {"seed", options.base.seed},
            {"runs", options.runs},
            {"max_failures", options.base.max_failures},
            {"count", options.base.count},
            {"method", g.method},
            {"eps", options.eps},
            {"neck", options.base.neck},
            {"zone", options.analysis.zone}};
    if (options.base.rolling_angle > 0.0) j["rolling_angle"] = options.base.rolling_angle;  // only when set, as in summary.json
    if (!g.target_eta.empty()) j["target_eta"] = parse_option_number(g.target_eta, "--target-eta");
    return j;
}

void write_ensemble_files(OutputFolder& folder, const GenerateOptions& g, const Ensemble& e) {
    io::write_text_file(folder.file("runs.csv"), runs_csv(e));
    nlohmann::json j = ensemble_json(e);
    j["parameters"] = ensemble_parameters(g, e.options());
    io::write_text_file(folder.file("ensemble.json"), j.dump(2) + "\n");
}

void print_ensemble_line(const Ensemble& e, const std::string& out) {
    const auto& m = e.metrics();
    std::printf("%zu runs: n %.1f +- %.1f, packing fraction %.4f +- %.4f, interior f %.3f +- %.3f (95%% CI) -> %s\n",
                e.runs().size(), m.at("n").mean, m.at("n").ci95, m.at("packing_fraction").mean,
                m.at("packing_fraction").ci95, m.at("f_mean").mean, m.at("f_mean").ci95, out.c_str());
}

std::string ensemble_key(const GenerateOptions& g, std::size_t runs) {
    return nlohmann::json{{"generate", nlohmann::json::parse(generate_key_json(g))}, {"runs", runs}}.dump();
}

namespace {

std::string task_range(const std::vector<std::size_t>& tasks) {
    if (tasks.empty()) return "no tasks";
    return "tasks " + std::to_string(tasks.front() + 1) + ".." + std::to_string(tasks.back() + 1) + " (" +
           std::to_string(tasks.size()) + ")";
}

}  // namespace

std::size_t injected_failure() {
    const char* v = std::getenv("POURPACK_FAIL_TASK");
    return v && *v ? static_cast<std::size_t>(std::strtoull(v, nullptr, 10)) : 0;
}

StudyRunner::StudyRunner(const std::string& shard, bool mpi, bool verbose) : verbose_(verbose) {
    if (!shard.empty()) {
        if (mpi) throw InputError("--shard " + shard + ": give --shard or --mpi, not both");
        shard_ = parse_shard(shard);
        return;
    }
    if (mpi) job_.emplace();
}

bool StudyRunner::check(const std::function<void()>& f) {
    try {
        f();
        return true;
    } catch (const InputError&) {
        // Every rank checks the same options and fails alike: rank 0 says so.
        if (!job_ || job_->rank() == 0) throw;
        status_ = 2;
        return false;
    }
}

void StudyRunner::open(const std::string& out) {
    out_ = out;
    if (shard_) return;
    prepare([&] { folder_.emplace(out); });
}

void StudyRunner::prepare(const std::function<void()>& work) {
    std::exception_ptr failure;
    if (writer()) try {
            work();
        } catch (...) {
            failure = std::current_exception();
        }
    if (job_ && !job_->all(!failure)) {
        if (failure) std::rethrow_exception(failure);
        status_ = 2;  // rank 0 reports it
        return;
    }
    if (failure) std::rethrow_exception(failure);
}

std::optional<std::vector<RunRecord>> StudyRunner::run(const std::vector<EnsembleOptions>& points,
                                                       const std::string& study, const std::string& key) {
    if (status_ != 0) return std::nullopt;
    const std::size_t tasks = points.size() * points.front().runs;
    const std::size_t fail = injected_failure();
    auto done = [fail](std::size_t task, const RunRecord&) {
        if (task + 1 == fail) throw std::runtime_error("task " + std::to_string(fail) + " failed (POURPACK_FAIL_TASK)");
    };
    if (shard_) {
        ShardManifest m;
        m.study = study;
        m.key = key;
        m.shard = *shard_;
        m.tasks = tasks;
        ShardFolder folder(out_, m);
        const std::vector<std::size_t> todo = folder.missing();
        const std::size_t before = folder.done();
        summary_ = "shard " + shard_text(*shard_) + ": " + task_range(shard_tasks(tasks, *shard_)) + " of " +
                   std::to_string(tasks) + ", " + std::to_string(before) + " done before, " +
                   std::to_string(todo.size()) + " run now -> " + out_;
        if (verbose_) std::fprintf(stderr, "pourpack: %s\n", summary_.c_str());
        compute_tasks(points, todo, [&](std::size_t task, const RunRecord& r) {
            done(task, r);
            folder.record(task, r);
        });
        return std::nullopt;
    }
    if (!job_) {
        std::vector<std::size_t> all(tasks);
        for (std::size_t t = 0; t < tasks; ++t) all[t] = t;
        return compute_tasks(points, all, fail ? std::function<void(std::size_t, const RunRecord&)>(done) : nullptr);
    }
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    const std::string hostname = host;
    std::vector<RunRecord> records = distributed_runs(
        *job_, tasks,
        [&](const std::vector<std::size_t>& mine) {
            return compute_tasks(points, mine, fail ? std::function<void(std::size_t, const RunRecord&)>(done) : nullptr);
        },
        [&](const RankReport& r) {
            if (verbose_)
                std::fprintf(stderr, "pourpack: rank %d of %d on %s: %s in %.3f s\n", r.rank, r.ranks,
                             hostname.c_str(), task_range(r.tasks).c_str(), r.seconds);
        });
    if (job_->rank() != 0) return std::nullopt;
    summary_ = std::to_string(job_->size()) + " MPI ranks";
    return records;
}

int run_ensemble(const EnsembleArgs& a) {
    StudyRunner runner(a.shard, a.mpi, a.verbose);
    EnsembleOptions options;
    if (!runner.check([&] { options = make_ensemble_options(a.generate, a.runs, a.threads); })) return runner.status();
    runner.open(a.generate.out);
    if (a.keep) keep_run_folders(options, a.generate, a.generate.out);
    Progress progress(!a.generate.quiet && !a.mpi);
    options.progress = [&](std::size_t k, std::size_t n) { progress.bar(k, n, "pourpack ensemble"); };

    const std::optional<std::vector<RunRecord>> records =
        runner.run({options}, "ensemble", ensemble_key(a.generate, options.runs));
    progress.done();
    if (!records) {
        if (runner.sharded() && !a.generate.quiet) std::printf("%s\n", runner.summary().c_str());
        return runner.status();
    }
    Ensemble ensemble(options);
    ensemble.adopt(*records);
    write_ensemble_files(runner.folder(), a.generate, ensemble);
    runner.folder().keep();
    if (!a.generate.quiet) print_ensemble_line(ensemble, a.generate.out);
    return 0;
}

}  // namespace pourpack::cli
