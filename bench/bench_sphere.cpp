// Deposition rate of the exact sphere engine (issue 11, item 7): spheres of
// R = 1 poured into a 400 x 400 base with an open top, single thread. A plain
// main (no Google Benchmark):
//
//   pourpack_bench_sphere [--n 1e5,1e6] [--repeat 3] [--base 400] [--seed 1] [--periodic|--cylinder] [--uniform] [--hash]
//
// One line per case: n, the best and the first (cold) run's rate in spheres
// per second (wall clock), the best rate by CPU time, segments per sphere, balances rolled off, locked spheres, the
// packing fraction below the top surface and peak RSS per sphere. --periodic:
// periodic side boundaries (SPEC section 7) instead of walls; --cylinder: a
// vertical cylinder of the same base area (issue 16); --uniform: R
// uniform on [0.5, 1]; --hash: an FNV-1a hash of the packing after each case.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "deposition/sphere_engine.hpp"

using namespace pourpack;
using Clock = std::chrono::steady_clock;

namespace {
/// User + system CPU time of the process: on a loaded machine the wall-clock
/// rate understates the engine, the CPU-time rate much less.
double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return s(u.ru_utime) + s(u.ru_stime);
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<double> sizes{1e5, 1e6};
    int repeat = 3;
    double base = 400.0;
    std::uint64_t seed = 1;
    bool periodic = false;
    bool cylinder = false;  // a cylinder of radius base / sqrt(pi): the same base area
    bool uniform = false;  // R uniform on [0.5, 1] instead of R = 1
    bool hash = false;     // print an FNV-1a hash of the packing (byte identity checks)
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (a == "--n" && v) {
            sizes.clear();
            std::string s = v;
            std::size_t at = 0;
            while (at <= s.size()) {
                const std::size_t comma = std::min(s.find(',', at), s.size());
                sizes.push_back(std::atof(s.substr(at, comma - at).c_str()));
                at = comma + 1;
            }
            ++i;
        } else if (a == "--repeat" && v) {
            repeat = std::max(1, std::atoi(v));
            ++i;
        } else if (a == "--base" && v) {
            base = std::atof(v);
            ++i;
        } else if (a == "--periodic") {
            periodic = true;
        } else if (a == "--cylinder") {
            cylinder = true;
        } else if (a == "--uniform") {
            uniform = true;
        } else if (a == "--hash") {
            hash = true;
        } else if (a == "--seed" && v) {
            seed = std::strtoull(v, nullptr, 10);
            ++i;
        } else {
            std::fprintf(stderr, "usage: pourpack_bench_sphere [--n 1e5,1e6] [--repeat 3] [--base 400] [--seed 1] [--periodic|--cylinder] [--uniform] [--hash]\n");
            return 2;
        }
    }
    for (const double nd : sizes) {
        const auto n = static_cast<std::uint64_t>(nd);
        DepositionOptions o;
        o.box = Container{base, std::numeric_limits<double>::infinity(), base, 3};
        o.box.periodic = periodic;
        if (cylinder) {
            o.box.cylinder = true;
            o.box.cyl_radius = base / std::sqrt(std::numbers::pi);
            o.box.width = o.box.depth = 2.0 * o.box.cyl_radius;
        }
        o.radii = uniform ? RadiusDistribution::uniform(0.5, 1.0) : RadiusDistribution::mono(1.0);
        o.count = n;
        o.seed = seed;
        double best = 0.0, cold = 0.0, best_cpu = 0.0;
        detail::SpherePour p;
        for (int k = 0; k < repeat; ++k) {
            const auto t0 = Clock::now();
            const double c0 = cpu_seconds();
            p = detail::pour_spheres(o);
            const double s = std::chrono::duration<double>(Clock::now() - t0).count();
            best_cpu = std::max(best_cpu, static_cast<double>(n) / (cpu_seconds() - c0));
            const double rate = static_cast<double>(n) / s;
            if (k == 0) cold = rate;
            best = std::max(best, rate);
        }
        // Packing fraction below the lowest sphere top minus 4 R (a rough bulk figure).
        double top = 0.0;
        for (std::size_t i = 0; i < p.z.size(); ++i) top = std::max(top, p.z[i]);
        const double zcut = 0.8 * top;
        double vol = 0.0;
        for (std::size_t i = 0; i < p.z.size(); ++i)
            if (p.z[i] < zcut) vol += 4.0 / 3.0 * std::numbers::pi * p.r[i] * p.r[i] * p.r[i];
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        std::printf("sphere%s n=%llu base=%g rate_per_s=%.4g cold_rate_per_s=%.4g cpu_rate_per_s=%.4g segments_per_sphere=%.3f balances=%llu "
                    "locked=%llu eta_below_0.8top=%.4f peak_rss_per_sphere_B=%.1f\n",
                    periodic ? " periodic" : cylinder ? " cylinder" : "", static_cast<unsigned long long>(n), base, best, cold, best_cpu,
                    static_cast<double>(p.events) / static_cast<double>(n), static_cast<unsigned long long>(p.balances),
                    static_cast<unsigned long long>(p.locked), vol / (base * base * zcut),
                    1024.0 * static_cast<double>(u.ru_maxrss) / static_cast<double>(n));
        if (hash) {
            // FNV-1a over the %.17g-printed x, y, z, r (as test_sphere_engine's checksums).
            std::uint64_t h = 1469598103934665603ull;
            char line[128];
            for (std::size_t i = 0; i < p.x.size(); ++i) {
                const int len = std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", p.x[i], p.y[i], p.z[i], p.r[i]);
                for (int k = 0; k < len; ++k) h = (h ^ static_cast<unsigned char>(line[k])) * 1099511628211ull;
            }
            std::printf("hash n=%zu 0x%016llx\n", p.x.size(), static_cast<unsigned long long>(h));
        }
        std::fflush(stdout);
    }
    return 0;
}
