#include "pourpack/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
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

void Ensemble::compute() {
    const std::size_t m = options_.runs;
    runs_.assign(m, RunRecord{});
    std::atomic<std::size_t> next{0};
    std::size_t finished = 0;
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < m;) {
            try {
                DepositionOptions o = options_.base;
                o.seed = derive_seed(options_.base.seed, k);
                Deposition d(o);
                d.compute();
                const double eps = options_.eps > 0.0 ? options_.eps : 1e-6 * o.radii.rmin();
                const ContactGraph g = ContactGraph::build(d.packing(), eps, o.neck);
                PackingAnalysis analysis(options_.analysis);
                analysis.compute(d.packing(), g);
                runs_[k] = {k, o.seed, d.stats().attempts, analysis.result()};
                if (options_.on_run) options_.on_run(k, o.seed, d, g, analysis.result());
                std::lock_guard<std::mutex> lock(mutex);
                ++finished;
                if (options_.progress) options_.progress(finished, m);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!failure) failure = std::current_exception();
                next = m;
            }
        }
    };
    std::vector<std::thread> pool;
    const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(options_.threads, std::max<std::size_t>(1, m)));
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);

    // Pool in run order: independent of the thread schedule.
    const auto& names = ensemble_metric_names();
    std::vector<std::vector<double>> values(names.size());
    result_ = EnsembleResult{};
    result_.runs = m;
    result_.dimension = options_.base.box.dimension;
    result_.periodic = options_.base.box.periodic;
    result_.rmax = options_.base.radii.rmax();
    result_.zone = options_.analysis.zone;
    auto& histogram = result_.coordination_histogram;
    auto& profiles = result_.profiles;
    std::size_t bins = 0;
    for (const RunRecord& r : runs_) {
        const std::vector<double> v = metric_values(r.analysis);
        for (std::size_t j = 0; j < v.size(); ++j) values[j].push_back(v[j]);
        for (const auto& [f, c] : r.analysis.coordination.histogram) histogram[f] += c;
        bins = std::max(bins, r.analysis.profiles.size());
    }
    for (std::size_t j = 0; j < names.size(); ++j) result_.metrics[names[j]] = estimate(values[j]);

    profiles.assign(bins, PooledProfileBin{});
    for (std::size_t b = 0; b < bins; ++b) {
        std::vector<double> eta, f;
        for (const RunRecord& r : runs_) {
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
    const double rmax = result_.rmax;
    const double bulk_from = 2.0 * options_.analysis.zone * rmax;
    result_.boundary_width_packing_fraction =
        boundary_width(profiles, rmax, bulk_from, &PooledProfileBin::packing_fraction, 0.01);
    result_.boundary_width_coordination =
        boundary_width(profiles, rmax, bulk_from, &PooledProfileBin::mean_coordination, 0.05);
}

}  // namespace pourpack
