// Independent checks of a packing and its contact matrix (SPEC section 5),
// for discs (2D) and spheres (3D, SPEC section 6), with side walls or
// periodic side boundaries (SPEC section 7).
//
// One code path serves both dimensions: everything is a template on the
// dimension D, and only the stability cone test differs (two normals in 2D,
// geometry/support.hpp; the 3D cone of geometry/sphere_support.hpp).
//
// Nothing here uses the deposition engines or ContactGraph::build: the close
// pairs are found with a cell grid of its own (cells of side >= the search
// window, stored sparsely as sorted keys, so that a stray particle far away
// costs nothing), each particle compared with those of its own and the
// adjacent cells, wrapped on a periodic axis. O(n log n) for any packing
// without overlaps.

#include "pourpack/validate.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "deposition/engine.hpp"
#include "deposition/sphere_engine.hpp"
#include "geometry/sphere_support.hpp"
#include "geometry/support.hpp"
#include "geometry/vec3.hpp"
#include "pourpack/container.hpp"
#include "pourpack/error.hpp"
#include "io/number_text.hpp"

namespace pourpack {

namespace {

constexpr std::size_t kMaxExamples = 10;
/// Pairs whose distance is this many rounding units (relative to the size of
/// the numbers involved) from the contact threshold may be listed or not:
/// whether a computed sqrt lands on one side or the other of r_i + r_j + eps
/// depends on the formula, not on the packing.
constexpr double kBandUlps = 8.0 * DBL_EPSILON;
/// Tolerance of the 2D cone test for stability (two normals).
constexpr double kConeTol = 1e-9;
/// Tolerance of the 3D cone test: the sphere engine's own (dimensionless), so
/// that "strictly inside the cone" means the same to both (SPEC section 6,
/// item 4).
constexpr double kConeTol3d = detail::SphereEngine::kEps;
/// At most this many support normals go into the 3D cone test (it is cubic
/// in their number); a sphere of a sane packing has a dozen. Beyond that (a
/// heap of overlaps) the most upward ones are kept.
constexpr std::size_t kMaxNormals3d = 64;

constexpr const char* kAxisName[3] = {"x", "y", "z"};

std::string num(double v) { return pourpack::detail::text_10g(v); }

const char* particle_noun(int dimension) { return dimension == 3 ? "sphere" : "disc"; }
const char* particles_noun(int dimension) { return dimension == 3 ? "spheres" : "discs"; }

/// A packing's centres as D coordinate arrays, read safely (a hand-built
/// packing may lack some: they read as NaN and the particle fails "inside").
template <int D>
struct Centres {
    const Packing& p;
    const double* c[D];
    std::size_t size[D];

    explicit Centres(const Packing& packing) : p(packing) {
        for (int a = 0; a < D; ++a) {
            c[a] = packing.coord(a).data();
            size[a] = packing.coord(a).size();
        }
    }
    /// Coordinate a of particle i (NaN when missing).
    double at(int a, std::size_t i) const noexcept {
        return i < size[a] ? c[a][i] : std::numeric_limits<double>::quiet_NaN();
    }
    /// The particle's name and numbers, for the examples.
    std::string name(std::size_t i) const { return std::string(particle_noun(D)) + " " + std::to_string(i + 1); }
    std::string desc(std::size_t i) const {
        std::string s = name(i) + " (";
        for (int a = 0; a < D; ++a) s += std::string(kAxisName[a]) + "=" + num(at(a, i)) + ", ";
        return s + "r=" + num(p.r[i]) + ")";
    }
    std::string node_name(std::uint64_t v, std::size_t n) const {
        if (v < n) return name(static_cast<std::size_t>(v));
        if (v < n + static_cast<std::size_t>(wall_count(D)))
            return std::string(wall_name(wall_at(static_cast<int>(v - n), D))) + " wall";
        return "node " + std::to_string(v + 1);
    }
};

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

/// A possible support: particle `disc` touches `other`, an earlier particle
/// or a side wall (node n + wall index). The normal is recomputed when needed.
struct Support {
    std::uint32_t disc;
    std::uint32_t other;
};

/// An overlap found by the pair search, reported in (later, earlier) order
/// whatever order the search met it in.
struct Overlap {
    std::uint64_t key;  // key_of(later, earlier)
    double depth;
};

/// The displacement b - a along axis `axis`: the minimum image on a periodic
/// axis.
inline double displacement(const Container& box, int axis, double a, double b) noexcept {
    return box.wraps(axis) && std::isfinite(box.extent(axis)) ? box.min_image(axis, b - a) : b - a;
}

/// Calls visit(a, b), a < b, once for every pair of particles whose centres
/// are within `window` of each other along every axis (the minimum image on
/// a periodic axis), and for some farther ones; only particles flagged
/// `usable` take part.
///
/// The cells: along an open axis, of side `window` from the lowest centre;
/// along a periodic axis of extent L, m = floor(L / window) cells of side
/// L / m >= window. Cell coordinates are packed into one 64-bit key (32 bits
/// per axis in 2D, 21 in 3D; clamping a far coordinate to the last cell only
/// crowds that cell, it loses no pair), and the particles are sorted by key:
/// the occupied cells are the runs of equal keys, found by binary search.
template <int D, class Visit>
void for_each_close_pair(const Centres<D>& cs, const std::vector<char>& usable, double window, Visit&& visit) {
    constexpr int kBits = 64 / D;
    constexpr std::uint64_t kMaxCells = (std::uint64_t{1} << kBits) - 1;  // cells 0 .. kMaxCells - 1
    const Container& box = cs.p.box;
    const std::size_t n = cs.p.size();

    double origin[D], side[D];
    std::uint64_t cells[D];
    bool wraps[D];
    for (int a = 0; a < D; ++a) {
        const double L = box.extent(a);
        wraps[a] = box.wraps(a) && std::isfinite(L) && L > 0.0;
        if (wraps[a]) {
            const double m = std::clamp(std::floor(L / window), 1.0, static_cast<double>(kMaxCells));
            cells[a] = static_cast<std::uint64_t>(m);
            side[a] = L / m;
            origin[a] = 0.0;
        } else {
            cells[a] = kMaxCells;
            side[a] = window;
            origin[a] = INFINITY;
            for (std::size_t i = 0; i < n; ++i)
                if (usable[i]) origin[a] = std::min(origin[a], cs.c[a][i]);
        }
    }
    auto cell_of = [&](int a, double c) -> std::uint64_t {
        double u;
        if (wraps[a]) {
            const double L = box.extent(a);
            u = (c - L * std::floor(c / L)) / side[a];  // in [0, m], m by rounding only
        } else {
            u = (c - origin[a]) / side[a];
        }
        u = std::clamp(std::floor(u), 0.0, static_cast<double>(cells[a] - 1));
        return static_cast<std::uint64_t>(u);
    };

    std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;  // (cell key, particle)
    entries.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!usable[i]) continue;
        std::uint64_t key = 0;
        for (int a = 0; a < D; ++a) key |= cell_of(a, cs.c[a][i]) << (kBits * a);
        entries.emplace_back(key, static_cast<std::uint32_t>(i));
    }
    std::sort(entries.begin(), entries.end());
    // The occupied cells: key and first entry (the last one closes the list).
    std::vector<std::uint64_t> cell_key;
    std::vector<std::size_t> cell_begin;
    for (std::size_t t = 0; t < entries.size(); ++t) {
        if (t == 0 || entries[t].first != entries[t - 1].first) {
            cell_key.push_back(entries[t].first);
            cell_begin.push_back(t);
        }
    }
    cell_begin.push_back(entries.size());
    const std::size_t ncells = cell_key.size();

    constexpr int kNeighbours = D == 3 ? 27 : 9;
    std::uint64_t around[kNeighbours];
    for (std::size_t ca = 0; ca < ncells; ++ca) {
        const std::uint64_t key = cell_key[ca];
        std::uint64_t k[D];
        for (int a = 0; a < D; ++a) k[a] = (key >> (kBits * a)) & kMaxCells;
        // The distinct cells around (on a periodic axis of 1 or 2 cells the
        // offsets -1 and +1 meet), each pair of cells taken once: from the
        // cell with the smaller key.
        int count = 0;
        for (int o = 0; o < kNeighbours; ++o) {
            std::uint64_t nk = 0;
            bool ok = true;
            int rest = o;
            for (int a = 0; a < D && ok; ++a) {
                const int off = rest % 3 - 1;
                rest /= 3;
                std::int64_t c = static_cast<std::int64_t>(k[a]) + off;
                const auto m = static_cast<std::int64_t>(cells[a]);
                if (wraps[a]) {
                    c = (c % m + m) % m;
                } else if (c < 0 || c >= m) {
                    ok = false;
                }
                nk |= static_cast<std::uint64_t>(c) << (kBits * a);
            }
            if (!ok || nk < key) continue;
            bool seen = false;
            for (int t = 0; t < count && !seen; ++t) seen = around[t] == nk;
            if (!seen) around[count++] = nk;
        }
        const std::size_t b0 = cell_begin[ca], b1 = cell_begin[ca + 1];
        for (int t = 0; t < count; ++t) {
            if (around[t] == key) {
                for (std::size_t i = b0; i < b1; ++i)
                    for (std::size_t j = i + 1; j < b1; ++j) visit(entries[i].second, entries[j].second);
                continue;
            }
            const auto it = std::lower_bound(cell_key.begin() + static_cast<std::ptrdiff_t>(ca + 1), cell_key.end(),
                                             around[t]);
            if (it == cell_key.end() || *it != around[t]) continue;
            const auto cb = static_cast<std::size_t>(it - cell_key.begin());
            for (std::size_t i = b0; i < b1; ++i)
                for (std::size_t j = cell_begin[cb]; j < cell_begin[cb + 1]; ++j) {
                    const std::uint32_t u = entries[i].second, v = entries[j].second;
                    if (u < v)
                        visit(u, v);
                    else
                        visit(v, u);
                }
        }
    }
}

/// Kolmogorov-Smirnov statistic of `sorted` against a continuous CDF.
double ks_statistic(const std::vector<double>& sorted, const RadiusDistribution& dist) {
    const double n = static_cast<double>(sorted.size());
    double d = 0.0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double f = dist.cdf(sorted[i]);
        d = std::max(d, std::max(f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f));
    }
    return d;
}

/// Whether these support normals (partner -> centre, unit) hold the particle
/// at rest under gravity; the floor is the caller's.
bool held_up(const std::vector<std::array<double, 3>>& normals, int dimension) {
    if (dimension == 3) {
        std::vector<detail::Vec3> v;
        v.reserve(normals.size());
        for (const auto& n : normals) v.push_back(detail::Vec3{n[0], n[1], n[2]});
        if (v.size() > kMaxNormals3d) {
            std::partial_sort(v.begin(), v.begin() + kMaxNormals3d, v.end(),
                              [](const detail::Vec3& a, const detail::Vec3& b) { return a.z > b.z; });
            v.resize(kMaxNormals3d);
        }
        return detail::is_supported_3d(v.data(), static_cast<int>(v.size()), kConeTol3d);
    }
    std::vector<detail::Normal> v;
    v.reserve(normals.size());
    for (const auto& n : normals) v.push_back(detail::Normal{n[0], n[1]});
    return detail::is_supported(v.data(), v.size(), kConeTol);
}

template <int D>
ValidationReport validate_in(const Packing& packing, const ContactGraph& matrix, const ValidationOptions& options) {
    const Packing& p = packing;
    const Container& box = p.box;
    const Centres<D> cs(p);
    const std::size_t n = p.size();
    const double eps = options.eps;
    const char* const noun = particle_noun(D);
    const char* const nouns = particles_noun(D);

    CheckBuilder inside("inside");
    CheckBuilder overlap("overlap");
    CheckBuilder stable("stable");
    CheckBuilder contacts("matrix");

    // Particles with non-finite numbers or a non-positive radius cannot be
    // placed anywhere: they fail "inside" and take no further part.
    std::vector<char> usable(n, 0);
    double rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        bool ok = std::isfinite(p.r[i]) && p.r[i] > 0.0;
        for (int a = 0; a < D; ++a) ok = ok && std::isfinite(cs.at(a, i));
        usable[i] = ok ? 1 : 0;
        if (ok) {
            rmax = std::max(rmax, p.r[i]);
        } else {
            inside.fail([&] { return cs.desc(i) + " has a non-finite coordinate or a non-positive radius"; });
        }
    }
    const double tol = options.tolerance * rmax;
    const double support_reach = eps + tol;  // a support within this gap holds the particle
    // Size of the numbers in a wall gap, for the rounding band.
    double box_scale = (std::isfinite(box.width) ? std::fabs(box.width) : 0.0) +
                       (box.has_lid() && std::isfinite(box.height) ? std::fabs(box.height) : 0.0);
    if constexpr (D == 3) box_scale += std::isfinite(box.depth) ? std::fabs(box.depth) : 0.0;

    // ---------------------------------------------------------- walls
    std::vector<std::uint64_t> definite;   // contacts the matrix must have
    std::vector<std::uint64_t> ambiguous;  // within rounding of the threshold: either way
    std::vector<Support> supports;
    definite.reserve(static_cast<std::size_t>(D + 2) * n);
    supports.reserve(static_cast<std::size_t>(D + 1) * n);
    std::vector<char> on_floor(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (!usable[i]) continue;
        double c[D];
        double scale = box_scale;
        for (int a = 0; a < D; ++a) {
            c[a] = cs.c[a][i];
            scale = std::max(scale, std::fabs(c[a]));
        }
        const double r = p.r[i];
        const double band = kBandUlps * (scale + r + std::fabs(eps));
        // A periodic axis has no walls: the centre lies in [0, L).
        for (int a = 0; a < D; ++a) {
            if (!box.wraps(a)) continue;
            const double L = box.extent(a);
            if (!(c[a] >= 0.0 && c[a] < L))
                inside.fail([&] {
                    return cs.desc(i) + " has its centre outside [0, " + num(L) + ") along the periodic " +
                           kAxisName[a] + " axis";
                });
        }
        for (Wall w : box.walls()) {
            if (w == Wall::Lid && !box.has_lid()) continue;
            if (box.wraps(wall_axis(w, D))) continue;
            const double g = box.gap(w, c, r);
            if (!(g >= -tol))
                inside.fail([&] { return cs.desc(i) + " crosses the " + wall_name(w) + " wall by " + num(-g); });
            const auto node = static_cast<std::uint32_t>(n + static_cast<std::size_t>(box.offset(w)));
            if (g <= eps - band)
                definite.push_back(key_of(node, i));
            else if (g <= eps + band)
                ambiguous.push_back(key_of(node, i));
            if (g <= support_reach) {
                if (w == Wall::Floor) {
                    on_floor[i] = 1;
                } else if (w != Wall::Lid) {
                    supports.push_back(Support{static_cast<std::uint32_t>(i), node});
                }
            }
        }
    }

    // Contact radii: the radii themselves for hard particles.
    std::vector<double> rho(p.r.begin(), p.r.end());
    if (options.neck > 0.0)
        for (std::size_t i = 0; i < n; ++i) rho[i] = usable[i] ? contact_radius(p.r[i], options.neck) : p.r[i];

    // The displacement from particle a to b (minimum image when periodic).
    auto delta = [&](std::size_t a, std::size_t b, double* d) {
        for (int ax = 0; ax < D; ++ax) d[ax] = displacement(box, ax, cs.c[ax][a], cs.c[ax][b]);
    };
    auto length = [](const double* d) {
        double s = 0.0;
        for (int ax = 0; ax < D; ++ax) s += d[ax] * d[ax];
        return std::sqrt(s);
    };

    // ---------------------------------------------------------- particle pairs
    // Every pair that can be a contact (within rho_i + rho_j + eps, plus
    // rounding) or a support (within rho_i + rho_j + eps + tol) is closer
    // than this along every axis; the generous factor absorbs the rounding of
    // the cell index.
    const double window =
        (2.0 * rmax + std::max(eps, 0.0) + std::max(tol, 0.0)) * 1.01 + kBandUlps * (box_scale + rmax);
    std::vector<Overlap> overlaps;
    if (rmax > 0.0) {
        for_each_close_pair<D>(cs, usable, window, [&](std::uint32_t a, std::uint32_t b) {
            double dv[D];
            delta(a, b, dv);
            const double d = length(dv);
            const double s = rho[a] + rho[b];
            if (d < s - tol) overlaps.push_back(Overlap{key_of(b, a), s - d});
            double scale = 0.0;
            for (int ax = 0; ax < D; ++ax)
                scale = std::max({scale, std::fabs(cs.c[ax][a]), std::fabs(cs.c[ax][b])});
            const double band = kBandUlps * (scale + s + std::fabs(eps));
            const double threshold = s + eps;
            if (d <= threshold - band)
                definite.push_back(key_of(b, a));
            else if (d <= threshold + band)
                ambiguous.push_back(key_of(b, a));
            if (d <= s + support_reach && d > 0.0) supports.push_back(Support{b, a});
        });
    }
    std::sort(overlaps.begin(), overlaps.end(), [](const Overlap& x, const Overlap& y) { return x.key < y.key; });
    for (const Overlap& o : overlaps) {
        const Edge e = edge_of(o.key);
        overlap.fail([&] { return cs.desc(e.row) + " overlaps " + cs.desc(e.col) + " by " + num(o.depth); });
    }
    std::vector<Overlap>().swap(overlaps);

    // ---------------------------------------------------------- stability
    if (!options.gravity) {
        stable.get().not_checked = "rsa";
        stable.get().not_applicable = true;
        std::vector<Support>().swap(supports);
    } else if (!options.placement_order) {
        stable.get().not_checked = "no placement order";
        std::vector<Support>().swap(supports);
    } else {
        // Group the supports by particle (a counting sort: O(n)).
        std::vector<std::size_t> start(n + 1, 0);
        for (const Support& s : supports) ++start[s.disc + 1];
        for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
        std::vector<std::uint32_t> others(supports.size());
        {
            std::vector<std::size_t> fill(start.begin(), start.end() - 1);
            for (const Support& s : supports) others[fill[s.disc]++] = s.other;
        }
        std::vector<Support>().swap(supports);
        std::vector<std::array<double, 3>> normals;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t first = start[i];
            const std::size_t k = start[i + 1];
            if (!usable[i] || on_floor[i]) continue;
            normals.clear();
            for (std::size_t t = first; t < k; ++t) {
                const std::uint32_t o = others[t];
                if (o < n) {
                    double dv[D];
                    delta(o, i, dv);  // from the support towards the centre
                    const double d = length(dv);  // d > 0: checked when listed
                    std::array<double, 3> nn{0.0, 0.0, 0.0};
                    for (int ax = 0; ax < D; ++ax) nn[static_cast<std::size_t>(ax)] = dv[ax] / d;
                    normals.push_back(nn);
                } else {
                    normals.push_back(inward_normal(wall_at(static_cast<int>(o - n), D), D));
                }
            }
            if (held_up(normals, D)) continue;
            stable.fail([&] {
                std::sort(others.begin() + static_cast<std::ptrdiff_t>(first),
                          others.begin() + static_cast<std::ptrdiff_t>(k));
                std::string msg = cs.desc(i) + " is not held up by the floor, a side wall or earlier " + nouns;
                if (first == k) {
                    msg += std::string(" (no earlier ") + noun + " or side wall touches it)";
                } else {
                    msg += " (earlier contacts: ";
                    for (std::size_t t = first; t < k; ++t) {
                        if (t > first) msg += ", ";
                        msg += cs.node_name(others[t], n);
                    }
                    msg += ")";
                }
                return msg;
            });
        }
    }

    // ---------------------------------------------------------- matrix
    auto gap_of = [&](const Edge& e, std::string& where) -> double {
        where = cs.node_name(e.row, n) + " - " + cs.node_name(e.col, n);
        if (e.row < n && e.col < n) {
            double dv[D];
            delta(e.col, e.row, dv);
            return length(dv) - rho[e.row] - rho[e.col];
        }
        if (e.row >= n && e.row < n + static_cast<std::size_t>(box.wall_count()) && e.col < n) {
            double c[D];
            for (int a = 0; a < D; ++a) c[a] = cs.c[a][e.col];
            return box.gap(wall_at(static_cast<int>(e.row - n), D), c, p.r[e.col]);
        }
        return NAN;
    };
    if (!options.matrix_from_file) {
        contacts.get().not_checked = "no contact file: the contacts are found from the geometry";
    } else if (matrix.discs() != n || matrix.dimension() != D) {
        contacts.fail([&] {
            const auto walls = static_cast<std::size_t>(box.wall_count());
            return "the matrix has " + std::to_string(matrix.nodes()) + " nodes, the packing needs " +
                   std::to_string(n + walls) + " (" + std::to_string(n) + " " + nouns + " and " +
                   std::to_string(walls) + " walls)";
        });
    } else {
        std::sort(definite.begin(), definite.end());
        std::sort(ambiguous.begin(), ambiguous.end());
        std::vector<std::uint64_t> listed;
        listed.reserve(matrix.edges().size());
        std::vector<std::string> malformed;
        std::size_t malformed_count = 0;
        for (const Edge& e : matrix.edges()) {
            if (e.row <= e.col || e.row >= matrix.nodes() || (e.row >= n && e.col >= n)) {
                ++malformed_count;
                if (malformed.size() < kMaxExamples)
                    malformed.push_back("bad entry (" + std::to_string(std::uint64_t{e.row} + 1) + ", " +
                                        std::to_string(std::uint64_t{e.col} + 1) + "): not a " + noun + "-" + noun +
                                        " or wall-" + noun + " pair with row > column");
                continue;
            }
            // A particle that failed "inside" for non-finite numbers is not checked.
            if (!usable[e.col] || (e.row < n && !usable[e.row])) continue;
            listed.push_back(key_of(e.row, e.col));
        }
        if (!std::is_sorted(listed.begin(), listed.end())) std::sort(listed.begin(), listed.end());
        std::size_t duplicates = 0;
        {
            const auto last = std::unique(listed.begin(), listed.end());
            duplicates = static_cast<std::size_t>(listed.end() - last);
            listed.erase(last, listed.end());
        }
        std::vector<std::string> missing_ex, extra_ex;
        std::size_t missing = 0, extra = 0;
        std::string where;
        std::size_t a = 0, b = 0, c = 0;  // into definite, listed, ambiguous
        while (a < definite.size() || b < listed.size()) {
            if (b == listed.size() || (a < definite.size() && definite[a] < listed[b])) {
                ++missing;
                if (missing_ex.size() < kMaxExamples) {
                    const double g = gap_of(edge_of(definite[a]), where);
                    missing_ex.push_back("missing contact " + where + " (gap " + num(g) + " <= eps " + num(eps) + ")");
                }
                ++a;
            } else if (a < definite.size() && definite[a] == listed[b]) {
                ++a;
                ++b;
            } else {
                while (c < ambiguous.size() && ambiguous[c] < listed[b]) ++c;
                if (!(c < ambiguous.size() && ambiguous[c] == listed[b])) {
                    ++extra;
                    if (extra_ex.size() < kMaxExamples) {
                        const double g = gap_of(edge_of(listed[b]), where);
                        extra_ex.push_back("extra contact " + where + " (gap " + num(g) + " > eps " + num(eps) + ")");
                    }
                }
                ++b;
            }
        }
        ValidationReport::Check& check = contacts.get();
        check.failures = missing + extra + malformed_count + duplicates;
        if (check.failures > 0) {
            std::string summary = "differs from the geometry: " + std::to_string(missing) + " missing, " +
                                  std::to_string(extra) + " extra";
            if (malformed_count) summary += ", " + std::to_string(malformed_count) + " malformed entries";
            if (duplicates) summary += ", " + std::to_string(duplicates) + " duplicate entries";
            check.examples.push_back(summary);
            // Share the remaining room fairly between the kinds.
            std::vector<std::string>* kinds[3] = {&missing_ex, &extra_ex, &malformed};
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
    }

    ValidationReport report;
    report.checks.push_back(std::move(inside.get()));
    report.checks.push_back(std::move(overlap.get()));
    report.checks.push_back(std::move(stable.get()));
    report.checks.push_back(std::move(contacts.get()));

    // ---------------------------------------------------------- radii
    // The same in both dimensions: attempt k's first draw is its radius
    // (detail::attempt_radius; draw_attempt in 2D, draw_sphere_attempt in 3D).
    if (options.radii != nullptr) {
        const RadiusDistribution& dist = *options.radii;
        CheckBuilder radii("radii");
        constexpr double rel = 1e-12;
        const double lo = dist.rmin() * (1.0 - rel);
        const double hi = dist.rmax() * (1.0 + rel);
        const bool mixture = dist.kind() == RadiusDistribution::Kind::Mixture;
        for (std::size_t i = 0; i < n; ++i) {
            const double r = p.r[i];
            if (!(r >= lo && r <= hi)) {
                radii.fail([&] {
                    return cs.desc(i) + " has a radius outside [" + num(dist.rmin()) + ", " + num(dist.rmax()) + "]";
                });
            } else if (mixture && !(dist.cdf(r * (1.0 + rel)) - dist.cdf(r * (1.0 - rel)) > 0.0)) {
                radii.fail([&] { return cs.desc(i) + " has a radius that is none of the mixture's radii"; });
            }
        }
        const bool continuous = dist.kind() != RadiusDistribution::Kind::Mono && !mixture &&
                                !dist.is_monodisperse();
        std::vector<double> sorted;  // the sample of the KS test
        if (options.draws_known) {
            // The placed radii, in order, among the attempts' draws.
            std::uint64_t k = 0;
            sorted.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(options.attempts, 1u << 26)));
            std::size_t i = 0;
            for (; k < options.attempts; ++k) {
                const double drawn = detail::attempt_radius(dist, options.seed, k);
                if (continuous) sorted.push_back(drawn);
                if (i < n && drawn == p.r[i]) ++i;
            }
            if (i < n)
                radii.fail([&] {
                    return cs.desc(i) + " has a radius that no attempt after the previous " + noun +
                           "'s drew (seed " + std::to_string(options.seed) + ", " +
                           std::to_string(options.attempts) + " attempts)";
                });
        } else if (continuous) {
            sorted.reserve(n);
            // (Non-finite radii were reported above and are left out here.)
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(p.r[i])) sorted.push_back(p.r[i]);
        }
        const std::size_t m = sorted.size();
        if (continuous && m >= 50) {
            std::sort(sorted.begin(), sorted.end());
            const double d = ks_statistic(sorted, dist);
            const double critical = 2.5 / std::sqrt(static_cast<double>(m));
            if (!(d <= critical)) {
                radii.fail([&] {
                    return "Kolmogorov-Smirnov statistic D = " + num(d) + " exceeds 2.5/sqrt(n) = " + num(critical) +
                           " (n = " + std::to_string(m) + (options.draws_known ? " attempts" : std::string(" ") + nouns) +
                           ") against " + dist.describe();
                });
            }
        }
        report.checks.push_back(std::move(radii.get()));
    }
    return report;
}

}  // namespace

ValidationReport validate(const Packing& packing, const ContactGraph& matrix, const ValidationOptions& options) {
    switch (packing.dimension()) {
        case 2: return validate_in<2>(packing, matrix, options);
        case 3: return validate_in<3>(packing, matrix, options);
        default:
            throw InputError("validate: dimension must be 2 or 3, got " + std::to_string(packing.dimension()));
    }
}

}  // namespace pourpack
