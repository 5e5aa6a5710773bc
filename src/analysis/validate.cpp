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

#include "analysis/validate_parts.hpp"
#include "deposition/engine.hpp"
#include "pourpack/container.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

namespace {

using namespace detail::validation;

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
    std::string name(std::size_t i) const { return particle_name(D, i); }
    std::string desc(std::size_t i) const {
        double c[D];
        for (int a = 0; a < D; ++a) c[a] = at(a, i);
        return particle_desc(D, i, c, p.r[i]);
    }
    std::string node_name(std::uint64_t v, std::size_t n) const { return detail::validation::node_name(D, v, n); }
};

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
    const Reach reach = reach_of(box, D, options, rmax);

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
        for (int a = 0; a < D; ++a) c[a] = cs.c[a][i];
        wall_tests<D>(
            box, c, p.r[i], reach, [&](auto&& what) { inside.fail([&] { return cs.desc(i) + what(); }); },
            [&](Wall w, int offset, double, Contact k, bool reaches) {
                const auto node = static_cast<std::uint32_t>(n + static_cast<std::size_t>(offset));
                if (k == Contact::Definite) definite.push_back(key_of(node, i));
                if (k == Contact::Ambiguous) ambiguous.push_back(key_of(node, i));
                if (reaches) {
                    if (w == Wall::Floor) {
                        on_floor[i] = 1;
                    } else if (w != Wall::Lid) {
                        supports.push_back(Support{static_cast<std::uint32_t>(i), node});
                    }
                }
            });
    }

    // Contact radii: the radii themselves for hard particles.
    std::vector<double> rho(p.r.begin(), p.r.end());
    if (options.neck > 0.0)
        for (std::size_t i = 0; i < n; ++i) rho[i] = usable[i] ? contact_radius(p.r[i], options.neck) : p.r[i];
    auto centre = [&](std::size_t i, double* c) {
        for (int a = 0; a < D; ++a) c[a] = cs.c[a][i];
    };

    // ---------------------------------------------------------- particle pairs
    std::vector<Overlap> overlaps;
    if (rmax > 0.0) {
        for_each_close_pair<D>(cs, usable, reach.window, [&](std::uint32_t a, std::uint32_t b) {
            double ca[D], cb[D];
            centre(a, ca);
            centre(b, cb);
            const double s = rho[a] + rho[b];
            const PairTest t = pair_test<D>(box, ca, cb, s, reach);
            if (t.overlap) overlaps.push_back(Overlap{key_of(b, a), s - t.d});
            if (t.contact == Contact::Definite) definite.push_back(key_of(b, a));
            if (t.contact == Contact::Ambiguous) ambiguous.push_back(key_of(b, a));
            if (t.support) supports.push_back(Support{b, a});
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
        std::vector<std::array<double, 3>> normals, centres;
        const double cos_rolling = detail::rolling_cosine(options.rolling_angle);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t first = start[i];
            const std::size_t k = start[i + 1];
            if (!usable[i] || on_floor[i]) continue;
            normals.clear();
            centres.clear();
            int cylinder_wall = -1;
            double ci[D], co[D];
            centre(i, ci);
            for (std::size_t t = first; t < k; ++t) {
                const std::uint32_t o = others[t];
                if (o < n) {
                    centre(o, co);
                    normals.push_back(support_normal<D>(box, co, ci));
                    if constexpr (D == 3) centres.push_back({co[0], co[1], co[2]});
                } else {
                    const Wall w = wall_at(static_cast<int>(o - n), D);
                    if (box.cylinder && w == Wall::Left) cylinder_wall = static_cast<int>(normals.size());
                    normals.push_back(box.wall_normal(w, ci));
                    centres.push_back({0.0, 0.0, 0.0});
                }
            }
            if (held_up(normals, D, cos_rolling)) continue;
            if constexpr (D == 3)
                if (held_in_cylinder_valley(box, ci, normals, centres, cylinder_wall, cos_rolling)) continue;
            stable.fail([&] {
                std::sort(others.begin() + static_cast<std::ptrdiff_t>(first),
                          others.begin() + static_cast<std::ptrdiff_t>(k));
                return unstable_text(D, cs.desc(i), others.data() + first, k - first, n);
            });
        }
    }

    // ---------------------------------------------------------- matrix
    auto gap_of = [&](const Edge& e, std::string& where) -> double {
        where = cs.node_name(e.row, n) + " - " + cs.node_name(e.col, n);
        if (e.row < n && e.col < n) {
            double ca[D], cb[D], dv[D];
            centre(e.col, ca);
            centre(e.row, cb);
            return delta<D>(box, ca, cb, dv) - rho[e.row] - rho[e.col];
        }
        if (e.row >= n && e.row < n + static_cast<std::size_t>(box.wall_count()) && e.col < n) {
            double c[D];
            centre(e.col, c);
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
                    missing_ex.push_back(missing_text(where, g, eps));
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
                        extra_ex.push_back(extra_text(where, g, eps));
                    }
                }
                ++b;
            }
        }
        matrix_check(contacts.get(), missing, extra, malformed_count, duplicates, missing_ex, extra_ex, malformed);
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
        for (std::size_t i = 0; i < n; ++i) {
            const std::string problem = radius_problem(dist, p.r[i]);
            if (!problem.empty()) radii.fail([&] { return cs.desc(i) + problem; });
        }
        const bool ks = continuous(dist);
        std::vector<double> sorted;  // the sample of the KS test
        if (options.draws_known) {
            // The placed radii, in order, among the attempts' draws.
            std::uint64_t k = 0;
            sorted.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(options.attempts, 1u << 26)));
            std::size_t i = 0;
            for (; k < options.attempts; ++k) {
                const double drawn = detail::attempt_radius(dist, options.seed, k);
                if (ks) sorted.push_back(drawn);
                if (i < n && drawn == p.r[i]) ++i;
            }
            if (i < n) radii.fail([&] { return undrawn_text(D, cs.desc(i), options); });
        } else if (ks) {
            sorted.reserve(n);
            // (Non-finite radii were reported above and are left out here.)
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(p.r[i])) sorted.push_back(p.r[i]);
        }
        const std::size_t m = sorted.size();
        if (ks && m >= 50) {
            std::sort(sorted.begin(), sorted.end());
            const std::string failure = ks_failure(ks_statistic(sorted.data(), m, 0, m, dist), m, D, dist, options);
            if (!failure.empty()) radii.fail([&] { return failure; });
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
