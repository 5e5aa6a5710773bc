// The per-particle and per-pair checks of validate (validate.hpp), shared by
// the in-memory checker (validate.cpp) and the streamed one
// (validate_streamed.cpp), so that both give the same report: the same
// thresholds, the same rounding bands, the same texts. Private to src/.
#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "deposition/sphere_engine.hpp"
#include "geometry/sphere_support.hpp"
#include "geometry/support.hpp"
#include "geometry/vec3.hpp"
#include "io/number_text.hpp"
#include "pourpack/container.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/validate.hpp"

namespace pourpack::detail::validation {

inline constexpr std::size_t kMaxExamples = 10;
/// Pairs whose distance is this many rounding units (relative to the size of
/// the numbers involved) from the contact threshold may be listed or not:
/// whether a computed sqrt lands on one side or the other of r_i + r_j + eps
/// depends on the formula, not on the packing.
inline constexpr double kBandUlps = 8.0 * DBL_EPSILON;
/// Tolerance of the 2D cone test for stability (two normals).
inline constexpr double kConeTol = 1e-9;
/// Tolerance of the 3D cone test: the sphere engine's own (dimensionless), so
/// that "strictly inside the cone" means the same to both (SPEC section 6,
/// item 4).
inline constexpr double kConeTol3d = detail::SphereEngine::kEps;
/// At most this many support normals go into the 3D cone test (it is cubic
/// in their number); a sphere of a sane packing has a dozen. Beyond that (a
/// heap of overlaps) the most upward ones are kept.
inline constexpr std::size_t kMaxNormals3d = 64;

inline constexpr const char* kAxisName[3] = {"x", "y", "z"};

inline std::string num(double v) { return pourpack::detail::text_10g(v); }

inline const char* particle_noun(int dimension) { return dimension == 3 ? "sphere" : "disc"; }
inline const char* particles_noun(int dimension) { return dimension == 3 ? "spheres" : "discs"; }

/// "disc 5", 0-based index i.
inline std::string particle_name(int dimension, std::size_t i) {
    return std::string(particle_noun(dimension)) + " " + std::to_string(i + 1);
}
/// "disc 5 (x=1, y=2, r=0.5)".
inline std::string particle_desc(int dimension, std::size_t i, const double* c, double r) {
    std::string s = particle_name(dimension, i) + " (";
    for (int a = 0; a < dimension; ++a) s += std::string(kAxisName[a]) + "=" + num(c[a]) + ", ";
    return s + "r=" + num(r) + ")";
}
/// A node of the matrix: a particle, a wall, or (out of range) its number.
inline std::string node_name(int dimension, std::uint64_t v, std::size_t n) {
    if (v < n) return particle_name(dimension, static_cast<std::size_t>(v));
    if (v < n + static_cast<std::size_t>(wall_count(dimension)))
        return std::string(wall_name(wall_at(static_cast<int>(v - n), dimension))) + " wall";
    return "node " + std::to_string(v + 1);
}

class CheckBuilder {
public:
    explicit CheckBuilder(std::string name) { check_.name = std::move(name); }
    /// Counts a failure; `describe()` gives its example, called only while
    /// fewer than kMaxExamples are kept.
    template <class Describe>
    void fail(Describe&& describe) {
        ++check_.failures;
        if (check_.examples.size() < kMaxExamples) check_.examples.push_back(describe());
    }
    ValidationReport::Check& get() noexcept { return check_; }

private:
    ValidationReport::Check check_;
};

/// An edge as one sortable number: (row, col) order.
constexpr std::uint64_t key_of(std::uint64_t row, std::uint64_t col) noexcept { return (row << 32) | col; }
constexpr Edge edge_of(std::uint64_t key) noexcept {
    return Edge{static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xffffffffu)};
}

/// The displacement b - a along axis `axis`: the minimum image on a periodic
/// axis.
inline double displacement(const Container& box, int axis, double a, double b) noexcept {
    return box.wraps(axis) && std::isfinite(box.extent(axis)) ? box.min_image(axis, b - a) : b - a;
}

/// The displacement from centre a to centre b, and its length.
template <int D>
double delta(const Container& box, const double* a, const double* b, double* d) noexcept {
    double s = 0.0;
    for (int ax = 0; ax < D; ++ax) {
        d[ax] = displacement(box, ax, a[ax], b[ax]);
        s += d[ax] * d[ax];
    }
    return std::sqrt(s);
}

/// The thresholds of one packing's checks.
struct Reach {
    double eps = 0.0;
    double tol = 0.0;            ///< tolerance * Rmax
    double support_reach = 0.0;  ///< a support within this gap holds the particle
    double box_scale = 0.0;      ///< size of the numbers in a wall gap, for the rounding band
    /// Every pair that can be a contact (within rho_i + rho_j + eps, plus
    /// rounding) or a support (within rho_i + rho_j + eps + tol) is closer
    /// than this along every axis; the generous factor absorbs the rounding
    /// of a cell index.
    double window = 0.0;
};
inline Reach reach_of(const Container& box, int dimension, const ValidationOptions& options, double rmax) {
    Reach t;
    t.eps = options.eps;
    t.tol = options.tolerance * rmax;
    t.support_reach = t.eps + t.tol;
    t.box_scale = (std::isfinite(box.width) ? std::fabs(box.width) : 0.0) +
                  (box.has_lid() && std::isfinite(box.height) ? std::fabs(box.height) : 0.0);
    if (dimension == 3) t.box_scale += std::isfinite(box.depth) ? std::fabs(box.depth) : 0.0;
    t.window = (2.0 * rmax + std::max(t.eps, 0.0) + std::max(t.tol, 0.0)) * 1.01 + kBandUlps * (t.box_scale + rmax);
    return t;
}

/// Whether a computed gap or distance is within the contact threshold.
enum class Contact { None, Definite, Ambiguous };

/// The pair (a, b), a placed before b, at contact radii rho_a + rho_b = s.
struct PairTest {
    double d;        ///< distance (minimum image)
    bool overlap;    ///< closer than s - tol (depth s - d)
    Contact contact;
    bool support;    ///< a holds b up (within s + support_reach, d > 0)
};
template <int D>
PairTest pair_test(const Container& box, const double* a, const double* b, double s, const Reach& t) noexcept {
    double dv[D];
    PairTest p;
    p.d = delta<D>(box, a, b, dv);
    p.overlap = p.d < s - t.tol;
    double scale = 0.0;
    for (int ax = 0; ax < D; ++ax) scale = std::max({scale, std::fabs(a[ax]), std::fabs(b[ax])});
    const double band = kBandUlps * (scale + s + std::fabs(t.eps));
    const double threshold = s + t.eps;
    p.contact = p.d <= threshold - band ? Contact::Definite : p.d <= threshold + band ? Contact::Ambiguous : Contact::None;
    p.support = p.d <= s + t.support_reach && p.d > 0.0;
    return p;
}

/// The walls of particle (c, r) that it may touch: calls
/// wall(w, node offset, gap, contact, within support reach) for each wall the
/// box has (not a wrapping side, not an open top), and inside_fail(message
/// after the particle's description) for each containment failure, in the
/// order of validate's report.
template <int D, class InsideFail, class OnWall>
void wall_tests(const Container& box, const double* c, double r, const Reach& t, InsideFail&& inside_fail,
                OnWall&& on_wall) {
    double scale = t.box_scale;
    for (int a = 0; a < D; ++a) scale = std::max(scale, std::fabs(c[a]));
    const double band = kBandUlps * (scale + r + std::fabs(t.eps));
    // A periodic axis has no walls: the centre lies in [0, L).
    for (int a = 0; a < D; ++a) {
        if (!box.wraps(a)) continue;
        const double L = box.extent(a);
        if (!(c[a] >= 0.0 && c[a] < L))
            inside_fail([&] {
                return " has its centre outside [0, " + num(L) + ") along the periodic " + kAxisName[a] + " axis";
            });
    }
    for (Wall w : box.walls()) {
        if (w == Wall::Lid && !box.has_lid()) continue;
        if (!box.has_wall(w)) continue;
        const double g = box.gap(w, c, r);
        if (!(g >= -t.tol)) inside_fail([&] { return " crosses the " + std::string(box.name_of(w)) + " wall by " + num(-g); });
        const Contact k = g <= t.eps - band ? Contact::Definite : g <= t.eps + band ? Contact::Ambiguous : Contact::None;
        on_wall(w, box.offset(w), g, k, g <= t.support_reach);
    }
}

/// Kolmogorov-Smirnov statistic of `sorted` against a continuous CDF, the
/// ranks counted from `first` of `total` (the whole sample: 0, its size).
inline double ks_statistic(const double* sorted, std::size_t count, std::size_t first, std::size_t total,
                           const RadiusDistribution& dist) {
    const double n = static_cast<double>(total);
    double d = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = first + k;
        const double f = dist.cdf(sorted[k]);
        d = std::max(d, std::max(f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f));
    }
    return d;
}

/// Whether these support normals (partner -> centre, unit) hold the particle
/// at rest under gravity, with rolling friction of cosine `cos_rolling`
/// (detail::rolling_cosine, computed once per check; above 1: none); the
/// floor is the caller's.
inline bool held_up(const std::vector<std::array<double, 3>>& normals, int dimension, double cos_rolling) {
    const bool rolling = cos_rolling <= 1.0;
    if (dimension == 3) {
        std::vector<detail::Vec3> v;
        v.reserve(normals.size());
        for (const auto& n : normals) v.push_back(detail::Vec3{n[0], n[1], n[2]});
        if (v.size() > kMaxNormals3d) {
            std::partial_sort(v.begin(), v.begin() + kMaxNormals3d, v.end(),
                              [](const detail::Vec3& a, const detail::Vec3& b) { return a.z > b.z; });
            v.resize(kMaxNormals3d);
        }
        return detail::is_supported_3d(v.data(), static_cast<int>(v.size()), kConeTol3d) ||
               (rolling &&
                detail::within_rolling_angle_3d(v.data(), static_cast<int>(v.size()), cos_rolling, kConeTol));
    }
    std::vector<detail::Normal> v;
    v.reserve(normals.size());
    for (const auto& n : normals) v.push_back(detail::Normal{n[0], n[1]});
    return detail::is_supported(v.data(), v.size(), kConeTol) ||
           (rolling && detail::within_rolling_angle(v.data(), v.size(), cos_rolling, kConeTol));
}

/// Cylinder (issue 16): a sphere centred at c against the curved wall, at the
/// lowest point of the curve it shares with a sphere it touches (or where that
/// curve is level), cannot move along the wall either way without climbing
/// (geometry/cylinder_wall.hpp): the wall's tangent and its opposite join its
/// normals for the cone test. So a sphere rests on one support at a valley,
/// which a flat wall never allows. normals[k] and centres[k]: each contact's
/// normal and its partner's centre (walls: unused); `wall`: the index of the
/// cylinder's normal, or -1.
inline bool held_in_cylinder_valley(const Container& box, const double* c,
                                    const std::vector<std::array<double, 3>>& normals,
                                    const std::vector<std::array<double, 3>>& centres, int wall, double cos_rolling) {
    if (!box.cylinder || wall < 0) return false;
    const detail::Vec3 p{c[0], c[1], c[2]};
    for (std::size_t k = 0; k < normals.size(); ++k) {
        if (static_cast<int>(k) == wall || k >= centres.size()) continue;
        const auto& q = centres[k];
        const double reach = std::hypot(c[0] - q[0], c[1] - q[1], c[2] - q[2]);
        // (Ten times the engine's tolerance, relative to the contact: no stricter.)
        if (!detail::wall_curve_valley(p, {q[0], q[1], q[2]}, box.cyl_radius, box.cyl_radius, 10.0 * kConeTol3d * reach,
                                       reach))
            continue;
        std::vector<std::array<double, 3>> more = normals;
        const detail::Vec3 t = detail::wall_tangent(p, box.cyl_radius, box.cyl_radius);
        more.push_back({t.x, t.y, t.z});
        more.push_back({-t.x, -t.y, -t.z});
        return held_up(more, 3, cos_rolling);
    }
    return false;
}

/// The support normal of particle (centre c) on an earlier particle at `o`,
/// or on a side wall.
template <int D>
std::array<double, 3> support_normal(const Container& box, const double* o, const double* c) noexcept {
    double dv[D];
    const double d = delta<D>(box, o, c, dv);  // from the support towards the centre; d > 0
    std::array<double, 3> nn{0.0, 0.0, 0.0};
    for (int ax = 0; ax < D; ++ax) nn[static_cast<std::size_t>(ax)] = dv[ax] / d;
    return nn;
}

/// The example of a particle that nothing holds up; `others` (its supports'
/// nodes) sorted.
inline std::string unstable_text(int dimension, const std::string& desc, const std::uint32_t* others, std::size_t count,
                                 std::size_t n) {
    std::string msg = desc + " is not held up by the floor, a side wall or earlier " + particles_noun(dimension);
    if (count == 0) return msg + " (no earlier " + particle_noun(dimension) + " or side wall touches it)";
    msg += " (earlier contacts: ";
    for (std::size_t t = 0; t < count; ++t) {
        if (t > 0) msg += ", ";
        msg += node_name(dimension, others[t], n);
    }
    return msg + ")";
}

inline std::string missing_text(const std::string& where, double gap, double eps) {
    return "missing contact " + where + " (gap " + num(gap) + " <= eps " + num(eps) + ")";
}
inline std::string extra_text(const std::string& where, double gap, double eps) {
    return "extra contact " + where + " (gap " + num(gap) + " > eps " + num(eps) + ")";
}

/// The "matrix" check from its counts and first examples of each kind.
inline void matrix_check(ValidationReport::Check& check, std::size_t missing, std::size_t extra,
                         std::size_t malformed_count, std::size_t duplicates, const std::vector<std::string>& missing_ex,
                         const std::vector<std::string>& extra_ex, const std::vector<std::string>& malformed) {
    check.failures = missing + extra + malformed_count + duplicates;
    if (check.failures == 0) return;
    std::string summary = "differs from the geometry: " + std::to_string(missing) + " missing, " +
                          std::to_string(extra) + " extra";
    if (malformed_count) summary += ", " + std::to_string(malformed_count) + " malformed entries";
    if (duplicates) summary += ", " + std::to_string(duplicates) + " duplicate entries";
    check.examples.push_back(summary);
    // Share the remaining room fairly between the kinds.
    const std::vector<std::string>* kinds[3] = {&missing_ex, &extra_ex, &malformed};
    std::size_t taken[3] = {0, 0, 0};
    bool progress = true;
    while (check.examples.size() < kMaxExamples && progress) {
        progress = false;
        for (int kind = 0; kind < 3 && check.examples.size() < kMaxExamples; ++kind) {
            if (taken[kind] < kinds[kind]->size()) {
                check.examples.push_back((*kinds[kind])[taken[kind]++]);
                progress = true;
            }
        }
    }
}

/// The radii check of one particle: empty, or what is wrong (after its
/// description).
inline std::string radius_problem(const RadiusDistribution& dist, double r) {
    constexpr double rel = 1e-12;
    const double lo = dist.rmin() * (1.0 - rel);
    const double hi = dist.rmax() * (1.0 + rel);
    if (!(r >= lo && r <= hi)) return " has a radius outside [" + num(dist.rmin()) + ", " + num(dist.rmax()) + "]";
    if (dist.kind() == RadiusDistribution::Kind::Mixture && !(dist.cdf(r * (1.0 + rel)) - dist.cdf(r * (1.0 - rel)) > 0.0))
        return " has a radius that is none of the mixture's radii";
    return {};
}
/// Whether the radii get a Kolmogorov-Smirnov test.
inline bool continuous(const RadiusDistribution& dist) {
    return dist.kind() != RadiusDistribution::Kind::Mono && dist.kind() != RadiusDistribution::Kind::Mixture &&
           !dist.is_monodisperse();
}
inline std::string undrawn_text(int dimension, const std::string& desc, const ValidationOptions& options) {
    return desc + " has a radius that no attempt after the previous " + particle_noun(dimension) + "'s drew (seed " +
           std::to_string(options.seed) + ", " + std::to_string(options.attempts) + " attempts)";
}
/// The KS failure's example, or empty when D passes (m values, m >= 50).
inline std::string ks_failure(double d, std::size_t m, int dimension, const RadiusDistribution& dist,
                              const ValidationOptions& options, const std::string& note = {}) {
    const double critical = 2.5 / std::sqrt(static_cast<double>(m));
    if (d <= critical) return {};
    return "Kolmogorov-Smirnov statistic D = " + num(d) + " exceeds 2.5/sqrt(n) = " + num(critical) + " (n = " +
           std::to_string(m) + (options.draws_known ? " attempts" : std::string(" ") + particles_noun(dimension)) +
           note + ") against " + dist.describe();
}

}  // namespace pourpack::detail::validation
