// The stepped sphere deposition, a reference for the exact sphere engine.
//
// One drop, from just above everything in the sphere's column (the highest
// top z_j + r_j of the spheres it could meet, or the floor, plus r + ds: the
// same as starting from the lid, without the wasted steps), repeats:
//
//  1. Gather the bodies touching the centre p (gap <= contact_tol_): spheres,
//     side walls (inward normals), floor. On the floor: rest.
//  2. Project gravity onto the cone of their normals (step_cone_projection).
//     Its active set S (positive multipliers) are the contacts the sphere
//     presses on: none while falling, one on a meridian, two on a circle.
//  3. |v| > kStill: move along v / |v|. Otherwise the sphere is balanced:
//     it rests when no horizontal direction h has n_i . h >= 0 for all its
//     contacts (held by >= 3, up strictly inside their cone); else it is an
//     exact balance (dead centre on a support, ...) and rolls off along a
//     free horizontal h drawn uniformly from `coins` (SPEC section 6 item 4).
//  4. The step: q(lambda) = resolve(p + lambda ds u), where resolve projects
//     the centre back onto the surfaces of S (|q - c_j| = r + r_j, or the
//     wall's plane) and out of any other touching body it entered
//     (Gauss-Newton on those gaps). The step is tried at lambda = 1/4, 1/2,
//     3/4, 1 (so a graze deeper than ~ds^2 / (32 D) is not skipped); a body
//     that did not touch p and overlaps q by more than overlap_tol_ blocks
//     it, and the step is backed off by bisection on lambda to exact contact.
//
// Accuracy: a fall, a meridian (in the vertical plane through both centres)
// and a circle are followed exactly up to rounding, and new contacts are
// found by bisection. What stepping adds is the release of a contact (a
// multiplier reaching zero, the support's equator) noticed up to one step
// late; there the constrained and the free motion share their direction, so
// the error is of second order in ds.
#include "deposition/sphere_stepped_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "geometry/vec3.hpp"

namespace pourpack::detail {

namespace {

// Vectors: geometry/vec3.hpp's Vec3 (+, -, s * v, dot, norm).
Vec3 from(const std::array<double, 3>& a) noexcept { return {a[0], a[1], a[2]}; }

/// Multipliers and n . v at or above -kProjTol count as non-negative.
constexpr double kProjTol = 1e-12;
/// |projected gravity| at or below this: gravity alone does not move the sphere.
constexpr double kStill = 1e-9;
/// A horizontal direction h is free when n . h >= -kFreeTol for every contact.
constexpr double kFreeTol = 1e-9;
constexpr int kSubsteps = 4;
constexpr int kResolveIterations = 50;
/// Consecutive steps that did not move the centre before the drop gives up.
constexpr int kMaxStuck = 8;

constexpr std::int32_t kWalls[5] = {wall_partner(Wall::Floor), wall_partner(Wall::Left), wall_partner(Wall::Right),
                                    wall_partner(Wall::Front), wall_partner(Wall::Back)};

/// Solves the symmetric k x k system G x = b (k <= 3) by Cramer's rule;
/// false when G is (nearly) singular relative to its diagonal.
bool solve_gram(int k, const double G[3][3], const double b[3], double x[3]) {
    if (k == 1) {
        if (!(G[0][0] > 0.0)) return false;
        x[0] = b[0] / G[0][0];
        return true;
    }
    if (k == 2) {
        const double det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
        if (!(det > 1e-14 * G[0][0] * G[1][1])) return false;
        x[0] = (b[0] * G[1][1] - G[0][1] * b[1]) / det;
        x[1] = (G[0][0] * b[1] - b[0] * G[1][0]) / det;
        return true;
    }
    auto det3 = [](const double M[3][3]) {
        return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    };
    const double det = det3(G);
    if (!(det > 1e-14 * G[0][0] * G[1][1] * G[2][2])) return false;
    for (int c = 0; c < 3; ++c) {
        double M[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M[i][j] = j == c ? b[i] : G[i][j];
        x[c] = det3(M) / det;
    }
    return true;
}

/// Free horizontal directions as arcs of angle [start, start + len] on the
/// circle.
struct Arc {
    double start, len;
};

double wrap(double a) noexcept {
    const double t = 2.0 * std::numbers::pi;
    a = std::fmod(a, t);
    return a < 0.0 ? a + t : a;
}

/// Intersection of the arc set `in` with arc `a` (both closed).
std::vector<Arc> intersect(const std::vector<Arc>& in, Arc a) {
    const double t = 2.0 * std::numbers::pi;
    std::vector<Arc> out;
    for (const Arc& b : in) {
        // In coordinates from b.start, b is [0, b.len]; a may wrap, so it is
        // [a0, a0 + a.len] or that shifted by -2 pi.
        const double a0 = wrap(a.start - b.start);
        for (double shift : {0.0, -t}) {
            const double lo = std::max(0.0, a0 + shift);
            const double hi = std::min(b.len, a0 + shift + a.len);
            if (lo <= hi) out.push_back({wrap(b.start + lo), hi - lo});
        }
    }
    return out;
}

}  // namespace

StepConeProjection step_cone_projection(const std::array<double, 3>* normals, int count) {
    const Vec3 g{0.0, 0.0, -1.0};
    auto valid = [&](Vec3 v) {
        for (int j = 0; j < count; ++j)
            if (dot(from(normals[j]), v) < -kProjTol) return false;
        return true;
    };
    StepConeProjection out;
    if (valid(g)) return out;  // free fall
    // Active sets of size 1, 2, 3, smallest first: lambda minimises
    // |g + N lambda|^2, i.e. (N^T N) lambda = -N^T g; the set is the answer
    // when lambda >= 0 and the resulting v is inside the cone.
    int idx[3];
    auto attempt = [&](int k) {
        double G[3][3] = {}, b[3] = {}, lam[3] = {};
        for (int i = 0; i < k; ++i) {
            const Vec3 ni = from(normals[idx[i]]);
            b[i] = -dot(ni, g);
            for (int j = 0; j < k; ++j) G[i][j] = dot(ni, from(normals[idx[j]]));
        }
        if (!solve_gram(k, G, b, lam)) return false;
        Vec3 v = g;
        for (int i = 0; i < k; ++i) {
            if (lam[i] < -kProjTol) return false;
            v = v + lam[i] * from(normals[idx[i]]);
        }
        if (!valid(v)) return false;
        out.v = {v.x, v.y, v.z};
        out.size = 0;
        for (int i = 0; i < k; ++i)
            if (lam[i] > kProjTol) {
                out.active[static_cast<std::size_t>(out.size)] = idx[i];
                out.lambda[static_cast<std::size_t>(out.size)] = lam[i];
                ++out.size;
            }
        return true;
    };
    for (idx[0] = 0; idx[0] < count; ++idx[0])
        if (attempt(1)) return out;
    for (idx[0] = 0; idx[0] < count; ++idx[0])
        for (idx[1] = idx[0] + 1; idx[1] < count; ++idx[1])
            if (attempt(2)) return out;
    for (idx[0] = 0; idx[0] < count; ++idx[0])
        for (idx[1] = idx[0] + 1; idx[1] < count; ++idx[1])
            for (idx[2] = idx[1] + 1; idx[2] < count; ++idx[2])
                if (attempt(3)) return out;
    out.v = {0.0, 0.0, 0.0};
    out.solved = false;
    return out;
}

SphereSteppedEngine::SphereSteppedEngine(const Container& box, double rmax, const DepositionOptions& options)
    : box_(box),
      rmax_(rmax),
      ds_(options.dy > 0.0 ? options.dy : 0.01 * options.radii.rmin()),
      contact_tol_(1e-9 * rmax),
      overlap_tol_(1e-12 * rmax) {
    if (!(rmax > 0.0) || !std::isfinite(rmax))
        throw std::invalid_argument("SphereSteppedEngine: rmax must be positive and finite");
    if (!(ds_ > 0.0) || !std::isfinite(ds_))
        throw std::invalid_argument("SphereSteppedEngine: the step ds must be positive and finite");
    if (!(box.width > 0.0) || !std::isfinite(box.width) || !(box.depth > 0.0) || !std::isfinite(box.depth))
        throw std::invalid_argument("SphereSteppedEngine: the box width and depth must be positive and finite");
    if (box.periodic) throw std::invalid_argument("SphereSteppedEngine: periodic boxes are not supported");
    if (options.neck != 0.0) throw std::invalid_argument("SphereSteppedEngine: set overlap (neck) is not supported");
    auto cells = [&](double extent) {
        const double n = std::floor(extent / (2.0 * rmax));
        return n >= 1.0 ? static_cast<int>(std::min(n, 1024.0)) : 1;
    };
    nx_ = cells(box.width);
    ny_ = cells(box.depth);
    cell_w_ = box.width / nx_;
    cell_d_ = box.depth / ny_;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
}

int SphereSteppedEngine::cell_x(double x) const noexcept {
    const double c = std::floor(x / cell_w_);
    if (!(c >= 0.0)) return 0;
    return c >= nx_ - 1 ? nx_ - 1 : static_cast<int>(c);
}

int SphereSteppedEngine::cell_y(double y) const noexcept {
    const double c = std::floor(y / cell_d_);
    if (!(c >= 0.0)) return 0;
    return c >= ny_ - 1 ? ny_ - 1 : static_cast<int>(c);
}

void SphereSteppedEngine::reserve(std::size_t n) {
    x_.reserve(n);
    y_.reserve(n);
    z_.reserve(n);
    r_.reserve(n);
}

void SphereSteppedEngine::insert(double x, double y, double z, double r) {
    const int id = static_cast<int>(x_.size());
    x_.push_back(x);
    y_.push_back(y);
    z_.push_back(z);
    r_.push_back(r);
    cells_[static_cast<std::size_t>(cell_y(y)) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cell_x(x))]
        .push_back(id);
}

/// The state of one drop.
struct SphereSteppedEngine::Walk {
    const SphereSteppedEngine& e;
    const double r;
    SplitMix64& coins;
    Vec3 p{0.0, 0.0, 0.0};
    std::vector<int> cand;      ///< spheres near the current step
    std::vector<int> touching;  ///< bodies touching p (spheres, walls as wall_partner)
    std::vector<int> active;    ///< the contacts the current step presses on (S)
    std::vector<int> held;      ///< resolve(): the surfaces it holds q on

    Walk(const SphereSteppedEngine& engine, double radius, SplitMix64& c) : e(engine), r(radius), coins(c) {}

    Vec3 centre(int j) const {
        const auto k = static_cast<std::size_t>(j);
        return {e.x_[k], e.y_[k], e.z_[k]};
    }
    double radius(int j) const { return e.r_[static_cast<std::size_t>(j)]; }

    /// Calls f(j) for every sphere in the columns meeting the square of
    /// half-side `reach` around (x, y).
    template <class F>
    void for_spheres(double x, double y, double reach, F f) const {
        const int x0 = e.cell_x(x - reach), x1 = e.cell_x(x + reach);
        const int y0 = e.cell_y(y - reach), y1 = e.cell_y(y + reach);
        for (int cy = y0; cy <= y1; ++cy)
            for (int cx = x0; cx <= x1; ++cx)
                for (int j : e.cells_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(e.nx_) +
                                      static_cast<std::size_t>(cx)])
                    f(j);
    }

    /// Spheres that a centre within `margin` of q could touch.
    void gather_candidates(Vec3 q, double margin) {
        cand.clear();
        for_spheres(q.x, q.y, r + e.rmax_ + margin, [&](int j) {
            const Vec3 d = q - centre(j);
            const double s = r + radius(j) + margin;
            if (std::abs(d.x) < s && std::abs(d.y) < s && std::abs(d.z) < s) cand.push_back(j);
        });
    }

    double gap(int id, Vec3 q) const {
        if (id >= 0) return norm(q - centre(id)) - (r + radius(id));
        switch (partner_wall(id)) {
            case Wall::Floor: return q.z - r;
            case Wall::Left: return q.x - r;
            case Wall::Right: return e.box_.width - q.x - r;
            case Wall::Front: return q.y - r;
            case Wall::Back: return e.box_.depth - q.y - r;
            case Wall::Lid: break;
        }
        return 0.0;
    }

    Vec3 normal(int id, Vec3 q) const {
        if (id >= 0) {
            const Vec3 d = q - centre(id);
            return (1.0 / norm(d)) * d;
        }
        return from(inward_normal(partner_wall(id), 3));
    }

    /// Moves q onto the surface gap(id, .) = 0 along its normal.
    void project(int id, Vec3& q) const {
        if (id >= 0) {
            const Vec3 c = centre(id);
            const Vec3 d = q - c;
            const double n = norm(d);
            if (n > 0.0) q = c + ((r + radius(id)) / n) * d;
            return;
        }
        switch (partner_wall(id)) {
            case Wall::Floor: q.z = r; break;
            case Wall::Left: q.x = r; break;
            case Wall::Right: q.x = e.box_.width - r; break;
            case Wall::Front: q.y = r; break;
            case Wall::Back: q.y = e.box_.depth - r; break;
            case Wall::Lid: break;
        }
    }

    bool is_touching(int id) const { return std::find(touching.begin(), touching.end(), id) != touching.end(); }

    /// Back onto the surfaces of the active contacts, and out of any other
    /// touching body it entered (which is then held too): Gauss-Newton on the
    /// held gaps (q += N mu with (N^T N) mu = -gaps), which converges
    /// quadratically even where two surfaces meet at a small angle (a sphere
    /// wedged between a support and a wall), where alternating projections
    /// would crawl.
    Vec3 resolve(Vec3 q) {
        held.assign(active.begin(), active.end());
        double previous = std::numeric_limits<double>::infinity();
        for (int it = 0; it < kResolveIterations; ++it) {
            for (int id : touching)
                if (std::find(held.begin(), held.end(), id) == held.end() && gap(id, q) < 0.0) held.push_back(id);
            if (held.empty()) break;
            double worst = 0.0;
            for (int id : held) worst = std::max(worst, std::abs(gap(id, q)));
            const double converged = 1e-15 * (e.rmax_ + std::abs(q.x) + std::abs(q.y) + std::abs(q.z));
            if (worst <= converged || (it > 4 && worst >= previous)) break;  // done, or at rounding level
            previous = worst;
            const int k = static_cast<int>(held.size());
            if (k == 1) {
                project(held[0], q);
                continue;
            }
            if (k <= 3) {
                Vec3 n[3];
                double G[3][3] = {}, b[3] = {}, mu[3] = {};
                for (int i = 0; i < k; ++i) {
                    n[i] = normal(held[static_cast<std::size_t>(i)], q);
                    b[i] = -gap(held[static_cast<std::size_t>(i)], q);
                }
                for (int i = 0; i < k; ++i)
                    for (int j = 0; j < k; ++j) G[i][j] = dot(n[i], n[j]);
                if (solve_gram(k, G, b, mu)) {
                    for (int i = 0; i < k; ++i) q = q + mu[i] * n[i];
                    continue;
                }
            }
            for (int id : held) project(id, q);  // degenerate or crowded: a sweep of projections
        }
        return q;
    }

    /// Whether a body that did not touch the start of the step overlaps q.
    bool blocked(Vec3 q) const {
        for (int id : kWalls)
            if (!is_touching(id) && gap(id, q) < -e.overlap_tol_) return true;
        for (int j : cand)
            if (!is_touching(j) && gap(j, q) < -e.overlap_tol_) return true;
        return false;
    }

    void gather_touching() {
        touching.clear();
        for (int id : kWalls)
            if (gap(id, p) <= e.contact_tol_) touching.push_back(id);
        for (int j : cand)
            if (gap(j, p) <= e.contact_tol_) touching.push_back(j);
    }

    /// The free horizontal directions at p, as arcs of angle.
    std::vector<Arc> free_directions() const {
        std::vector<Arc> arcs{{0.0, 2.0 * std::numbers::pi}};
        for (int id : touching) {
            const Vec3 n = normal(id, p);
            const double h = std::hypot(n.x, n.y);
            if (h <= 1e-12) continue;  // a vertical normal constrains no horizontal motion to first order
            // n . (cos t, sin t, 0) >= -kFreeTol: an arc around atan2(n.y, n.x).
            const double half = 0.5 * std::numbers::pi + std::asin(std::min(1.0, kFreeTol / h));
            arcs = intersect(arcs, {wrap(std::atan2(n.y, n.x) - half), 2.0 * half});
            if (arcs.empty()) break;
        }
        return arcs;
    }

    /// A horizontal unit direction drawn uniformly from the free arcs (the
    /// midpoint of one of them, chosen uniformly, when they are all points).
    Vec3 draw_direction(const std::vector<Arc>& arcs) {
        const double u = coins.uniform();
        double total = 0.0;
        for (const Arc& a : arcs) total += a.len;
        double angle = arcs.front().start + 0.5 * arcs.front().len;
        if (total > 1e-6) {
            double s = u * total;
            for (const Arc& a : arcs) {
                angle = a.start + std::min(s, a.len);
                if (s <= a.len) break;
                s -= a.len;
            }
        } else {
            const auto k = std::min(arcs.size() - 1, static_cast<std::size_t>(u * static_cast<double>(arcs.size())));
            angle = arcs[k].start + 0.5 * arcs[k].len;
        }
        return {std::cos(angle), std::sin(angle), 0.0};
    }

    /// Walls and floor touched at the end are set exactly, unless that pushes
    /// the sphere into another sphere.
    void snap() {
        Vec3 q = p;
        for (int id : touching)
            if (id < 0 && std::abs(gap(id, q)) <= 4.0 * e.overlap_tol_) project(id, q);
        for (int j : cand)
            if (gap(j, q) < -e.overlap_tol_ && gap(j, p) >= -e.overlap_tol_) return;
        p = q;
    }

    SpherePlacement run(double x0, double y0) {
        double top = 0.0;
        for_spheres(x0, y0, r + e.rmax_, [&](int j) {
            const Vec3 c = centre(j);
            if (std::hypot(c.x - x0, c.y - y0) < r + radius(j)) top = std::max(top, c.z + radius(j));
        });
        p = {x0, y0, top + r + e.ds_};

        SpherePlacement out{x0, y0, p.z, false, 0, 0};
        std::vector<int> last_active{-1000};  // differs from every real set: the first step is an event
        std::vector<std::array<double, 3>> normals;
        int stuck = 0;
        for (std::uint64_t steps = 0;; ++steps) {
            gather_candidates(p, 2.0 * e.ds_ + e.contact_tol_);
            gather_touching();
            if (is_touching(kFloorPartner)) break;
            normals.clear();
            for (int id : touching) {
                const Vec3 n = normal(id, p);
                normals.push_back({n.x, n.y, n.z});
            }
            const StepConeProjection proj = step_cone_projection(normals.data(), static_cast<int>(normals.size()));
            active.clear();
            for (int i = 0; i < proj.size; ++i)
                active.push_back(touching[static_cast<std::size_t>(proj.active[static_cast<std::size_t>(i)])]);
            const Vec3 v = from(proj.v);
            const double speed = norm(v);
            Vec3 u;
            if (speed > kStill) {
                u = (1.0 / speed) * v;
            } else {
                const std::vector<Arc> arcs = free_directions();
                if (arcs.empty()) break;  // held: rest
                if (++out.balances > kMaxBalances) {
                    out.locked = true;
                    break;
                }
                u = draw_direction(arcs);
            }
            std::sort(active.begin(), active.end());
            if (active != last_active) {
                ++out.events;
                last_active = active;
            }
            if (steps >= kMaxSteps) {
                out.locked = true;
                break;
            }

            // The step, tried at kSubsteps points, then bisected to the first
            // contact with a body that p did not touch.
            auto at = [&](double lambda) { return resolve(p + (lambda * e.ds_) * u); };
            double lo = 0.0, hi = -1.0;
            Vec3 next = p;
            for (int s = 1; s <= kSubsteps; ++s) {
                const double lambda = static_cast<double>(s) / kSubsteps;
                const Vec3 q = at(lambda);
                if (blocked(q)) {
                    hi = lambda;
                    break;
                }
                lo = lambda;
                next = q;
            }
            if (hi > 0.0) {
                for (int i = 0; i < kContactBisections; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    if (mid == lo || mid == hi) break;
                    const Vec3 q = at(mid);
                    if (blocked(q)) {
                        hi = mid;
                    } else {
                        lo = mid;
                        next = q;
                    }
                }
            }
            if (next.x == p.x && next.y == p.y && next.z == p.z) {
                if (++stuck >= kMaxStuck) {
                    out.locked = true;
                    break;
                }
            } else {
                stuck = 0;
            }
            p = next;
        }
        snap();
        out.x = p.x;
        out.y = p.y;
        out.z = p.z;
        return out;
    }
};

SpherePlacement SphereSteppedEngine::drop(double r, double x0, double y0, SplitMix64& coins) const {
    Walk w(*this, r, coins);
    return w.run(x0, y0);
}

}  // namespace pourpack::detail
