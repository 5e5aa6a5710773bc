// The paper's stepped deposition, a reference for the exact engine.
//
// One drop is a sequence of segments, each a vertical fall or a roll around
// one pivot disc:
//
//  * Fall: y decreases by dy per step. The paper starts every disc at y = H;
//    here it starts at (highest top y_j + r_j of the discs it could meet, i.e.
//    with |x_j - x0| < r + r_j, or 0) + r + dy, just above everything in its
//    column. Nothing above that height can be met, so the result is the same
//    as starting from the lid, without the wasted steps. A step below the
//    floor is clamped to y = r.
//  * Roll around pivot p on the circle of radius D = r + r_p, by angle steps
//    dy / D, in the direction that lowers the centre (to larger x when
//    x > x_p). It ends at the pivot's centre height, exactly at
//    (x_p +- D, y_p), where the disc detaches and falls again.
//  * A step that makes the disc overlap a disc, a side wall or the floor is
//    backed off by bisection (60 halvings, i.e. to full double precision)
//    between the last free and the blocked position; so a segment ends in
//    exact contact with the first obstacle met. Walls and floor are then set
//    exactly (x = r, x = L - r, y = r).
//
// After each segment all contacts within contact_tol_ are gathered (discs,
// side walls with their inward normals, floor). On the floor, or when the
// stability rule of geometry/support.hpp holds for the contact normals, the
// disc is at rest. Otherwise it continues with the first free motion among:
// a roll around a disc it just met, a roll around an older contact (its
// previous pivot), a vertical fall (when no contact is below its centre). A
// roll around contact k is free when k is below the centre and the roll does
// not move the centre towards any other contact (to first order); a disc
// exactly on top of k (|n_x| <= 1e-12) picks its side with a coin. (With
// two contacts at most one of these motions is free, so the order only
// matters in degenerate cases.) A motion that did not move the disc is not
// tried again from the same place; when none is left, or after kMaxSegments
// segments or kMaxSteps steps, the disc stays where it is with locked = true.
//
// Obstacles block a step only when they overlap by more than overlap_tol_
// (1e-12 * rmax), so a contact that the disc is leaving (its old pivot at the
// detachment point, a disc it rolls away from) never blocks it by rounding.
#include "deposition/stepped_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/support.hpp"

namespace pourpack::detail {

/// A contact of the dropped disc (outside the anonymous namespace: a field of
/// SteppedEngine::Walk).
struct SteppedContact {
    int id;  ///< disc index, or a wall (wall_partner, wall.hpp)
    Normal n;
};

namespace {

/// A motion is "towards" a contact when the centre's velocity has a component
/// below -kApproachTol along the contact normal.
constexpr double kApproachTol = 1e-12;
/// |n_x| at or below this: the disc is exactly on top of its pivot.
constexpr double kOnTopTol = 1e-12;
/// Tolerance of the stability rule (a, b >= -tol in up_in_cone).
constexpr double kStableConeTol = 1e-12;

enum class MotionKind { Fall, Roll, None };

struct Motion {
    MotionKind kind = MotionKind::Fall;
    int pivot = -1;
    int dir = 0;  ///< +1: clockwise (towards larger x), -1: counterclockwise
    bool operator==(const Motion&) const = default;
};

/// Bisection between a free parameter `lo` and a blocked `hi`; returns the
/// last free parameter.
template <class Blocked>
double bisect(double lo, double hi, Blocked blocked) {
    for (int i = 0; i < kContactBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        if (blocked(mid))
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

}  // namespace

SteppedEngine::SteppedEngine(const Container& box, double rmax, const DepositionOptions& options)
    : box_(box),
      rmax_(rmax),
      dy_(options.dy > 0.0 ? options.dy : 0.01 * options.radii.rmin()),
      contact_tol_(1e-9 * rmax),
      overlap_tol_(1e-12 * rmax) {
    if (!(rmax > 0.0) || !std::isfinite(rmax))
        throw std::invalid_argument("SteppedEngine: rmax must be positive and finite");
    if (!(dy_ > 0.0) || !std::isfinite(dy_))
        throw std::invalid_argument("SteppedEngine: the step dy must be positive and finite");
    if (!(box.width > 0.0) || !std::isfinite(box.width))
        throw std::invalid_argument("SteppedEngine: the box width must be positive and finite");
    const double n = std::floor(box.width / (2.0 * rmax));
    nbins_ = n >= 1.0 ? static_cast<int>(std::min(n, 1e6)) : 1;
    bin_width_ = box.width / nbins_;
    bins_.resize(static_cast<std::size_t>(nbins_));
}

int SteppedEngine::bin_of(double x) const noexcept {
    const double b = std::floor(x / bin_width_);
    if (!(b >= 0.0)) return 0;
    if (b >= nbins_ - 1) return nbins_ - 1;
    return static_cast<int>(b);
}

void SteppedEngine::reserve(std::size_t n) {
    x_.reserve(n);
    y_.reserve(n);
    r_.reserve(n);
}

void SteppedEngine::insert(double x, double y, double r) {
    const int id = static_cast<int>(x_.size());
    x_.push_back(x);
    y_.push_back(y);
    r_.push_back(r);
    bins_[static_cast<std::size_t>(bin_of(x))].push_back(id);
}

/// The state of one drop.
struct SteppedEngine::Walk {
    const SteppedEngine& e;
    const double r;
    SplitMix64& coins;
    double x = 0.0;
    double y = 0.0;
    std::uint64_t steps = 0;
    std::vector<SteppedContact> contacts;
    std::vector<int> previous;  ///< discs touched before the last segment
    std::vector<int> cand;      ///< obstacles of the current segment

    Walk(const SteppedEngine& engine, double radius, SplitMix64& c) : e(engine), r(radius), coins(c) {}

    /// Calls f(j) for every disc whose bin meets [xlo, xhi].
    template <class F>
    void for_discs(double xlo, double xhi, F f) const {
        const int b0 = e.bin_of(xlo);
        const int b1 = e.bin_of(xhi);
        for (int b = b0; b <= b1; ++b)
            for (int j : e.bins_[static_cast<std::size_t>(b)]) f(j);
    }

    /// True when the disc at (px, py) overlaps a candidate obstacle by more
    /// than the overlap tolerance (discs only).
    bool hits_disc(double px, double py) const {
        for (int j : cand) {
            const double dx = px - e.x_[j];
            const double dy = py - e.y_[j];
            const double s = r + e.r_[j] - e.overlap_tol_;
            if (dx * dx + dy * dy < s * s) return true;
        }
        return false;
    }

    /// Same, with the side walls and the floor.
    bool blocked(double px, double py) const {
        const double t = e.overlap_tol_;
        if (px - r < -t || e.box_.width - px - r < -t || py - r < -t) return true;
        return hits_disc(px, py);
    }

    /// After a bisection: walls and floor the disc touches are set exactly,
    /// unless that would push it into a disc.
    void snap() {
        const double t = 2.0 * e.overlap_tol_;
        double sx = x, sy = y;
        if (std::abs(sx - r) <= t) sx = r;
        if (std::abs(e.box_.width - sx - r) <= t) sx = e.box_.width - r;
        if (std::abs(sy - r) <= t) sy = r;
        if ((sx != x || sy != y) && !hits_disc(sx, sy)) {
            x = sx;
            y = sy;
        }
    }

    void fall() {
        cand.clear();
        for_discs(x - r - e.rmax_, x + r + e.rmax_, [&](int j) {
            if (std::abs(e.x_[j] - x) < r + e.r_[j] && e.y_[j] < y) cand.push_back(j);
        });
        for (;;) {
            ++steps;
            double ny = y - e.dy_;
            bool floor = false;
            if (ny <= r) {
                ny = r;
                floor = true;
            }
            if (hits_disc(x, ny)) {
                const double fx = x;
                y = bisect(y, ny, [&](double t) { return hits_disc(fx, t); });
                snap();
                return;
            }
            y = ny;
            if (floor || steps > kMaxSteps) return;
        }
    }

    void roll(int k, int dir) {
        const double xk = e.x_[k], yk = e.y_[k];
        const double D = r + e.r_[k];
        const double phi0 = std::atan2(y - yk, x - xk);
        const double dth = e.dy_ / D;
        cand.clear();
        for_discs(xk - D - r - e.rmax_, xk + D + r + e.rmax_, [&](int j) {
            if (j == k) return;
            const double dx = e.x_[j] - xk, dy = e.y_[j] - yk;
            const double reach = D + r + e.r_[j];
            if (dx * dx + dy * dy < reach * reach && e.y_[j] + e.r_[j] + r > yk) cand.push_back(j);
        });
        auto at = [&](double phi, double& px, double& py) {
            px = xk + D * std::cos(phi);
            py = yk + D * std::sin(phi);
        };
        double prev = phi0;
        for (std::uint64_t i = 1;; ++i) {
            ++steps;
            double phi = phi0 - static_cast<double>(dir) * static_cast<double>(i) * dth;
            bool last = false;
            if (dir > 0 && phi <= 0.0) {
                phi = 0.0;
                last = true;
            } else if (dir < 0 && phi >= std::numbers::pi) {
                phi = std::numbers::pi;
                last = true;
            }
            double px, py;
            if (last) {
                px = xk + dir * D;  // exactly at the pivot's height
                py = yk;
            } else {
                at(phi, px, py);
            }
            if (blocked(px, py)) {
                const double lo = bisect(prev, phi, [&](double t) {
                    double qx, qy;
                    at(t, qx, qy);
                    return blocked(qx, qy);
                });
                if (lo != phi0) {  // else it did not move: keep the exact start
                    at(lo, x, y);
                    snap();
                }
                return;
            }
            prev = phi;
            if (last || steps > kMaxSteps) {
                x = px;
                y = py;
                return;
            }
        }
    }

    /// Contacts of the disc where it is now.
    void gather() {
        contacts.clear();
        const double tol = e.contact_tol_;
        for_discs(x - r - e.rmax_ - tol, x + r + e.rmax_ + tol, [&](int j) {
            const double dx = x - e.x_[j], dy = y - e.y_[j];
            const double s = r + e.r_[j] + tol;
            const double d2 = dx * dx + dy * dy;
            if (d2 <= s * s && d2 > 0.0) {
                const double d = std::sqrt(d2);
                contacts.push_back({j, {dx / d, dy / d}});
            }
        });
        for (const Wall w : {Wall::Left, Wall::Right, Wall::Floor})
            if (e.box_.gap(w, x, y, r) <= tol) {
                const auto n = inward_normal(w, 2);
                contacts.push_back({wall_partner(w), {n[0], n[1]}});
            }
    }

    bool on_floor() const {
        return std::any_of(contacts.begin(), contacts.end(), [](const SteppedContact& c) { return c.id == kFloorPartner; });
    }

    bool at_rest() const {
        if (on_floor()) return true;
        std::vector<Normal> normals;
        normals.reserve(contacts.size());
        for (const SteppedContact& c : contacts) normals.push_back(c.n);
        return is_supported(normals.data(), normals.size(), kStableConeTol);
    }

    /// Whether rolling around contacts[ci] in direction dir moves the centre
    /// towards no other contact.
    bool roll_is_free(std::size_t ci, int dir) const {
        const Normal n = contacts[ci].n;
        if (!(n.y > kApproachTol)) return false;  // not below the centre: no roll
        const double tx = dir * n.y, ty = -dir * n.x;
        for (std::size_t j = 0; j < contacts.size(); ++j) {
            if (j == ci) continue;
            if (tx * contacts[j].n.x + ty * contacts[j].n.y < -kApproachTol) return false;
        }
        return true;
    }

    bool fall_is_free() const {
        return std::all_of(contacts.begin(), contacts.end(),
                           [](const SteppedContact& c) { return c.n.y <= kApproachTol; });
    }

    /// The next motion from the current contacts, skipping `banned` ones
    /// (motions that were just tried here and did not move the disc).
    Motion choose(const std::vector<Motion>& banned) {
        auto allowed = [&](const Motion& m) {
            return std::find(banned.begin(), banned.end(), m) == banned.end();
        };
        // Discs just met first, then older contacts.
        std::vector<std::size_t> order;
        for (int pass = 0; pass < 2; ++pass) {
            for (std::size_t i = 0; i < contacts.size(); ++i) {
                if (contacts[i].id < 0) continue;
                const bool old =
                    std::find(previous.begin(), previous.end(), contacts[i].id) != previous.end();
                if (old == (pass == 1)) order.push_back(i);
            }
        }
        for (std::size_t ci : order) {
            const Normal n = contacts[ci].n;
            if (!(n.y > kApproachTol)) continue;
            int dir;
            bool either = false;
            if (std::abs(n.x) <= kOnTopTol) {
                dir = coins.coin() ? 1 : -1;
                either = true;
            } else {
                dir = n.x > 0.0 ? 1 : -1;
            }
            for (int attempt = 0; attempt < (either ? 2 : 1); ++attempt) {
                const int d = attempt == 0 ? dir : -dir;
                const Motion m{MotionKind::Roll, contacts[ci].id, d};
                if (allowed(m) && roll_is_free(ci, d)) return m;
            }
        }
        const Motion f{MotionKind::Fall, -1, 0};
        if (allowed(f) && fall_is_free()) return f;
        return {MotionKind::None, -1, 0};
    }

    Placement run(double x0) {
        x = x0;
        double top = 0.0;
        for_discs(x - r - e.rmax_, x + r + e.rmax_, [&](int j) {
            if (std::abs(e.x_[j] - x) < r + e.r_[j]) top = std::max(top, e.y_[j] + e.r_[j]);
        });
        y = top + r + e.dy_;

        Motion m{MotionKind::Fall, -1, 0};
        std::vector<Motion> banned;
        std::uint32_t segments = 0;
        for (;;) {
            if (segments >= kMaxSegments || steps > kMaxSteps) return {x, y, true, segments};
            ++segments;
            previous.clear();
            for (const SteppedContact& c : contacts)
                if (c.id >= 0) previous.push_back(c.id);
            const double ox = x, oy = y;
            if (m.kind == MotionKind::Fall)
                fall();
            else
                roll(m.pivot, m.dir);
            gather();
            if (at_rest()) return {x, y, false, segments};
            // A motion that did not move the disc is not tried again here.
            if (x == ox && y == oy)
                banned.push_back(m);
            else
                banned.clear();
            m = choose(banned);
            if (m.kind == MotionKind::None) return {x, y, true, segments};
        }
    }
};

Placement SteppedEngine::drop(double r, double x0, SplitMix64& coins) const {
    Walk w(*this, r, coins);
    return w.run(x0);
}

}  // namespace pourpack::detail
