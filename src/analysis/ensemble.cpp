#include "pourpack/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "pourpack/random.hpp"

namespace pourpack {

const std::vector<std::string>& ensemble_metric_names() {
    static const std::vector<std::string> names{"n",     "packing_fraction", "packing_fraction_interior",
                                                "f_mean", "f_min",           "f_max",
                                                "packing_fraction_union"};
    return names;
}

namespace {

std::vector<double> metric_values(const AnalysisResult& a) {
    return {static_cast<double>(a.n), a.packing_fraction, a.packing_fraction_interior, a.coordination.mean,
            static_cast<double>(a.coordination.min), static_cast<double>(a.coordination.max),
            a.packing_fraction_union};
}

// Smallest d (in units of Rmax) from which every bin stays within tolerance
// of the bulk: |value - bulk| <= max(abs_tol, 2 ci95 of the bin).
double boundary_width(const std::vector<PooledProfileBin>& bins, double rmax, double bulk_from,
                      Estimate PooledProfileBin::*field, double abs_tol) {
    double sum = 0.0;
    std::size_t k = 0;
    for (const auto& b : bins)
        if (b.d_lo >= bulk_from && (b.*field).count) {
            sum += (b.*field).mean;
            ++k;
        }
    if (k == 0) return -1.0;
    const double bulk = sum / static_cast<double>(k);
    double width = 0.0;
    for (const auto& b : bins) {
        const Estimate& e = b.*field;
        if (e.count && std::abs(e.mean - bulk) > std::max(abs_tol, 2.0 * e.ci95)) width = b.d_hi;
    }
    return width / rmax;
}

}  // namespace

Ensemble::Ensemble(EnsembleOptions options) : options_(std::move(options)) {
    options_.base.progress = nullptr;
    check_options(options_.base);
    options_.threads = std::max(1u, options_.threads);
}

std::vector<RunRecord> compute_runs(const EnsembleOptions& options, const std::vector<std::size_t>& indices) {
    const std::size_t m = indices.size();
    std::vector<RunRecord> runs(m, RunRecord{});
    std::atomic<std::size_t> next{0};
    std::size_t finished = 0;
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < m;) {
            try {
                const std::size_t k = indices[i];
                if (k >= options.runs)
                    throw std::invalid_argument("compute_runs: run " + std::to_string(k) + " of " +
                                                std::to_string(options.runs));
                DepositionOptions o = options.base;
                o.progress = nullptr;
                o.seed = derive_seed(options.base.seed, k);
                Deposition d(o);
                d.compute();
                const double eps = options.eps > 0.0 ? options.eps : 1e-6 * o.radii.rmin();
                const ContactGraph g = ContactGraph::build(d.packing(), eps, o.neck);
                PackingAnalysis analysis(options.analysis);
                analysis.compute(d.packing(), g);
                runs[i] = {k, o.seed, d.stats().attempts, analysis.result()};
                if (options.on_run) options.on_run(k, o.seed, d, g, analysis.result());
                std::lock_guard<std::mutex> lock(mutex);
                ++finished;
                if (options.progress) options.progress(finished, m);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!failure) failure = std::current_exception();
                next = m;
            }
        }
    };
    std::vector<std::thread> pool;
    const unsigned threads =
        static_cast<unsigned>(std::min<std::size_t>(std::max(1u, options.threads), std::max<std::size_t>(1, m)));
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    return runs;
}

EnsembleResult pool_runs(const std::vector<RunRecord>& runs, const EnsembleOptions& options) {
    // Pool in run order: independent of the thread schedule.
    EnsembleResult result;
    const auto& names = ensemble_metric_names();
    std::vector<std::vector<double>> values(names.size());
    result.runs = runs.size();
    result.dimension = options.base.box.dimension;
    result.periodic = options.base.box.periodic;
    result.rmax = options.base.radii.rmax();
    result.zone = options.analysis.zone;
    auto& histogram = result.coordination_histogram;
    auto& profiles = result.profiles;
    std::size_t bins = 0;
    for (const RunRecord& r : runs) {
        const std::vector<double> v = metric_values(r.analysis);
        for (std::size_t j = 0; j < v.size(); ++j) values[j].push_back(v[j]);
        for (const auto& [f, c] : r.analysis.coordination.histogram) histogram[f] += c;
        bins = std::max(bins, r.analysis.profiles.size());
    }
    for (std::size_t j = 0; j < names.size(); ++j) result.metrics[names[j]] = estimate(values[j]);

    profiles.assign(bins, PooledProfileBin{});
    for (std::size_t b = 0; b < bins; ++b) {
        std::vector<double> eta, f;
        for (const RunRecord& r : runs) {
            if (b >= r.analysis.profiles.size()) continue;
            const ProfileBin& pb = r.analysis.profiles[b];
            profiles[b].d_lo = pb.d_lo;
            profiles[b].d_hi = pb.d_hi;
            eta.push_back(pb.packing_fraction);
            if (pb.count) f.push_back(pb.mean_coordination);
        }
        profiles[b].packing_fraction = estimate(eta);
        profiles[b].mean_coordination = estimate(f);
    }
    const double rmax = result.rmax;
    const double bulk_from = 2.0 * options.analysis.zone * rmax;
    result.boundary_width_packing_fraction =
        boundary_width(profiles, rmax, bulk_from, &PooledProfileBin::packing_fraction, 0.01);
    result.boundary_width_coordination =
        boundary_width(profiles, rmax, bulk_from, &PooledProfileBin::mean_coordination, 0.05);
    return result;
}

void Ensemble::compute() {
    std::vector<std::size_t> all(options_.runs);
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    runs_ = compute_runs(options_, all);
    result_ = pool_runs(runs_, options_);
}

void Ensemble::adopt(std::vector<RunRecord> runs) {
    if (runs.size() != options_.runs)
        throw std::invalid_argument("Ensemble::adopt: " + std::to_string(runs.size()) + " runs, expected " +
                                    std::to_string(options_.runs));
    for (std::size_t k = 0; k < runs.size(); ++k)
        if (runs[k].run != k) throw std::invalid_argument("Ensemble::adopt: run " + std::to_string(k) + " missing");
    runs_ = std::move(runs);
    result_ = pool_runs(runs_, options_);
}

}  // namespace pourpack
