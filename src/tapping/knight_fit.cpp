// The Knight et al. law of compaction by tapping (Phys. Rev. E 51, 3957,
// 1995): rho(t) = rho_f - delta / (1 + B ln(1 + t / tau)). For fixed (B, tau)
// the law is linear in (rho_f, delta): those two come from a 2x2 least-squares
// solve, and only (ln B, ln tau) are searched: a coarse grid, then a pattern
// search with halving steps from its best point. Deterministic: no random
// starts, the same data give the same parameters; at most 64 moves per
// step size keep a fit of a noisy curve to milliseconds. Only (B, tau) giving
// packing fractions (rho_f in [0, 1], |delta| <= 1) are admitted; on short or
// noisy curves B and tau are still poorly determined (nearly degenerate along
// ln tau ~ 1/B): the curve is what the fit gives reliably.
#include <cmath>
#include <limits>

#include "pourpack/tapping.hpp"

namespace pourpack {

namespace {

struct Linear {
    double rho_f, delta, sse;
};

// Least squares of rho = rho_f - delta g(t), g = 1 / (1 + B ln(1 + t / tau)).
Linear solve(const std::vector<double>& t, const std::vector<double>& rho, double B, double tau) {
    double sg = 0, sgg = 0, sr = 0, sgr = 0;
    const double n = static_cast<double>(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double g = 1.0 / (1.0 + B * std::log1p(t[i] / tau));
        sg += g, sgg += g * g, sr += rho[i], sgr += g * rho[i];
    }
    const double det = n * sgg - sg * sg;
    if (!(std::abs(det) > 1e-300)) return {sr / n, 0.0, std::numeric_limits<double>::infinity()};
    // rho = a + b g: a = rho_f, b = -delta.
    const double b = (n * sgr - sg * sr) / det, a = (sr - b * sg) / n;
    double sse = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double e = rho[i] - (a + b / (1.0 + B * std::log1p(t[i] / tau)));
        sse += e * e;
    }
    // Packing fractions: rho_f in [0, 1] and |delta| <= 1. Outside, the law
    // has degenerated into a straight line in ln t (B -> 0 with rho_f and
    // delta growing together), which the data cannot tell from it.
    if (!(a >= 0.0 && a <= 1.0 && std::abs(b) <= 1.0)) sse = std::numeric_limits<double>::infinity();
    return {a, -b, sse};
}

}  // namespace

KnightFit fit_knight(const std::vector<double>& t, const std::vector<double>& rho) {
    KnightFit out;
    if (t.size() != rho.size() || t.size() < 5) return out;
    double best_sse = std::numeric_limits<double>::infinity(), lb = 0, lt = 0;
    for (double x = std::log(1e-3); x <= std::log(1e3) + 1e-9; x += std::log(10.0) / 4)
        for (double y = std::log(1e-2); y <= std::log(1e5) + 1e-9; y += std::log(10.0) / 4) {
            const Linear l = solve(t, rho, std::exp(x), std::exp(y));
            if (l.sse < best_sse) best_sse = l.sse, lb = x, lt = y;
        }
    // At most kMoves moves per step size: along the nearly flat valley of a
    // noisy curve the walk would otherwise creep on for millions of steps
    // (seconds per fit), for no visible change of the curve.
    constexpr int kMoves = 64;
    for (double step = std::log(10.0) / 8; step > 1e-7; step *= 0.5) {
        int moves = 0;
        for (bool moved = true; moved && moves < kMoves; ++moves) {
            moved = false;
            const double cand[4][2] = {{lb + step, lt}, {lb - step, lt}, {lb, lt + step}, {lb, lt - step}};
            for (const auto& c : cand) {
                if (c[0] < std::log(1e-6) || c[0] > std::log(1e6) || c[1] < std::log(1e-4) || c[1] > std::log(1e8))
                    continue;
                const Linear l = solve(t, rho, std::exp(c[0]), std::exp(c[1]));
                if (l.sse < best_sse) best_sse = l.sse, lb = c[0], lt = c[1], moved = true;
            }
        }
    }
    if (!std::isfinite(best_sse)) return out;
    const Linear l = solve(t, rho, std::exp(lb), std::exp(lt));
    out.rho_f = l.rho_f;
    out.delta = l.delta;
    out.B = std::exp(lb);
    out.tau = std::exp(lt);
    out.rms = std::sqrt(l.sse / static_cast<double>(t.size()));
    out.ok = std::isfinite(out.rms);
    return out;
}

}  // namespace pourpack
