// The definition of "at rest" for a sphere under gravity (SPEC section 6,
// items 2-4), shared by the sphere engine and by validate: the 3D
// counterpart of support.hpp.
//
// A sphere touches some constraints (earlier spheres, side walls), each with a
// unit contact normal n_k pointing from the partner towards the sphere's
// centre (a side wall's normal is horizontal, into the box). Gravity is
// g = (0, 0, -1). Its motion is the projection of g onto the cone of free
// directions {v : v . n_k >= 0 for all k}; by Moreau's decomposition
// v = g + sum_k lambda_k n_k with lambda_k >= 0 the contact forces, which is a
// tiny non-negative least-squares problem (NNLS). With at most a handful of
// normals it is solved by enumerating active sets, smallest first:
//   none     -> v = g, a free fall;
//   one      -> roll on that sphere along its meridian;
//   two      -> roll along the circle where the two constraint surfaces meet;
//   v = 0    -> gravity is balanced (up lies in the cone of the normals).
// A balance is a rest only when up lies strictly inside the cone: no
// horizontal direction w is left free by every contact (w . n_k >= 0 for
// all k). A balance with such a free direction (a force of exactly zero, or
// fewer than three positive forces) is unstable: the sphere rolls off along a
// free direction (the descent is of second order there). The floor, which
// holds a sphere on its own, is the caller's to test.
//
// One tolerance `tol` (dimensionless; the engine uses 1e-10, the same
// number as its touching tolerance 1e-10 * Rmax) decides every comparison:
// multipliers and v . n_k are accepted down to -tol, gravity is balanced when
// |v| <= tol, and a horizontal direction is free when w . n_k >= -tol for
// every k, so "strictly inside" means inside by a margin of tol.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/vec3.hpp"

namespace pourpack::detail {

/// The projection of gravity onto the cone of free directions: the active
/// set (indices into the normals), its multipliers (contact forces) and the
/// projected direction v (not normalised; |v| <= 1).
struct GravityProjection {
    int size = -1;  ///< active-set size 0..3; -1 when no set passed (degenerate input)
    int active[3] = {-1, -1, -1};
    double lambda[3] = {0.0, 0.0, 0.0};
    Vec3 v{0.0, 0.0, -1.0};
    bool balanced = false;  ///< |v| <= tol: up lies in the cone of the active normals
    double det = 0.0;       ///< size 3: the triple product of the three normals
};

/// Cramer's rule for up = l_k n_k + l_l n_l + l_m n_m, given kl = n_k x n_l
/// (hoisted by loops over m) and det = kl . n_m != 0.
[[gnu::always_inline]] inline void multipliers_of_three(Vec3 nk, Vec3 nl, Vec3 nm, Vec3 kl, double det,
                                                        double (&lambda)[3]) noexcept {
    const Vec3 up{0.0, 0.0, 1.0};
    lambda[0] = dot(up, cross(nl, nm)) / det;
    lambda[1] = dot(up, cross(nm, nk)) / det;
    lambda[2] = dot(up, kl) / det;
}

/// Projects g = (0, 0, -1) onto {v : v . n_k >= 0}; n: `count` unit normals.
/// Among valid sets of the same size, the one with the largest smallest
/// multiplier is taken (the most robust one at near-ties).
[[gnu::always_inline]] inline GravityProjection project_gravity(const Vec3* n, int count, double tol) noexcept {
    GravityProjection out;
    const Vec3 g{0.0, 0.0, -1.0};
    auto valid_except = [&](Vec3 v, int a, int b, int c) {
        for (int k = 0; k < count; ++k)
            if (k != a && k != b && k != c && dot(v, n[k]) < -tol) return false;
        return true;
    };
    // One contact (a landing on one sphere): no search needed.
    if (count == 1) {
        if (n[0].z <= tol) {
            out.size = 0;
            out.v = g;
            return out;
        }
        out.size = 1;
        out.active[0] = 0;
        out.lambda[0] = n[0].z;
        out.v = g + n[0].z * n[0];
        out.balanced = norm2(out.v) <= tol * tol;
        return out;
    }
    // Size 0: nothing below the equator of its partner.
    {
        bool ok = true;
        for (int k = 0; k < count && ok; ++k) ok = n[k].z <= tol;
        if (ok) {
            out.size = 0;
            out.v = g;
            out.balanced = false;
            return out;
        }
    }
    // Size 1: lambda = n_z (the only positive-force single constraint is a
    // sphere below the centre's equator; a wall's lambda is 0).
    double best = -1.0;
    for (int k = 0; k < count; ++k) {
        const double lam = n[k].z;
        if (lam <= tol || lam <= best) continue;
        const Vec3 v = g + lam * n[k];
        if (!valid_except(v, k, -1, -1)) continue;
        best = lam;
        out.size = 1;
        out.active[0] = k;
        out.lambda[0] = lam;
        out.v = v;
    }
    if (out.size == 1) {
        out.balanced = norm2(out.v) <= tol * tol;
        return out;
    }
    // Size 2: the Gram system [1 c; c 1] lambda = (n_kz, n_lz).
    best = -tol;
    for (int k = 0; k < count; ++k) {
        for (int l = k + 1; l < count; ++l) {
            if (n[k].z <= tol && n[l].z <= tol) continue;  // two walls or side contacts: lambda 0
            const double c = dot(n[k], n[l]);
            const double det = 1.0 - c * c;
            if (det <= tol) continue;  // parallel or opposite normals
            const double lk = (n[k].z - c * n[l].z) / det;
            const double ll = (n[l].z - c * n[k].z) / det;
            const double low = std::min(lk, ll);
            if (low < best) continue;
            const Vec3 v = g + lk * n[k] + ll * n[l];
            if (!valid_except(v, k, l, -1)) continue;
            best = low;
            out.size = 2;
            out.active[0] = k;
            out.active[1] = l;
            out.lambda[0] = lk;
            out.lambda[1] = ll;
            out.v = v;
        }
    }
    if (out.size == 2) {
        out.balanced = norm2(out.v) <= tol * tol;
        return out;
    }
    // Size 3: up = lambda_k n_k + lambda_l n_l + lambda_m n_m (Cramer); v = 0.
    best = -tol;
    for (int k = 0; k < count; ++k) {
        for (int l = k + 1; l < count; ++l) {
            const Vec3 kl = cross(n[k], n[l]);
            for (int m = l + 1; m < count; ++m) {
                const double det = dot(kl, n[m]);
                if (std::abs(det) <= tol) continue;
                double lambda[3];
                multipliers_of_three(n[k], n[l], n[m], kl, det, lambda);
                const double low = std::min({lambda[0], lambda[1], lambda[2]});
                if (low < best) continue;
                best = low;
                out.size = 3;
                out.active[0] = k;
                out.active[1] = l;
                out.active[2] = m;
                for (int j = 0; j < 3; ++j) out.lambda[j] = lambda[j];
                out.v = {0.0, 0.0, 0.0};
                out.balanced = true;
                out.det = det;
            }
        }
    }
    return out;
}

/// The horizontal directions w = (cos t, sin t, 0) that every contact leaves
/// free (w . n_k >= -tol), as arcs of angle [start, start + width] (start in
/// [0, 2 pi)). A contact whose horizontal part is shorter than tol (a normal
/// pointing straight up) constrains nothing; each other one forbids an open
/// arc of half-width acos(tol / |h_k|) < pi / 2 around the direction opposite
/// its horizontal part h_k. At most kMaxArcs arcs (the rest are dropped).
struct FreeDirections {
    static constexpr int kMaxArcs = 16;
    int count = 0;
    double start[kMaxArcs];
    double width[kMaxArcs];
    double total = 0.0;  ///< sum of the widths
    bool empty() const noexcept { return count == 0; }
};

inline FreeDirections free_directions(const Vec3* n, int count, double tol) noexcept {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    constexpr int kMax = 64;
    FreeDirections out;
    double a[kMax], b[kMax];  // forbidden arcs [a, b], a in [0, 2 pi)
    int m = 0;
    for (int k = 0; k < count && m < kMax; ++k) {
        const double h = std::sqrt(n[k].x * n[k].x + n[k].y * n[k].y);
        if (h <= tol) continue;
        double centre = std::atan2(-n[k].y, -n[k].x);
        if (centre < 0.0) centre += two_pi;
        const double half = std::acos(std::min(1.0, tol / h));
        double lo = centre - half;
        if (lo < 0.0) lo += two_pi;
        a[m] = lo;
        b[m] = lo + 2.0 * half;
        ++m;
    }
    auto add = [&](double s, double e) {
        if (e <= s || out.count >= FreeDirections::kMaxArcs) return;
        double st = s >= two_pi ? s - two_pi : s;
        out.start[out.count] = st;
        out.width[out.count] = e - s;
        out.total += e - s;
        ++out.count;
    };
    if (m == 0) {
        add(0.0, two_pi);
        return out;
    }
    // Sort the forbidden arcs by start (insertion sort: a handful).
    for (int i = 1; i < m; ++i) {
        const double ai = a[i], bi = b[i];
        int j = i - 1;
        for (; j >= 0 && a[j] > ai; --j) {
            a[j + 1] = a[j];
            b[j + 1] = b[j];
        }
        a[j + 1] = ai;
        b[j + 1] = bi;
    }
    // Sweep from the first start once around the circle; arcs that wrap past
    // a[0] + 2 pi cover the beginning again.
    const double origin = a[0];
    double covered = b[0];
    for (int i = 1; i < m; ++i) covered = std::max(covered, b[i] - two_pi);
    covered = std::max(covered, b[0]);
    for (int i = 1; i < m; ++i) {
        if (a[i] > covered) add(covered, a[i]);
        covered = std::max(covered, b[i]);
    }
    if (origin + two_pi > covered) add(covered, origin + two_pi);
    return out;
}

/// A sufficient test that a balance on three normals is strictly inside
/// their cone by the margin tol, without computing the free directions: if
/// some horizontal unit w had w . n_i >= -tol for all three, then (as
/// sum lambda_i (w . n_i) = w . up = 0) every |w . n_i| <= L tol / lambda_min
/// with L = sum lambda_i, while |N^T w| >= sigma_min(N) >= |det| / 3.
inline bool strictly_held_by_three(const GravityProjection& p, double tol) noexcept {
    if (p.size != 3) return false;
    const double lo = std::min({p.lambda[0], p.lambda[1], p.lambda[2]});
    const double sum = p.lambda[0] + p.lambda[1] + p.lambda[2];
    return lo > 0.0 && std::abs(p.det) * lo > 3.0 * std::sqrt(3.0) * sum * tol;
}

/// The horizontal unit direction at angle t.
inline Vec3 horizontal(double t) noexcept { return {std::cos(t), std::sin(t), 0.0}; }

/// True when gravity holds a sphere with these contact normals at rest: up
/// lies strictly (by the margin tol) inside the cone of the normals. The
/// floor, stable on its own, is the caller's to test. validate calls this
/// with the engine's tolerance (1e-10) or a smaller one (more lenient).
inline bool is_supported_3d(const Vec3* normals, int count, double tol = 1e-10) noexcept {
    const GravityProjection p = project_gravity(normals, count, tol);
    if (p.size < 0 || !p.balanced) return false;
    if (strictly_held_by_three(p, tol)) return true;
    return free_directions(normals, count, tol).empty();
}

/// Rolling friction (support.hpp's within_rolling_angle, in 3D): whether up
/// lies within theta of the cone of these unit normals (cos_theta = cos
/// theta, tol: slack on the cosines). Up outside the cone: its nearest
/// direction of the cone lies on the boundary, in the sector spanned by some
/// two normals (or on one normal), and every such sector lies in the cone, so
/// the angle is the least over the normals and their pairs. The angle to the
/// sector of a and b, when up's projection p onto their plane falls inside
/// it, is that to p: cos = |p| = sqrt(1 - (up . m)^2), m the plane's unit
/// normal; otherwise that to the nearer of a and b. Inside the cone (held
/// by is_supported_3d) the angle is 0; this is the test beyond it.
inline bool within_rolling_angle_3d(const Vec3* normals, int count, double cos_theta, double tol = 0.0) noexcept {
    for (int i = 0; i < count; ++i)
        if (normals[i].z >= cos_theta - tol) return true;
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < count; ++j) {
            const Vec3 a = normals[i], b = normals[j];
            const Vec3 c = cross(a, b);
            const double len = norm(c);
            if (!(len > 1e-12)) continue;  // (anti)parallel: their edges were tested above
            const Vec3 m = (1.0 / len) * c;
            // up's projection p = up - m.z m, in the plane of a and b.
            const Vec3 p{-m.z * m.x, -m.z * m.y, 1.0 - m.z * m.z};
            // p = alpha a + beta b: alpha = (p x b) . m / len, beta = (a x p) . m / len.
            if (dot(cross(p, b), m) < 0.0 || dot(cross(a, p), m) < 0.0) continue;  // nearest on an edge
            if (1.0 - m.z * m.z >= cos_theta * cos_theta - tol) return true;
        }
    return false;
}

}  // namespace pourpack::detail
