#include "pourpack/deposition.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "deposition/engine.hpp"
#include "deposition/exact_engine.hpp"
#include "deposition/rsa.hpp"
#include "deposition/sphere_engine.hpp"
#include "deposition/sphere_stepped_engine.hpp"
#include "deposition/stepped_engine.hpp"
#include "pourpack/error.hpp"
#include "io/number_text.hpp"
#include "memory/huge_pages.hpp"

namespace pourpack {

namespace {

// Values in messages are shown as the user typed them (io/number_text.hpp).
using detail::shortest_text;

// Bytes a run keeps per disc: the engine's record and grid link (28), the
// packing's x, y, r (24; in generate the contact finder's copy, its grid
// link 4 more: packing_stream.hpp), the contact edges (about 3 per disc, 8
// bytes each) and the analysis arrays; generous on purpose.
constexpr double kBytesPerDisc = 128.0;
// Spheres: the engine's record and the packing's x, y, z, r (36 + 36), the
// finder's grid link, about 6 contact edges (48) and the analysis arrays.
constexpr double kBytesPerSphere = 200.0;

double physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// One attempt's outcome, the same for both dimensions (z = 0 in 2D).
struct Landing {
    double c[3];
    double radius;
    bool locked;
    std::uint32_t events;
    std::uint32_t balances;
};

template <class Engine>
constexpr bool kSphereEngine = requires(Engine& e, SplitMix64& g) { e.drop(1.0, 0.0, 0.0, g); };

// Attempt k: its draws (the same for every method of a dimension), then where
// the engine lets it come to rest.
// Spheres: the draws of attempts k + 1 and k + 2 are made ahead and their
// first scans' cells prefetched (SphereEngine::prefetch) while attempt k
// drops: a drop starts at a random place, its first cache misses would
// otherwise queue one after another. The draws are the same whenever made.
template <class Engine>
struct DrawsAhead {
    void prefetch(const Engine&, const DepositionOptions&, std::uint64_t) {}
};
template <>
struct DrawsAhead<detail::SphereEngine> {
    std::vector<detail::SphereDraw> ring;  // attempts [0, made) drawn, the last 3 kept
    std::uint64_t made = 0;
    // Attempt k's draw, after the ones ahead of it were prefetched.
    detail::SphereDraw& prefetch(const detail::SphereEngine& engine, const DepositionOptions& o, std::uint64_t k) {
        for (; made < k + 3; ++made) {
            if (ring.size() < 3) ring.push_back(detail::draw_sphere_attempt(o, made));
            else ring[made % 3] = detail::draw_sphere_attempt(o, made);
        }
        const detail::SphereDraw& a = ring[(k + 2) % 3];
        const detail::SphereDraw& b = ring[(k + 1) % 3];
        engine.prefetch(a.radius, a.x0, a.y0, 0);
        engine.prefetch(b.radius, b.x0, b.y0, 1);
        return ring[k % 3];
    }
};

template <class Engine>
Landing land(const Engine& engine, const DepositionOptions& o, std::uint64_t k, std::vector<TraceSegment>* path,
             DrawsAhead<Engine>& ahead) {
    if constexpr (std::is_same_v<Engine, detail::SphereEngine>) {
        detail::SphereDraw& d = ahead.prefetch(engine, o, k);
        const detail::SpherePlacement p = engine.drop(d.radius, d.x0, d.y0, d.stream, path);
        return {{p.x, p.y, p.z}, d.radius, p.locked, p.events, p.balances};
    } else if constexpr (kSphereEngine<Engine>) {
        detail::SphereDraw d = detail::draw_sphere_attempt(o, k);
        const detail::SpherePlacement p = engine.drop(d.radius, d.x0, d.y0, d.stream);
        return {{p.x, p.y, p.z}, d.radius, p.locked, p.events, p.balances};
    } else {
        detail::AttemptDraw d = detail::draw_attempt(o, k);
        detail::Placement p;
        if constexpr (requires { engine.drop(d.radius, d.x0, d.stream, path); })
            p = engine.drop(d.radius, d.x0, d.stream, path);
        else
            p = engine.drop(d.radius, d.x0, d.stream);
        return {{p.x, p.y, 0.0}, d.radius, p.locked, p.events, 0};
    }
}

// Particles handed to on_placed a block at a time: large enough that the
// call costs nothing per particle, small enough that a consumer starts early.
constexpr std::size_t kPlacedBlock = 16384;

// Hands the particles not yet sent (the packing's [sent - offset, size) when
// it holds particles offset.. only) to on_placed in blocks, advancing sent;
// without keep_particles, the packing then drops them (offset = sent).
void hand_over(const DepositionOptions& o, Packing& p, std::size_t& offset, std::size_t& sent) {
    const std::size_t upto = offset + p.size();
    while (sent < upto) {
        const std::size_t at = sent - offset;
        PlacedBlock b;
        b.first = sent;
        b.count = std::min(kPlacedBlock, upto - sent);
        b.x = p.x.data() + at;
        b.y = p.y.data() + at;
        b.z = p.dimension() == 3 ? p.z.data() + at : nullptr;
        b.r = p.r.data() + at;
        o.on_placed(b);
        sent += b.count;
    }
    if (!o.keep_particles) {
        p.x.clear(), p.y.clear(), p.z.clear(), p.r.clear();
        offset = sent;
    }
}

template <class Engine>
void run_engine(const DepositionOptions& o, Packing& packing, DepositionStats& stats, std::vector<DiscTrace>& traces) {
    Engine engine(o.box, o.radii.rmax(), o);
    if (o.count) {
        packing.reserve(o.keep_particles ? o.count : std::min<std::uint64_t>(o.count, kPlacedBlock));
        // A streaming pour keeps a window of particles: room for twice the
        // default window (the arrays grow beyond if need be), not the count.
        if constexpr (requires { engine.reserve(o.count); })
            engine.reserve(o.evictable ? std::min<std::uint64_t>(o.count, std::uint64_t{1} << 21) : o.count);
        // The packing's arrays (the engine's sit on HugeVector, which does
        // this itself) faulted in on another core ahead of the pour.
        for (const std::vector<double>* v : {&packing.x, &packing.y, &packing.z, &packing.r})
            detail::prefault_async(v->data(), v->capacity() * sizeof(double));
    }
    const int up = o.box.dimension - 1;  // the axis of gravity
    // The particles to trace, sorted: the next one is due when the packing has
    // that many particles (an attempt that is discarded is traced again next time).
    std::vector<std::uint64_t> wanted = o.trace;
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::size_t next_trace = 0;
    std::vector<TraceSegment> path;
    std::uint64_t consecutive = 0;
    // Particles handed to on_placed; the packing holds particles offset..
    // (0.. unless keep_particles is off), `placed` of them in all.
    std::size_t sent = 0, offset = 0, placed = 0;
    std::uint64_t evicted = 0;  // particles the engine forgot (evictable)
    DrawsAhead<Engine> ahead;
    for (std::uint64_t k = 0;; ++k) {
        if (o.count && placed >= o.count) break;
        const bool tracing = next_trace < wanted.size() && wanted[next_trace] == placed;
        if (tracing) path.clear();
        const Landing p = land(engine, o, k, tracing ? &path : nullptr, ahead);
        ++stats.attempts;
        stats.events += p.events;
        if (o.box.has_lid() && p.c[up] + p.radius > o.box.height) {
            ++stats.discards;
            if (++consecutive >= o.max_failures) break;
            continue;
        }
        consecutive = 0;
        if (p.locked) ++stats.locked;
        stats.balances += p.balances;
        if (tracing) {
            traces.push_back({placed, path, o.box.dimension});
            ++next_trace;
        }
        if constexpr (kSphereEngine<Engine>) {
            engine.insert(p.c[0], p.c[1], p.c[2], p.radius);
            packing.push_back(p.c[0], p.c[1], p.c[2], p.radius);
        } else {
            engine.insert(p.c[0], p.c[1], p.radius);
            packing.push_back(p.c[0], p.c[1], p.radius);
        }
        ++placed;
        if (o.on_placed && placed - sent >= kPlacedBlock) {
            hand_over(o, packing, offset, sent);
            if constexpr (requires { engine.evict_before(std::size_t{}, 0.0); })
                if (o.evictable) {
                    const Evictable e = o.evictable();
                    if (e.before > evicted) engine.evict_before(evicted = e.before, e.floor);
                }
        }
        if (o.progress && (k & 0xFFFF) == 0) o.progress(placed, stats.attempts);
    }
    if (o.progress) o.progress(placed, stats.attempts);
    if (o.on_placed) hand_over(o, packing, offset, sent);
}

}  // namespace

void check_options(const DepositionOptions& o) {
    const double L = o.box.width, H = o.box.height;
    const bool spheres = o.box.dimension == 3;
    const char* const particles = spheres ? "spheres" : "discs";
    if (o.box.dimension != 2 && o.box.dimension != 3)
        throw InputError("dimension must be 2 or 3, got " + std::to_string(o.box.dimension));
    if (!std::isfinite(L) || L <= 0.0) throw InputError("width must be a positive number, got " + shortest_text(L));
    const double W = spheres ? o.box.depth : 1.0;
    if (spheres && (!std::isfinite(W) || W <= 0.0)) throw InputError("depth must be a positive number, got " + shortest_text(W));
    if (std::isnan(H) || H <= 0.0) throw InputError("height must be a positive number, got " + shortest_text(H));
    if (o.method == Method::Rsa) detail::check_rsa_options(o);
    else if (o.target_fraction != 0.0)
        throw InputError("a target packing fraction needs the rsa method, got target " + shortest_text(o.target_fraction) +
                         " with --method " + (o.method == Method::Exact ? "exact" : "step"));
    if (!o.box.has_lid() && o.count == 0)
        throw InputError(std::string("an open box (no --height) needs a ") + (spheres ? "sphere" : "disc") +
                         " count (--count N)");
    const double rmax = o.radii.rmax(), rmin = o.radii.rmin();
    if (2.0 * rmax > L)
        throw InputError("radius " + shortest_text(rmax) + " is larger than half the width " + shortest_text(L / 2));
    if (spheres && 2.0 * rmax > W)
        throw InputError("radius " + shortest_text(rmax) + " is larger than half the depth " + shortest_text(W / 2));
    if (o.box.periodic) {
        // Two particles must touch through one image at most (SPEC section 7).
        if (!(L > 4.0 * rmax))
            throw InputError("a periodic box needs a width above 4 Rmax = " + shortest_text(4.0 * rmax) + ", got " + shortest_text(L));
        if (spheres && !(W > 4.0 * rmax))
            throw InputError("a periodic box needs a depth above 4 Rmax = " + shortest_text(4.0 * rmax) + ", got " + shortest_text(W));
    }
    if (o.box.cylinder) {
        const double rc = o.box.cyl_radius;
        if (!spheres) throw InputError("a cylindrical container needs spheres (--dim 3), got discs");
        if (o.box.periodic) throw InputError("a cylindrical container has no periodic sides, got --periodic with it");
        if (!(std::isfinite(rc) && rc > rmax))
            throw InputError("cylinder radius must be a finite number above Rmax " + shortest_text(rmax) + ", got " +
                             shortest_text(rc));
        if (L != 2.0 * rc || W != 2.0 * rc)
            throw InputError("a cylinder of radius " + shortest_text(rc) + " has the bounding box " +
                             shortest_text(2.0 * rc) + " x " + shortest_text(2.0 * rc) + ", got " + shortest_text(L) +
                             " x " + shortest_text(W));
        if (o.method != Method::Exact)
            throw InputError(std::string("a cylindrical container needs the exact method, got --method ") +
                             (o.method == Method::Step ? "step" : "rsa"));
        if (!o.trace.empty())
            throw InputError("tracing a sphere's path in a cylinder is not supported yet, got trace of sphere " +
                             std::to_string(o.trace.front() + 1));
    }
    if (o.box.has_lid() && 2.0 * rmin > H)
        throw InputError("radius " + shortest_text(rmin) + " is larger than half the height " + shortest_text(H / 2));
    if (std::isnan(o.neck) || o.neck < 0.0 || o.neck >= rmin)
        throw InputError("neck must be >= 0 and below Rmin " + shortest_text(rmin) + ", got " + shortest_text(o.neck));
    if (o.neck > 0.0 && o.method != Method::Exact)
        throw InputError("a neck (set overlap) needs the exact method, got neck " + shortest_text(o.neck) + " with the stepped one");
    if (!(o.rolling_angle >= 0.0 && o.rolling_angle < 90.0))
        throw InputError("rolling angle must be >= 0 and below 90 degrees, got " + shortest_text(o.rolling_angle));
    if (o.rolling_angle > 0.0 && o.method != Method::Exact)
        throw InputError("a rolling angle needs the exact method, got rolling angle " + shortest_text(o.rolling_angle) +
                         (o.method == Method::Rsa ? " with --method rsa" : " with the stepped one"));
    if (o.max_failures == 0) throw InputError("max-failures must be at least 1, got 0");
    if (!o.trace.empty() && o.method != Method::Exact)
        throw InputError(std::string("tracing a ") + (spheres ? "sphere" : "disc") +
                         "'s path needs the exact method, got trace of " + (spheres ? "sphere " : "disc ") +
                         std::to_string(o.trace.front() + 1) + " with the stepped one");
    if (o.box.periodic && o.method == Method::Step)
        throw InputError("periodic boundaries need the exact method, got --method step with --periodic");
    if (std::isnan(o.dy) || o.dy < 0.0 || std::isinf(o.dy)) throw InputError("dy must be > 0, got " + shortest_text(o.dy));
    if (o.count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
        throw InputError("count " + std::to_string(o.count) + " exceeds the limit of 2^31-1 " + particles);

    const double base = L * W;  // W = 1 in 2D
    if (spheres && !std::isfinite(base))
        throw InputError("the box " + shortest_text(L) + " x " + shortest_text(W) + " is too large (its base area overflows)");
    if (o.box.has_lid() && !std::isfinite(base * H)) {
        if (spheres)
            throw InputError("the box " + shortest_text(L) + " x " + shortest_text(W) + " x " + shortest_text(H) +
                             " is too large (its volume overflows)");
        throw InputError("the box " + shortest_text(L) + " x " + shortest_text(H) + " is too large (its area overflows)");
    }
    const double largest = std::max({L, spheres ? W : 0.0, o.box.has_lid() ? H : 0.0});
    if (!(rmin >= 1e-100 * largest))
        throw InputError("radius " + shortest_text(rmin) + " is too small for the box " + shortest_text(L) +
                         (spheres ? " x " + shortest_text(W) : std::string()) +
                         (o.box.has_lid() ? " x " + shortest_text(H) : std::string()) + " (at most 1e100 times smaller)");

    // Refuse up front a run that cannot fit in memory.
    double count = static_cast<double>(o.count);
    if (o.box.has_lid()) {
        // The densest packing (discs 0.9069, spheres 0.7405) bounds how many fit under the lid.
        const double fit = spheres ? 0.7405 * L * W * H / (4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin)
                                   : 0.9069 * L * H / (std::numbers::pi * rmin * rmin);
        count = o.count ? std::min(count, fit) : fit;
    }
    // The engine's cell grid: a column-top array and, per row of cells, one
    // list head per column (deposition/growing_grid.hpp, sphere_grid.hpp); at
    // most 4 columns per particle when the count is given.
    double columns = std::max(1.0, std::floor(L / (2.0 * rmax)));
    if (spheres) columns *= std::max(1.0, std::floor(W / (2.0 * rmax)));
    if (o.count) columns = std::min(columns, 4.0 * static_cast<double>(o.count) + 64.0);
    const double grid_rows = o.box.has_lid() ? H / (2.0 * rmax) + 2.0 : 2.0;
    // Rsa's grid has at most 4 cells per particle that fits (deposition/rsa.cpp), 4 bytes each.
    const double grid_bytes = o.method == Method::Rsa ? 4.0 * (4.0 * count + 64.0) : columns * (8.0 + 4.0 * grid_rows);
    // A streaming pour keeps a window of particles near the surface: at
    // most twice those of a band some tens of Rmax deep (docs/algorithm.md,
    // "Streaming"); this allows four times a band of 64 Rmax, at the
    // densest packing of the smallest size.
    if (o.evictable && o.method == Method::Exact) {
        const double band = 64.0 * rmax;
        const double per_height = spheres ? 0.7405 * base / (4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin)
                                          : 0.9069 * base / (std::numbers::pi * rmin * rmin);
        count = std::min(count, 4.0 * band * per_height);
    }
    const double need = count * (spheres ? kBytesPerSphere : kBytesPerDisc) + grid_bytes;
    const double have = physical_memory_bytes();
    if (have > 0.0 && need > 0.8 * have) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "run too big for memory: up to %.0f %s need about %.1f GB, this machine has %.1f GB",
                      count, particles, need / 1e9, have / 1e9);
        throw InputError(msg);
    }
}

Deposition::Deposition(DepositionOptions options) : options_(std::move(options)) {
    check_options(options_);
    if (!options_.keep_particles && !options_.on_placed)
        throw std::invalid_argument("Deposition: keep_particles off needs on_placed (the particles would be lost)");
}

void Deposition::compute() {
    packing_ = Packing{};
    packing_.box = options_.box;
    stats_ = DepositionStats{};
    traces_.clear();
    if (options_.method == Method::Rsa) {
        detail::run_rsa(options_, packing_, stats_);
        std::size_t sent = 0, offset = 0;
        if (options_.on_placed) hand_over(options_, packing_, offset, sent);
    } else if (options_.box.dimension == 3 && options_.method == Method::Exact)
        run_engine<detail::SphereEngine>(options_, packing_, stats_, traces_);
    else if (options_.box.dimension == 3)
        run_engine<detail::SphereSteppedEngine>(options_, packing_, stats_, traces_);
    else if (options_.method == Method::Exact)
        run_engine<detail::ExactEngine>(options_, packing_, stats_, traces_);
    else
        run_engine<detail::SteppedEngine>(options_, packing_, stats_, traces_);
}

}  // namespace pourpack
