// Scale benchmark of the whole pipeline (the performance issue's targets):
// deposition, contact graph and the two text files for N up to 10^7 discs
// (and, for comparison, the same data as .npy), plus the exact/step speed
// ratio and the ensemble's thread scaling. A plain
// main, no Google Benchmark; scripts/bench runs it and writes
// docs/performance.md.
//
//   pourpack_bench_scale [--n 1e4,1e5,1e6,1e7] [--dist mono,uniform] [--repeat 3] [--tmp DIR] [--keep]
//   pourpack_bench_scale --ratio [--repeat 5]
//   pourpack_bench_scale --ensemble [--runs 200] [--repeat 3]
//
// A scale case prints one line of key=value fields:
//   scale n=.. dist=.. deposition_per_s=.. (best of --repeat runs)
//         cold_deposition_per_s=.. (the first run) contacts_per_s=..
//         write_MB_per_s=.. rss_per_disc_B=.. (then the raw seconds, the best
//         run's user and system CPU time, bytes and RSS readings)
// Peak RSS is getrusage's ru_maxrss, a high-water mark of the whole process,
// so each case must run in a process of its own: given several cases, the
// driver re-executes itself once per case and waits for each in turn.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"

namespace fs = std::filesystem;
using namespace pourpack;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

long peak_rss_kib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;  // KiB on Linux
}

struct CpuTimes {
    double user = 0.0;
    double system = 0.0;
};

/// User and system CPU time of the whole process (all threads).
CpuTimes cpu_times() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return {s(u.ru_utime), s(u.ru_stime)};
}

double cpu_seconds() {
    const CpuTimes t = cpu_times();
    return t.user + t.system;
}

[[noreturn]] void usage(const std::string& why) {
    std::fprintf(stderr,
                 "pourpack_bench_scale: %s\n"
                 "usage: pourpack_bench_scale [--n 1e4,1e5,1e6,1e7] [--dist mono,uniform] [--repeat 3] [--tmp DIR] [--keep]\n"
                 "       pourpack_bench_scale --ratio [--repeat 5]\n"
                 "       pourpack_bench_scale --ensemble [--runs 200] [--repeat 3]\n",
                 why.c_str());
    std::exit(2);
}

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = list.find(',', start);
        out.push_back(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

/// "1e6", "1000000": a positive whole number of discs.
std::uint64_t parse_count(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v >= 1.0) || v > 2147483647.0 || v != std::floor(v))
        usage("bad disc count '" + text + "'");
    return static_cast<std::uint64_t>(v);
}

RadiusDistribution distribution(const std::string& name) {
    if (name == "mono") return RadiusDistribution::mono(7.0);
    if (name == "uniform") return RadiusDistribution::uniform(3.0, 7.0);
    usage("unknown distribution '" + name + "' (mono = R 7, uniform = R uniform on [3, 7])");
}

// ---------------------------------------------------------------- scale case

int run_case(std::uint64_t n, const std::string& dist, const fs::path& tmp_root, bool keep, int repeat) {
    const RadiusDistribution radii = distribution(dist);
    DepositionOptions o;
    o.radii = radii;
    // Width 2000 Rmax and an open top: the pile grows to about N / 2000 /
    // 0.8 layers, wide enough that side walls hardly matter.
    o.box = Container{2000.0 * radii.rmax(), std::numeric_limits<double>::infinity()};
    o.count = n;

    // The deposition `repeat` times, each in memory freed by the one before:
    // the first ("cold") run also pays for the kernel zeroing fresh pages,
    // which on a virtual machine costs about as much per byte as the
    // deposition itself; the best run is the deposition's own speed. User and
    // system CPU time of the best run tell the two apart. The last run's
    // packing goes on to the contacts and the files.
    double cold_s = 0.0, deposition_s = 1e300;
    CpuTimes best_cpu;
    std::optional<Deposition> d;
    for (int k = 0; k < repeat; ++k) {
        d.reset();
        const CpuTimes c0 = cpu_times();
        const auto t0 = Clock::now();
        d.emplace(o);
        d->compute();
        const double s = seconds_since(t0);
        const CpuTimes c1 = cpu_times();
        if (k == 0) cold_s = s;
        if (s < deposition_s) {
            deposition_s = s;
            best_cpu = {c1.user - c0.user, c1.system - c0.system};
        }
    }
    const long rss_deposition = peak_rss_kib();
    const Packing& p = d->packing();

    auto t0 = Clock::now();
    t0 = Clock::now();
    const ContactGraph g = ContactGraph::build(p, 1e-6 * radii.rmin());
    const double contacts_s = seconds_since(t0);
    const long rss_contacts = peak_rss_kib();

    // A fresh folder of our own beside the others (mkdtemp: no clash with a
    // concurrent run).
    std::string pattern = (tmp_root / "pourpack-bench-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
        std::fprintf(stderr, "pourpack_bench_scale: cannot create a folder in %s: %s\n", tmp_root.c_str(),
                     std::strerror(errno));
        return 1;
    }
    const fs::path dir = pattern;
    t0 = Clock::now();
    io::write_particles_csv((dir / "particles.csv").string(), p);
    io::write_contacts_mtx((dir / "contacts.mtx").string(), g);
    const double write_s = seconds_since(t0);
    const long rss_write = peak_rss_kib();
    const auto bytes = fs::file_size(dir / "particles.csv") + fs::file_size(dir / "contacts.mtx");
    // For comparison only (not part of write_MB_per_s): the same data as .npy.
    t0 = Clock::now();
    io::write_particles_npy((dir / "particles.npy").string(), p);
    io::write_contacts_npy((dir / "contacts.npy").string(), g);
    const double npy_s = seconds_since(t0);
    const auto npy_bytes = fs::file_size(dir / "particles.npy") + fs::file_size(dir / "contacts.npy");
    if (keep) {
        std::fprintf(stderr, "pourpack_bench_scale: files kept in %s\n", dir.c_str());
    } else {
        fs::remove_all(dir);
    }

    const double nd = static_cast<double>(n);
    std::printf(
        "scale n=%llu dist=%s deposition_per_s=%.4g cold_deposition_per_s=%.4g contacts_per_s=%.4g"
        " write_MB_per_s=%.4g rss_per_disc_B=%.1f deposition_s=%.4f cold_deposition_s=%.4f"
        " deposition_user_s=%.4f deposition_system_s=%.4f repeat=%d contacts_s=%.4f write_s=%.4f bytes=%llu"
        " edges=%zu rss_kib=%ld rss_after_deposition_kib=%ld rss_after_contacts_kib=%ld npy_write_MB_per_s=%.4g"
        " npy_write_s=%.4f npy_bytes=%llu\n",
        static_cast<unsigned long long>(n), dist.c_str(), nd / deposition_s, nd / cold_s, nd / contacts_s,
        static_cast<double>(bytes) / 1e6 / write_s, static_cast<double>(rss_write) * 1024.0 / nd, deposition_s,
        cold_s, best_cpu.user, best_cpu.system, repeat, contacts_s, write_s, static_cast<unsigned long long>(bytes), g.edges().size(), rss_write, rss_deposition,
        rss_contacts, static_cast<double>(npy_bytes) / 1e6 / npy_s, npy_s,
        static_cast<unsigned long long>(npy_bytes));
    return 0;
}

/// Several cases: this very program once per case, one after the other.
int spawn_cases(const std::vector<std::uint64_t>& counts, const std::vector<std::string>& dists,
                const fs::path& tmp_root, bool keep, int repeat) {
    int status_all = 0;
    for (const std::uint64_t n : counts)
        for (const std::string& dist : dists) {
            std::fflush(stdout);
            std::vector<std::string> args = {"pourpack_bench_scale", "--n", std::to_string(n), "--dist", dist,
                                             "--tmp", tmp_root.string(), "--repeat", std::to_string(repeat)};
            if (keep) args.emplace_back("--keep");
            std::vector<char*> argv;
            for (auto& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            const pid_t pid = ::fork();
            if (pid < 0) {
                std::perror("pourpack_bench_scale: fork");
                return 1;
            }
            if (pid == 0) {
                ::execv("/proc/self/exe", argv.data());
                std::perror("pourpack_bench_scale: exec");
                std::_Exit(127);
            }
            int status = 0;
            if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
                std::fprintf(stderr, "pourpack_bench_scale: case n=%llu dist=%s failed\n",
                             static_cast<unsigned long long>(n), dist.c_str());
                status_all = 1;
            }
        }
    return status_all;
}

// ---------------------------------------------------------------- exact vs step

/// The paper's box, 512 x 512 with R = 7 (filled until 1000 consecutive
/// discards), with each method: best of `repeat` wall times.
int run_ratio(int repeat) {
    double best[2] = {1e300, 1e300};
    std::size_t discs[2] = {0, 0};
    const Method methods[2] = {Method::Exact, Method::Step};
    for (int m = 0; m < 2; ++m) {
        DepositionOptions o;
        o.box = Container{512.0, 512.0};
        o.radii = RadiusDistribution::mono(7.0);
        o.method = methods[m];  // Step: dy 0 -> 0.01 Rmin
        for (int k = 0; k < repeat; ++k) {
            const auto t0 = Clock::now();
            Deposition d(o);
            d.compute();
            best[m] = std::min(best[m], seconds_since(t0));
            discs[m] = d.packing().size();
        }
    }
    std::printf("ratio exact_s=%.6f step_s=%.6f step_over_exact=%.1f exact_n=%zu step_n=%zu repeat=%d\n", best[0],
                best[1], best[1] / best[0], discs[0], discs[1], repeat);
    return 0;
}

// ---------------------------------------------------------------- ensemble

/// `runs` packings of 512 x 512, R = 7 (deposition, contacts and analysis of
/// each), on 1 and on 2 threads: best of `repeat` wall times.
int run_ensemble(std::size_t runs, int repeat) {
    double best[2] = {1e300, 1e300};
    double cpu[2] = {0.0, 0.0};  // CPU seconds of the best run: cpu / wall = threads actually busy
    for (int k = 0; k < repeat; ++k)
        for (unsigned threads = 1; threads <= 2; ++threads) {
            EnsembleOptions o;
            o.base.box = Container{512.0, 512.0};
            o.base.radii = RadiusDistribution::mono(7.0);
            o.runs = runs;
            o.threads = threads;
            const double c0 = cpu_seconds();
            const auto t0 = Clock::now();
            Ensemble e(o);
            e.compute();
            const double wall = seconds_since(t0);
            if (wall < best[threads - 1]) {
                best[threads - 1] = wall;
                cpu[threads - 1] = cpu_seconds() - c0;
            }
        }
    std::printf("ensemble runs=%zu t1_s=%.4f t2_s=%.4f speedup=%.2f t1_cpu_s=%.4f t2_cpu_s=%.4f hardware_threads=%u"
                " repeat=%d\n",
                runs, best[0], best[1], best[0] / best[1], cpu[0], cpu[1], std::thread::hardware_concurrency(), repeat);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::uint64_t> counts = {10000, 100000, 1000000, 10000000};
    std::vector<std::string> dists = {"mono", "uniform"};
    fs::path tmp_root;
    bool keep = false, ratio = false, ensemble = false;
    int repeat = 0;
    std::size_t runs = 200;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(std::string(a) + " needs a value");
            return argv[++i];
        };
        if (a == "--n") {
            counts.clear();
            for (const auto& t : split(value())) counts.push_back(parse_count(t));
        } else if (a == "--dist") {
            dists = split(value());
            for (const auto& d : dists) (void)distribution(d);
        } else if (a == "--tmp") {
            tmp_root = value();
        } else if (a == "--keep") {
            keep = true;
        } else if (a == "--ratio") {
            ratio = true;
        } else if (a == "--ensemble") {
            ensemble = true;
        } else if (a == "--repeat") {
            repeat = static_cast<int>(parse_count(value()));
        } else if (a == "--runs") {
            runs = parse_count(value());
        } else if (a == "--help" || a == "-h") {
            usage("help");
        } else {
            usage("unknown argument '" + std::string(a) + "'");
        }
    }
    try {
        if (ratio) return run_ratio(repeat > 0 ? repeat : 5);
        if (ensemble) return run_ensemble(runs, repeat > 0 ? repeat : 3);
        if (tmp_root.empty()) tmp_root = fs::temp_directory_path();
        const int scale_repeat = repeat > 0 ? repeat : 3;
        if (counts.size() * dists.size() == 1) return run_case(counts[0], dists[0], tmp_root, keep, scale_repeat);
        return spawn_cases(counts, dists, tmp_root, keep, scale_repeat);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pourpack_bench_scale: %s\n", e.what());
        return 1;
    }
}
