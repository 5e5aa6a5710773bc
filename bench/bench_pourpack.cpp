// Micro-benchmarks of the hot paths: deposition (exact and stepped), the
// contact build and the writers. Rates are reported as items (discs) per
// second. Run: build/bench/pourpack_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/io.hpp"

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

BENCHMARK(BM_DepositExactMono)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepositExactUniform)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepositStepMono)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactBuild)->RangeMultiplier(10)->Range(10000, 1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteFiles)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
