#include "pourpack/deposition.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "deposition/engine.hpp"
#include "deposition/exact_engine.hpp"
#include "deposition/stepped_engine.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

// Bytes the deposition and the files of one run keep per disc: x, y, r and
// the grid link (28), the contact edges (about 3 per disc, 8 bytes each) and
// the analysis arrays; generous on purpose.
constexpr double kBytesPerDisc = 96.0;

double physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

template <class Engine>
void run(const DepositionOptions& o, Packing& packing, DepositionStats& stats, std::vector<DiscTrace>& traces) {
    Engine engine(o.box, o.radii.rmax(), o);
    if (o.count) {
        packing.reserve(o.count);
        if constexpr (requires { engine.reserve(o.count); }) engine.reserve(o.count);
    }
    // The discs to trace, sorted: the next one is due when the packing has
    // that many discs (an attempt that is discarded is traced again next time).
    std::vector<std::uint64_t> wanted = o.trace;
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::size_t next_trace = 0;
    std::vector<TraceSegment> path;
    std::uint64_t consecutive = 0;
    for (std::uint64_t k = 0;; ++k) {
        if (o.count && packing.size() >= o.count) break;
        detail::AttemptDraw draw = detail::draw_attempt(o, k);
        const bool tracing = next_trace < wanted.size() && wanted[next_trace] == packing.size();
        detail::Placement p;
        if constexpr (requires { engine.drop(draw.radius, draw.x0, draw.stream, &path); }) {
            if (tracing) path.clear();
            p = engine.drop(draw.radius, draw.x0, draw.stream, tracing ? &path : nullptr);
        } else {
            p = engine.drop(draw.radius, draw.x0, draw.stream);
        }
        ++stats.attempts;
        stats.events += p.events;
        if (o.box.has_lid() && p.y + draw.radius > o.box.height) {
            ++stats.discards;
            if (++consecutive >= o.max_failures) break;
            continue;
        }
        consecutive = 0;
        if (p.locked) ++stats.locked;
        if (tracing) {
            traces.push_back({packing.size(), path});
            ++next_trace;
        }
        engine.insert(p.x, p.y, draw.radius);
        packing.push_back(p.x, p.y, draw.radius);
        if (o.progress && (k & 0xFFFF) == 0) o.progress(packing.size(), stats.attempts);
    }
    if (o.progress) o.progress(packing.size(), stats.attempts);
}

}  // namespace

void check_options(const DepositionOptions& o) {
    const double L = o.box.width, H = o.box.height;
    if (!std::isfinite(L) || L <= 0.0) throw InputError("width must be a positive number, got " + num(L));
    if (std::isnan(H) || H <= 0.0) throw InputError("height must be a positive number, got " + num(H));
    if (!o.box.has_lid() && o.count == 0)
        throw InputError("an open box (no --height) needs a disc count (--count N)");
    const double rmax = o.radii.rmax(), rmin = o.radii.rmin();
    if (2.0 * rmax > L)
        throw InputError("radius " + num(rmax) + " is larger than half the width " + num(L / 2));
    if (o.box.has_lid() && 2.0 * rmin > H)
        throw InputError("radius " + num(rmin) + " is larger than half the height " + num(H / 2));
    if (std::isnan(o.neck) || o.neck < 0.0 || o.neck >= rmin)
        throw InputError("neck must be >= 0 and below Rmin " + num(rmin) + ", got " + num(o.neck));
    if (o.neck > 0.0 && o.method != Method::Exact)
        throw InputError("a neck (set overlap) needs the exact method, got neck " + num(o.neck) + " with the stepped one");
    if (o.max_failures == 0) throw InputError("max-failures must be at least 1, got 0");
    if (!o.trace.empty() && o.method != Method::Exact)
        throw InputError("tracing a disc's path needs the exact method, got trace of disc " +
                         std::to_string(o.trace.front() + 1) + " with the stepped one");
    if (std::isnan(o.dy) || o.dy < 0.0 || std::isinf(o.dy)) throw InputError("dy must be > 0, got " + num(o.dy));
    if (o.count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
        throw InputError("count " + std::to_string(o.count) + " exceeds the limit of 2^31-1 discs");

    if (o.box.has_lid() && !std::isfinite(L * H))
        throw InputError("the box " + num(L) + " x " + num(H) + " is too large (its area overflows)");
    if (!(rmin >= 1e-100 * std::max(L, o.box.has_lid() ? H : 0.0)))
        throw InputError("radius " + num(rmin) + " is too small for the box " + num(L) +
                         (o.box.has_lid() ? " x " + num(H) : std::string()) + " (at most 1e100 times smaller)");

    // Refuse up front a run that cannot fit in memory.
    double discs = static_cast<double>(o.count);
    if (o.box.has_lid()) {
        // The densest disc packing (0.9069) bounds how many fit under the lid.
        const double fit = 0.9069 * L * H / (std::numbers::pi * rmin * rmin);
        discs = o.count ? std::min(discs, fit) : fit;
    }
    // The engine's cell grid: a column-top array and, per row of cells, one
    // list head per column (deposition/growing_grid.hpp); at most 4 columns
    // per disc when the count is given.
    double columns = std::max(1.0, std::floor(L / (2.0 * rmax)));
    if (o.count) columns = std::min(columns, 4.0 * static_cast<double>(o.count) + 64.0);
    const double grid_rows = o.box.has_lid() ? H / (2.0 * rmax) + 2.0 : 2.0;
    const double need = discs * kBytesPerDisc + columns * (8.0 + 4.0 * grid_rows);
    const double have = physical_memory_bytes();
    if (have > 0.0 && need > 0.8 * have) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "run too big for memory: up to %.0f discs need about %.1f GB, this machine has %.1f GB",
                      discs, need / 1e9, have / 1e9);
        throw InputError(msg);
    }
}

Deposition::Deposition(DepositionOptions options) : options_(std::move(options)) {
    check_options(options_);
}

void Deposition::compute() {
    packing_ = Packing{};
    packing_.box = options_.box;
    stats_ = DepositionStats{};
    traces_.clear();
    if (options_.method == Method::Exact)
        run<detail::ExactEngine>(options_, packing_, stats_, traces_);
    else
        run<detail::SteppedEngine>(options_, packing_, stats_, traces_);
}

}  // namespace pourpack
