// Micro-benchmarks of the hot paths: deposition (exact and stepped), one drop
// onto a settled pile (the fall search and its roll events, without the
// insertion), the closed-form roll event (a circle entry point), the
// stability rule, the contact build and the writers. Rates are reported as
// items (discs, drops, events) per second.
// Run: build/bench/pourpack_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <vector>

#include "deposition/exact_engine.hpp"
#include "geometry/circle_intersection.hpp"
#include "geometry/support.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/io.hpp"
#include "pourpack/random.hpp"
#include "streaming/reachable_floor.hpp"

using namespace pourpack;

namespace {

DepositionOptions open_box(std::int64_t n, RadiusDistribution radii) {
    DepositionOptions o;
    o.radii = radii;
    // Width 2000 R (SPEC of the performance targets), open top, a fixed count.
    o.box = {2000.0 * radii.rmax(), std::numeric_limits<double>::infinity()};
    o.count = static_cast<std::uint64_t>(n);
    return o;
}

void deposit(benchmark::State& state, RadiusDistribution radii, Method method) {
    DepositionOptions o = open_box(state.range(0), radii);
    o.method = method;
    for (auto _ : state) {
        Deposition d(o);
        d.compute();
        benchmark::DoNotOptimize(d.packing().x.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_DepositExactMono(benchmark::State& s) { deposit(s, RadiusDistribution::mono(7), Method::Exact); }
void BM_DepositExactUniform(benchmark::State& s) { deposit(s, RadiusDistribution::uniform(3, 7), Method::Exact); }
void BM_DepositStepMono(benchmark::State& s) { deposit(s, RadiusDistribution::mono(7), Method::Step); }

Packing made(std::int64_t n) {
    Deposition d(open_box(n, RadiusDistribution::uniform(3, 7)));
    d.compute();
    return d.packing();
}

// One drop (falls, rolls, contact sets, stability) onto a settled pile of
// range(0) discs, R = 7; drop() leaves the engine unchanged, so every
// iteration meets the same pile.
void BM_DropOnSettledPile(benchmark::State& state) {
    const DepositionOptions o = open_box(state.range(0), RadiusDistribution::mono(7));
    Deposition d(o);
    d.compute();
    const Packing& p = d.packing();
    detail::ExactEngine engine(o.box, 7.0, o);
    engine.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) engine.insert(p.x[i], p.y[i], p.r[i]);
    SplitMix64 g(42);
    std::vector<double> x0(4096);
    for (double& x : x0) x = 7.0 + (o.box.width - 14.0) * g.uniform();
    std::size_t k = 0;
    for (auto _ : state) {
        const detail::Placement at = engine.drop(7.0, x0[k++ & 4095], g);
        benchmark::DoNotOptimize(at.y);
    }
    state.SetItemsProcessed(state.iterations());
}

// The closed form of a roll event: where a disc rolling around a pivot enters
// another disc's contact circle.
void BM_RollEntryPoint(benchmark::State& state) {
    SplitMix64 g(7);
    std::vector<detail::Vec2> q(4096);
    for (auto& v : q) v = {28.0 * g.uniform() - 14.0, 28.0 * g.uniform()};
    std::size_t k = 0;
    for (auto _ : state) {
        detail::Vec2 at;
        const bool meets = detail::entry_point({0.0, 0.0}, 14.0, q[k++ & 4095], 14.0, 1, at);
        benchmark::DoNotOptimize(meets);
        benchmark::DoNotOptimize(at);
    }
    state.SetItemsProcessed(state.iterations());
}

// The stability rule on three contact normals (every pair tried).
void BM_StabilityRule(benchmark::State& state) {
    SplitMix64 g(9);
    std::vector<detail::Normal> n(3 * 4096);
    for (auto& v : n) v = {2.0 * g.uniform() - 1.0, 2.0 * g.uniform() - 1.0};
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(detail::is_supported(&n[3 * (k++ & 4095)], 3));
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_ContactBuild(benchmark::State& state) {
    const Packing p = made(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(ContactGraph::build(p, 3e-6).edges().data());
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_WriteFiles(benchmark::State& state) {
    const Packing p = made(state.range(0));
    const ContactGraph g = ContactGraph::build(p, 3e-6);
    const auto dir = std::filesystem::temp_directory_path() / "pourpack-bench";
    std::filesystem::create_directories(dir);
    for (auto _ : state) {
        io::write_particles_csv((dir / "particles.csv").string(), p);
        io::write_contacts_mtx((dir / "contacts.mtx").string(), g);
    }
    const auto bytes = std::filesystem::file_size(dir / "particles.csv") + std::filesystem::file_size(dir / "contacts.mtx");
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
    state.SetItemsProcessed(state.iterations() * state.range(0));
    std::filesystem::remove_all(dir);
}

}  // namespace

// The flood fill of a streaming pour (streaming/reachable_floor.hpp) over a
// window of 200k spheres of R = 1 on a 400 x 400 base, from a fresh floor
// (the whole band filled): its cost per particle of the window.
void BM_ReachableFloorSpheres(benchmark::State& state) {
    static const Packing pile = [] {
        DepositionOptions o;
        o.box.dimension = 3;
        o.box.width = o.box.depth = 400.0;
        o.box.height = std::numeric_limits<double>::infinity();
        o.radii = RadiusDistribution::mono(1.0);
        o.count = 400000;
        Deposition d(o);
        d.compute();
        return d.packing();
    }();
    const std::size_t first = 200000, n = pile.size() - first;
    for (auto _ : state) {
        detail::ReachableFloor floor(pile.box, 1.0, 0.7);
        benchmark::DoNotOptimize(
            floor.update(n, pile.x.data() + first, pile.y.data() + first, pile.z.data() + first, pile.r.data() + first));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

BENCHMARK(BM_DepositExactMono)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepositExactUniform)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepositStepMono)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DropOnSettledPile)->Arg(100000);
BENCHMARK(BM_RollEntryPoint);
BENCHMARK(BM_StabilityRule);
BENCHMARK(BM_ContactBuild)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteFiles)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReachableFloorSpheres)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
