// distributed_runs (cluster.hpp): MPI's part is MpiJob::gather; the rest is
// plain C++, the same with or without MPI in the build.
#include <chrono>
#include <exception>
#include <stdexcept>
#include <string>

#include "pourpack/cluster.hpp"
#include "pourpack/error.hpp"
#include "pourpack/shards.hpp"

namespace pourpack {

std::vector<RunRecord> distributed_runs(const MpiJob& job, std::size_t tasks,
                                        const std::function<std::vector<RunRecord>(const std::vector<std::size_t>&)>& compute,
                                        const std::function<void(const RankReport&)>& log) {
    RankReport report;
    report.rank = job.rank();
    report.ranks = job.size();
    report.tasks = shard_tasks(tasks, Shard{static_cast<std::size_t>(job.rank()) + 1, static_cast<std::size_t>(job.size())});
    // The payload: "ok\n" and one "TASK RECORD\n" line per task, or "error MESSAGE\n".
    std::string payload;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const std::vector<RunRecord> records = compute(report.tasks);
        if (records.size() != report.tasks.size()) throw std::logic_error("distributed_runs: compute lost records");
        payload = "ok\n";
        for (std::size_t i = 0; i < records.size(); ++i)
            payload += std::to_string(report.tasks[i]) + " " + run_record_line(records[i]) + "\n";
    } catch (const std::exception& e) {
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n') c = ' ';
        payload = "error " + what + "\n";
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (log) log(report);
    const std::vector<std::string> all = job.gather(payload);
    if (job.rank() != 0) return {};

    std::vector<RunRecord> out(tasks);
    std::vector<bool> seen(tasks, false);
    for (std::size_t r = 0; r < all.size(); ++r) {
        const std::string& p = all[r];
        const std::string who = "MPI rank " + std::to_string(r) + " of " + std::to_string(all.size());
        if (p.rfind("error ", 0) == 0) throw std::runtime_error(who + " failed: " + p.substr(6, p.size() - 7));
        if (p.rfind("ok\n", 0) != 0) throw std::runtime_error(who + " sent no records");
        std::size_t at = 3, line = 1;
        while (at < p.size()) {
            const std::size_t end = p.find('\n', at);
            const std::size_t space = p.find(' ', at);
            if (end == std::string::npos || space == std::string::npos || space > end)
                throw std::runtime_error(who + " sent a malformed record");
            const std::size_t task = std::stoull(p.substr(at, space - at));
            if (task >= tasks || seen[task]) throw std::runtime_error(who + " sent task " + std::to_string(task + 1) + " twice or out of range");
            try {
                out[task] = parse_run_record(std::string_view(p).substr(space + 1, end - space - 1), who, ++line);
            } catch (const InputError& e) {
                throw std::runtime_error(e.what());
            }
            seen[task] = true;
            at = end + 1;
        }
    }
    for (std::size_t t = 0; t < tasks; ++t)
        if (!seen[t]) throw std::runtime_error("MPI: no rank sent task " + std::to_string(t + 1) + " of " + std::to_string(tasks));
    return out;
}

}  // namespace pourpack
