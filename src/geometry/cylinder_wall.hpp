// The curved wall of a cylindrical container (issue 16, docs/algorithm.md
// "Cylinder"): a vertical cylinder of radius Rc about the axis through
// (ax, ay). A sphere of radius r touching it has its centre on the cylinder
// of radius rw = Rc - r, the wall's normal there pointing horizontally
// towards the axis.
//
// Two kinds of path meet it, both solved in closed form:
//   - an arc of a circle (a meridian on one support, the circle of two
//     supports): its gap to the wall, (rw^2 - |P_xy - a|^2) times
//     (1 + t^2)^2, is a quartic in t = tan(s/2) (arc_wall_quartic);
//   - the roll on one sphere against the wall, along the curve where the
//     support's contact sphere |P - c| = D meets the cylinder rw: it is not a
//     circle. With P_xy = a + rw (cos s e0 + sin s f0), the height is
//     z = c_z + sqrt(D^2 - u(s)), u = |P_xy - c_xy|^2 linear in cos s, sin s
//     (WallCurve). Its own ends (the lowest point, the support's equator, the
//     floor) are linear in cos s, sin s (the wall's force only grows on the
//     way down: it never ends the curve); the
//     contact with another sphere, once its root is squared away, a quartic.
#pragma once

#include <cmath>

#include "geometry/polynomial_roots.hpp"
#include "geometry/vec3.hpp"

namespace pourpack::detail {

inline Polynomial poly_mul(const Polynomial& p, const Polynomial& q) noexcept {
    Polynomial r;
    r.deg = p.deg + q.deg;
    for (int i = 0; i <= p.deg; ++i)
        for (int j = 0; j <= q.deg; ++j) r.c[i + j] += p.c[i] * q.c[j];
    return r;
}
inline Polynomial poly_add(const Polynomial& p, const Polynomial& q, double sq = 1.0) noexcept {
    Polynomial r;
    r.deg = std::max(p.deg, q.deg);
    for (int i = 0; i <= r.deg; ++i) r.c[i] = (i <= p.deg ? p.c[i] : 0.0) + sq * (i <= q.deg ? q.c[i] : 0.0);
    return r;
}
/// (K + A cos s + B sin s) (1 + t^2) as a polynomial in t = tan(s/2).
inline Polynomial trig_quadratic(double K, double A, double B) noexcept {
    Polynomial p;
    p.deg = 2;
    p.c[0] = K + A;
    p.c[1] = 2.0 * B;
    p.c[2] = K - A;
    return p;
}
inline Polynomial one_plus_t2() noexcept { return trig_quadratic(1.0, 0.0, 0.0); }

/// The wall's gap along the arc P(s) = C + rad (cos s e1 + sin s e2), as
/// (rw^2 - |P_xy - a|^2) (1 + t^2)^2: a quartic whose roots are the arc's
/// crossings of the cylinder rw.
inline Polynomial arc_wall_quartic(Vec3 C, double rad, Vec3 e1, Vec3 e2, double ax, double ay, double rw) noexcept {
    const double dx = C.x - ax, dy = C.y - ay;
    // P_xy - a = d + rad (cos s E1 + sin s E2); times (1 + t^2): x and y.
    const Polynomial px = trig_quadratic(dx, rad * e1.x, rad * e2.x);
    const Polynomial py = trig_quadratic(dy, rad * e1.y, rad * e2.y);
    const Polynomial w = one_plus_t2();
    const Polynomial ww = poly_mul(w, w);
    Polynomial q = poly_add(poly_mul(px, px), poly_mul(py, py));
    Polynomial r = ww;
    for (int k = 0; k <= r.deg; ++k) r.c[k] *= rw * rw;
    return poly_add(r, q, -1.0);
}

/// The roll of a sphere on one support (centre c, contact distance D)
/// against the wall: P(s) = (a + rw (cos s e0 + sin s f0), c_z + sqrt(D^2 - u(s)))
/// with u(s) = Ku + Au cos s + Bu sin s; f0 is chosen downhill (u grows).
struct WallCurve {
    double ax = 0, ay = 0, rw = 0;
    double e0x = 0, e0y = 0, f0x = 0, f0y = 0;
    Vec3 c{0, 0, 0};
    double D = 0;
    double Ku = 0, Au = 0, Bu = 0;
    double t_end = 0;
    bool equator = false;  ///< t_end is the support's equator (else the curve's lowest point)

    /// The curve through the centre p (on the wall, touching the support),
    /// heading along the horizontal direction dir (its sign along the wall
    /// when u is level there: a roll-off from the top).
    static WallCurve through(Vec3 p, Vec3 c, double D, double ax, double ay, double rw, Vec3 dir) noexcept {
        WallCurve k;
        k.ax = ax, k.ay = ay, k.rw = rw, k.c = c, k.D = D;
        const double ex = p.x - ax, ey = p.y - ay, e = std::hypot(ex, ey);
        k.e0x = e > 0.0 ? ex / e : 1.0;
        k.e0y = e > 0.0 ? ey / e : 0.0;
        k.f0x = -k.e0y, k.f0y = k.e0x;
        const double wx = ax - c.x, wy = ay - c.y;
        k.Ku = wx * wx + wy * wy + rw * rw;
        double we = wx * k.e0x + wy * k.e0y, wf = wx * k.f0x + wy * k.f0y;
        // Downhill: du/ds = 2 rw (w . f0) > 0; when level, along dir.
        const double side = wf != 0.0 ? wf : (dir.x * k.f0x + dir.y * k.f0y);
        if (side < 0.0) k.f0x = -k.f0x, k.f0y = -k.f0y, wf = -wf;
        k.Au = 2.0 * rw * we;
        k.Bu = 2.0 * rw * wf;
        return k;
    }
    double u_at(double t) const noexcept {
        const double q = 1.0 / (1.0 + t * t);
        return Ku + Au * (1.0 - t * t) * q + Bu * 2.0 * t * q;
    }
    Vec3 at(double t) const noexcept {
        const double q = 1.0 / (1.0 + t * t);
        const double cs = (1.0 - t * t) * q, sn = 2.0 * t * q;
        const double x = ax + rw * (cs * e0x + sn * f0x), y = ay + rw * (cs * e0y + sn * f0y);
        // u from the point itself: z then puts it on the support's sphere.
        const double dx = x - c.x, dy = y - c.y;
        return {x, y, c.z + std::sqrt(std::max(D * D - dx * dx - dy * dy, 0.0))};
    }
    /// P_xy - q_xy = (a - q_xy) + rw (cos s e0 + sin s f0): its square as
    /// K + A cos s + B sin s.
    void horizontal_distance2(double qx, double qy, double& K, double& A, double& B) const noexcept {
        const double gx = ax - qx, gy = ay - qy;
        K = gx * gx + gy * gy + rw * rw;
        A = 2.0 * rw * (gx * e0x + gy * e0y);
        B = 2.0 * rw * (gx * f0x + gy * f0y);
    }
    /// The quartic whose roots hold every t where |P(t) - q| = Dq: with
    /// Delta = c_z - q_z and S = sqrt(D^2 - u), |P - q|^2 - Dq^2 = L + 2 Delta S
    /// with L linear in cos s, sin s; (L^2 - 4 Delta^2 S^2) (1 + t^2)^2.
    Polynomial sphere_quartic(Vec3 q, double Dq) const noexcept {
        double Kv, Av, Bv;
        horizontal_distance2(q.x, q.y, Kv, Av, Bv);
        const double delta = c.z - q.z;
        const double KL = Kv + delta * delta + D * D - Ku - Dq * Dq;
        const Polynomial l = trig_quadratic(KL, Av - Au, Bv - Bu);
        const Polynomial m = trig_quadratic(D * D - Ku, -Au, -Bu);
        return poly_add(poly_mul(l, l), poly_mul(m, one_plus_t2()), -4.0 * delta * delta);
    }
};

/// Whether a sphere centred at p against the wall, touching a sphere of
/// centre c, sits at the lowest point of their curve (a valley: c on the far
/// side of the axis, in the vertical plane of p and the axis) or where the
/// curve is level (c on the axis), to within the length tol (contact distance
/// D: off the valley by an angle delta along the wall, the centre overlaps c
/// by rw |w| delta^2 / D at its height, so delta up to sqrt(tol D / (rw |w|))
/// is the valley within the tolerance; rounding leaves some 1e-8). There every
/// way along the wall climbs, out of c or into it: at second order, c and the
/// wall block the wall's horizontal tangent both ways (wall_tangent), which
/// lets a flat wall's impossible rest on one support hold. At the curve's
/// highest point (c on p's side) nothing is blocked.
inline bool wall_curve_valley(Vec3 p, Vec3 c, double ax, double ay, double tol, double D) noexcept {
    const double wx = ax - c.x, wy = ay - c.y, ex = p.x - ax, ey = p.y - ay;
    const double e = std::hypot(ex, ey), w = std::hypot(wx, wy);
    if (!(e > 0.0)) return false;
    // w . e >= 0 (the far side) and w . f = |w| sin(delta) = 0 (du/ds = 0:
    // level along the wall), the latter to second order.
    return wx * ex + wy * ey >= -tol * e && std::abs(wy * ex - wx * ey) <= e * std::sqrt(tol * D * w / e);
}
/// The wall's horizontal tangent at centre p.
inline Vec3 wall_tangent(Vec3 p, double ax, double ay) noexcept {
    const double ex = p.x - ax, ey = p.y - ay, e = std::hypot(ex, ey);
    return e > 0.0 ? Vec3{-ey / e, ex / e, 0.0} : Vec3{0.0, 1.0, 0.0};
}

}  // namespace pourpack::detail
