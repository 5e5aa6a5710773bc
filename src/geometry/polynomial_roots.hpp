// Real roots of a polynomial of degree <= 4 on an interval, isolated without
// a bracket that could hide two crossings or a graze (issue 16: the events of
// a roll along the cylinder wall are quartics in tan(s/2)).
//
// Isolation by the derivatives: the roots of p' split [lo, hi] into pieces on
// which p is monotone, so each piece holds at most one root, found by
// bisection on its sign change (to the last bit). The roots of p' come the
// same way from p'', down to a linear polynomial. A double root (p touching
// zero without changing sign) is a critical point; the pieces' ends are
// returned with the roots so that a caller can look at p there too.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace pourpack::detail {

/// p(t) = c[0] + c[1] t + ... + c[deg] t^deg.
struct Polynomial {
    double c[5] = {0, 0, 0, 0, 0};
    int deg = 0;

    double operator()(double t) const noexcept {
        double v = c[deg];
        for (int k = deg - 1; k >= 0; --k) v = v * t + c[k];
        return v;
    }
    Polynomial derivative() const noexcept {
        Polynomial d;
        d.deg = deg > 0 ? deg - 1 : 0;
        for (int k = 1; k <= deg; ++k) d.c[k - 1] = static_cast<double>(k) * c[k];
        return d;
    }
    /// The degree with leading zeros dropped.
    Polynomial trimmed() const noexcept {
        Polynomial q = *this;
        while (q.deg > 0 && q.c[q.deg] == 0.0) --q.deg;
        return q;
    }
};

/// At most 4 roots and 3 critical points on an interval.
struct RootList {
    double t[8];
    int count = 0;
    void add(double v) noexcept {
        if (count < 8) t[count++] = v;
    }
};

/// The root of p in [a, b] when p(a) and p(b) differ in sign (or one is 0),
/// by bisection to adjacent doubles: p is monotone there, so it is the only one.
inline double bisect_root(const Polynomial& p, double a, double b) noexcept {
    double fa = p(a);
    if (fa == 0.0) return a;
    for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (a + b);
        if (!(m > a && m < b)) break;
        const double fm = p(m);
        if (fm == 0.0) return m;
        if ((fm < 0.0) == (fa < 0.0)) a = m, fa = fm;
        else b = m;
    }
    return std::abs(p(a)) <= std::abs(p(b)) ? a : b;
}

/// The roots of p in [lo, hi] in increasing order (a root at a critical point
/// where p does not change sign is included only if p is exactly 0 there), and
/// the critical points of p in (lo, hi) in `critical`.
inline void roots_in(const Polynomial& p_in, double lo, double hi, RootList& roots, RootList* critical = nullptr) noexcept {
    const Polynomial p = p_in.trimmed();
    roots.count = 0;
    if (p.deg == 0) return;  // a constant: no isolated root
    if (p.deg == 1) {
        const double t = -p.c[0] / p.c[1];
        if (t >= lo && t <= hi) roots.add(t);
        return;
    }
    RootList crit;
    roots_in(p.derivative(), lo, hi, crit);
    double ends[10];
    int n = 0;
    ends[n++] = lo;
    for (int k = 0; k < crit.count; ++k)
        if (crit.t[k] > ends[n - 1] && crit.t[k] < hi) ends[n++] = crit.t[k];
    ends[n++] = hi;
    if (critical) {
        critical->count = 0;
        for (int k = 1; k + 1 < n; ++k) critical->add(ends[k]);
    }
    for (int k = 0; k + 1 < n; ++k) {
        const double a = ends[k], b = ends[k + 1];
        const double fa = p(a), fb = p(b);
        if (fa == 0.0) {
            if (roots.count == 0 || roots.t[roots.count - 1] != a) roots.add(a);
            continue;
        }
        if (fb == 0.0 || (fa < 0.0) != (fb < 0.0)) {
            const double t = bisect_root(p, a, b);
            if (roots.count == 0 || roots.t[roots.count - 1] != t) roots.add(t);
        }
    }
}

/// The first t in [0, t_end] where a gap g(t) enters the negative side by
/// more than tol (a dip that never goes below -tol is a graze, not an entry),
/// given a polynomial q whose real roots include every zero of g (g itself
/// times a positive factor, or a product of g with a conjugate that the
/// squaring of a root brought in). Between consecutive roots of q, g keeps
/// its sign: each such piece is judged by g at its ends, its middle and q's
/// critical points inside it, and the first piece found below -tol gives its
/// start (0 when g touches at the start and goes in at once). Should g be
/// clearly positive at that start (a root of q lost to rounding where g and
/// its conjugate nearly share a zero), the crossing inside the piece is
/// found by bisection on g itself. +infinity when there is none.
template <class Gap>
double first_entry(const Polynomial& q, double t_end, double tol, const Gap& g) noexcept {
    RootList roots, critical;
    roots_in(q, 0.0, t_end, roots, &critical);
    double ends[10];
    int n = 0;
    ends[n++] = 0.0;
    for (int k = 0; k < roots.count; ++k)
        if (roots.t[k] > ends[n - 1] && roots.t[k] < t_end) ends[n++] = roots.t[k];
    ends[n++] = t_end;
    for (int k = 0; k + 1 < n; ++k) {
        const double a = ends[k], b = ends[k + 1];
        double low = g(0.5 * (a + b)), at = 0.5 * (a + b);
        auto look = [&](double t) {
            const double v = g(t);
            if (v < low) low = v, at = t;
        };
        for (int j = 0; j < critical.count; ++j)
            if (critical.t[j] > a && critical.t[j] < b) look(critical.t[j]);
        look(b);
        if (!(low < -tol)) continue;
        if (!(g(a) > tol)) return a;
        // g > tol at a, < -tol at `at`: its first crossing between them.
        double lo = a, hi = at;
        for (int it = 0; it < 200; ++it) {
            const double m = 0.5 * (lo + hi);
            if (!(m > lo && m < hi)) break;
            (g(m) > 0.0 ? lo : hi) = m;
        }
        return hi;
    }
    return std::numeric_limits<double>::infinity();
}

}  // namespace pourpack::detail
