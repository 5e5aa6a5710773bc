// Independent checks of a packing and its contact matrix (SPEC section 5).
//
// Nothing here uses the deposition engines or ContactGraph::build: the close
// pairs are found by a sweep of its own (discs binned into horizontal strips
// of height 2*Rmax + reach, sorted by x within a strip, each disc compared
// with the discs of its own and the next strip that lie within the same
// horizontal window), which is O(n log n) for any packing without overlaps.

#include "pourpack/validate.hpp"

#include "deposition/engine.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "deposition/engine.hpp"
#include "geometry/support.hpp"
#include "pourpack/container.hpp"

namespace pourpack {

namespace {

constexpr std::size_t kMaxExamples = 10;
/// Pairs whose distance is this many rounding units (relative to the size of
/// the numbers involved) from the contact threshold may be listed or not:
/// whether a computed sqrt lands on one side or the other of r_i + r_j + eps
/// depends on the formula, not on the packing.
constexpr double kBandUlps = 8.0 * DBL_EPSILON;
/// Tolerance of the cone test for stability.
constexpr double kConeTol = 1e-9;

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

std::string disc_name(std::size_t i) { return "disc " + std::to_string(i + 1); }

std::string disc_desc(const Packing& p, std::size_t i) {
    return disc_name(i) + " (x=" + num(p.x[i]) + ", y=" + num(p.y[i]) + ", r=" + num(p.r[i]) + ")";
}

std::string node_name(std::uint64_t v, std::size_t n, int dimension = 2) {
    if (v < n) return disc_name(static_cast<std::size_t>(v));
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

/// A possible support: disc `disc` touches `other`, an earlier disc or a
/// side wall (node n + wall index). The normal is recomputed when needed.
struct Support {
    std::uint32_t disc;
    std::uint32_t other;
};

struct Entry {
    double strip;
    double x;
    std::uint32_t index;
};

/// Calls visit(a, b), a < b, for every pair of discs whose centres are within
/// `window` of each other in both x and y (and some farther ones); only discs
/// flagged `usable` take part.
template <class Visit>
void for_each_close_pair(const Packing& p, const std::vector<char>& usable, double window, Visit&& visit) {
    const std::size_t n = p.size();
    double ymin = INFINITY;
    for (std::size_t i = 0; i < n; ++i)
        if (usable[i]) ymin = std::min(ymin, p.y[i]);
    std::vector<Entry> entries;
    entries.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!usable[i]) continue;
        entries.push_back(Entry{std::floor((p.y[i] - ymin) / window), p.x[i], static_cast<std::uint32_t>(i)});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        if (a.strip != b.strip) return a.strip < b.strip;
        if (a.x != b.x) return a.x < b.x;
        return a.index < b.index;
    });
    const std::size_t m = entries.size();
    auto pair = [&](std::uint32_t i, std::uint32_t j) {
        if (i < j)
            visit(i, j);
        else
            visit(j, i);
    };
    std::size_t begin = 0;
    while (begin < m) {
        std::size_t end = begin;
        while (end < m && entries[end].strip == entries[begin].strip) ++end;
        // The next strip, if it is adjacent.
        std::size_t next_begin = end;
        std::size_t next_end = end;
        if (end < m && entries[end].strip == entries[begin].strip + 1.0) {
            while (next_end < m && entries[next_end].strip == entries[end].strip) ++next_end;
        }
        std::size_t lo = next_begin;  // first entry of the next strip with x >= x_p - window
        for (std::size_t q = begin; q < end; ++q) {
            const Entry& e = entries[q];
            for (std::size_t t = q + 1; t < end && entries[t].x - e.x <= window; ++t) pair(e.index, entries[t].index);
            while (lo < next_end && entries[lo].x < e.x - window) ++lo;
            for (std::size_t t = lo; t < next_end && entries[t].x - e.x <= window; ++t)
                pair(e.index, entries[t].index);
        }
        begin = end;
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

}  // namespace

ValidationReport validate(const Packing& packing, const ContactGraph& matrix, const ValidationOptions& options) {
    const Packing& p = packing;
    const Container& box = p.box;
    const std::size_t n = p.size();
    const double eps = options.eps;

    CheckBuilder inside("inside");
    CheckBuilder overlap("overlap");
    CheckBuilder stable("stable");
    CheckBuilder contacts("matrix");

    // Discs with non-finite numbers or a non-positive radius cannot be placed
    // anywhere: they fail "inside" and take no further part.
    std::vector<char> usable(n, 0);
    double rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool ok = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.r[i]) && p.r[i] > 0.0;
        usable[i] = ok ? 1 : 0;
        if (ok) {
            rmax = std::max(rmax, p.r[i]);
        } else {
            inside.fail([&] { return disc_desc(p, i) + " has a non-finite coordinate or a non-positive radius"; });
        }
    }
    const double tol = options.tolerance * rmax;
    const double support_reach = eps + tol;  // a support within this gap holds the disc
    // Size of the numbers in a wall gap, for the rounding band.
    const double box_scale = (std::isfinite(box.width) ? std::fabs(box.width) : 0.0) +
                             (box.has_lid() && std::isfinite(box.height) ? std::fabs(box.height) : 0.0);

    // ---------------------------------------------------------- walls
    std::vector<std::uint64_t> definite;   // contacts the matrix must have
    std::vector<std::uint64_t> ambiguous;  // within rounding of the threshold: either way
    std::vector<Support> supports;
    definite.reserve(4 * n);
    supports.reserve(3 * n);
    std::vector<char> on_floor(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        if (!usable[i]) continue;
        const double x = p.x[i], y = p.y[i], r = p.r[i];
        const double band = kBandUlps * (std::max({std::fabs(x), std::fabs(y), box_scale}) + r + std::fabs(eps));
        for (Wall w : box.walls()) {
            if (w == Wall::Lid && !box.has_lid()) continue;
            const double g = box.gap(w, x, y, r);
            if (!(g >= -tol))
                inside.fail([&] { return disc_desc(p, i) + " crosses the " + wall_name(w) + " wall by " + num(-g); });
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

    // Contact radii: the radii themselves for hard discs.
    std::vector<double> rho(p.r.begin(), p.r.end());
    if (options.neck > 0.0)
        for (std::size_t i = 0; i < n; ++i) rho[i] = usable[i] ? contact_radius(p.r[i], options.neck) : p.r[i];

    // ---------------------------------------------------------- disc pairs
    // Every pair that can be a contact (within r_i + r_j + eps, plus rounding)
    // or a support (within r_i + r_j + eps + tol) is closer than this in x
    // and in y; the generous factor absorbs the rounding of the strip index.
    const double window =
        (2.0 * rmax + std::max(eps, 0.0) + std::max(tol, 0.0)) * 1.01 + kBandUlps * (box_scale + rmax);
    if (rmax > 0.0) {
        for_each_close_pair(p, usable, window, [&](std::uint32_t a, std::uint32_t b) {
            const double dx = p.x[b] - p.x[a];
            const double dy = p.y[b] - p.y[a];
            const double d = std::sqrt(dx * dx + dy * dy);
            const double s = rho[a] + rho[b];
            if (d < s - tol)
                overlap.fail([&] { return disc_desc(p, b) + " overlaps " + disc_desc(p, a) + " by " + num(s - d); });
            const double band =
                kBandUlps * (std::max({std::fabs(p.x[a]), std::fabs(p.x[b]), std::fabs(p.y[a]), std::fabs(p.y[b])}) +
                             s + std::fabs(eps));
            const double threshold = s + eps;
            if (d <= threshold - band)
                definite.push_back(key_of(b, a));
            else if (d <= threshold + band)
                ambiguous.push_back(key_of(b, a));
            if (d <= s + support_reach && d > 0.0)
                supports.push_back(Support{b, a});
        });
    }

    // ---------------------------------------------------------- stability
    {
        // Group the supports by disc (a counting sort: O(n)).
        std::vector<std::size_t> start(n + 1, 0);
        for (const Support& s : supports) ++start[s.disc + 1];
        for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
        std::vector<std::uint32_t> others(supports.size());
        {
            std::vector<std::size_t> fill(start.begin(), start.end() - 1);
            for (const Support& s : supports) others[fill[s.disc]++] = s.other;
        }
        std::vector<Support>().swap(supports);
        std::vector<detail::Normal> normals;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t first = start[i];
            const std::size_t k = start[i + 1];
            if (!usable[i] || on_floor[i]) continue;
            normals.clear();
            for (std::size_t t = first; t < k; ++t) {
                const std::uint32_t o = others[t];
                if (o < n) {
                    const double dx = p.x[i] - p.x[o], dy = p.y[i] - p.y[o];
                    const double d = std::sqrt(dx * dx + dy * dy);
                    normals.push_back(detail::Normal{dx / d, dy / d});  // d > 0: checked when listed
                } else {
                    const auto nn = inward_normal(wall_at(static_cast<int>(o - n), 2), 2);
                    normals.push_back(detail::Normal{nn[0], nn[1]});
                }
            }
            if (detail::is_supported(normals.data(), normals.size(), kConeTol)) continue;
            stable.fail([&] {
                std::sort(others.begin() + static_cast<std::ptrdiff_t>(first),
                          others.begin() + static_cast<std::ptrdiff_t>(k));
                std::string msg = disc_desc(p, i) + " is not held up by the floor, a side wall or earlier discs";
                if (first == k) {
                    msg += " (no earlier disc or side wall touches it)";
                } else {
                    msg += " (earlier contacts: ";
                    for (std::size_t t = first; t < k; ++t) {
                        if (t > first) msg += ", ";
                        msg += node_name(others[t], n);
                    }
                    msg += ")";
                }
                return msg;
            });
        }
    }

    // ---------------------------------------------------------- matrix
    auto gap_of = [&](const Edge& e, std::string& where) -> double {
        where = node_name(e.row, n) + " - " + node_name(e.col, n);
        if (e.row < n && e.col < n) {
            const double dx = p.x[e.row] - p.x[e.col];
            const double dy = p.y[e.row] - p.y[e.col];
            return std::sqrt(dx * dx + dy * dy) - rho[e.row] - rho[e.col];
        }
        if (e.row >= n && e.row < n + static_cast<std::size_t>(box.wall_count()) && e.col < n)
            return box.gap(wall_at(static_cast<int>(e.row - n), box.dimension), p.x[e.col], p.y[e.col], p.r[e.col]);
        return NAN;
    };
    if (matrix.discs() != n) {
        contacts.fail([&] {
            const auto walls = static_cast<std::size_t>(box.wall_count());
            return "the matrix has " + std::to_string(matrix.nodes()) + " nodes, the packing needs " +
                   std::to_string(n + walls) + " (" + std::to_string(n) + " discs and " + std::to_string(walls) +
                   " walls)";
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
                                        std::to_string(std::uint64_t{e.col} + 1) +
                                        "): not a disc-disc or wall-disc pair with row > column");
                continue;
            }
            // A disc that failed "inside" for non-finite numbers is not checked.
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
                    return disc_desc(p, i) + " has a radius outside [" + num(dist.rmin()) + ", " + num(dist.rmax()) + "]";
                });
            } else if (mixture && !(dist.cdf(r * (1.0 + rel)) - dist.cdf(r * (1.0 - rel)) > 0.0)) {
                radii.fail([&] { return disc_desc(p, i) + " has a radius that is none of the mixture's radii"; });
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
                    return disc_desc(p, i) + " has a radius that no attempt after the previous disc's drew (seed " +
                           std::to_string(options.seed) + ", " + std::to_string(options.attempts) + " attempts)";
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
                           " (n = " + std::to_string(m) + (options.draws_known ? " attempts" : " discs") +
                           ") against " + dist.describe();
                });
            }
        }
        report.checks.push_back(std::move(radii.get()));
    }
    return report;
}

}  // namespace pourpack
