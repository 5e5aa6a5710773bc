// validate() of a generate folder, streamed (validate_streamed.hpp).
//
// Pass 1 reads the particle file once: n, rmax, the loader's checks (folder.cpp
// finish()), and per block b of B ids the lowest bottom (height - r) of its
// particles; low_from[b] is the lowest bottom of any particle with id >= b*B.
// It reads the contact file once too: its checks, that the entries are sorted,
// and the wall rows (which come last: nodes n.. are the largest rows), kept.
//
// Pass 2 takes the particles in id order with their rows of the contact file
// (row i holds (i, j < i)), each against a window of earlier particles in a
// hashed cell grid: the per-particle and per-pair checks of validate.cpp
// (analysis/validate_parts.hpp), in the same order, with the same texts.
//
// Why the window loses nothing. validate() decides everything about a pair
// (overlap, contact, support) from its distance d alone, and none of its
// thresholds reaches past `window` (Reach::window, the side of validate's own
// cells, which finds every pair within `window` along each axis: its search
// is complete only because no threshold is larger). The vertical axis never
// wraps. So when block b starts, a kept particle j with
//     h_j + window < low_from[b]
// is farther than `window` from every particle i >= b*B, whose height is
// h_i > h_i - r_i >= low_from[b]: d >= h_i - h_j > window. No pair (j, i)
// can then pass a test, and j is dropped. This is independent of how the
// generator chose what to forget. What a dropped particle is still needed
// for: the example text of an "extra contact" that the file lists against
// it (its gap); those (at most kMaxExamples) are looked up by a third pass.

#include "pourpack/validate_streamed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "analysis/validate_parts.hpp"
#include "deposition/engine.hpp"
#include "io/number_text.hpp"
#include "io/packing_file_stream.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/io.hpp"

namespace fs = std::filesystem;

namespace pourpack {

namespace streamed_validation {

using namespace detail::validation;
using detail::text_17g;
using io::detail::ContactFileReader;
using io::detail::ParticleFileReader;

struct FolderFiles {
    std::string particles, contacts;
};
/// The files load_folder reads (csv before npy); empty names when absent.
FolderFiles folder_files(const fs::path& dir) {
    std::error_code ec;
    FolderFiles f;
    for (const char* name : {"particles.csv", "particles.npy"})
        if (f.particles.empty() && fs::exists(dir / name, ec)) f.particles = (dir / name).string();
    for (const char* name : {"contacts.mtx", "contacts.npy"})
        if (f.contacts.empty() && fs::exists(dir / name, ec)) f.contacts = (dir / name).string();
    return f;
}

/// Cell keys -> the newest kept particle of the cell (open addressing; the
/// key stored + 1, 0 for empty). Rebuilt whenever the window is trimmed.
class CellMap {
public:
    void reset(std::size_t expected) {
        std::size_t cap = 64;
        while (cap < 2 * expected + 2) cap *= 2;
        keys_.assign(cap, 0);
        heads_.assign(cap, 0);
        size_ = 0;
    }
    /// The slot of `key`: its head if present (found true), else where it goes.
    std::uint32_t* find(std::uint64_t key, bool insert) {
        if (insert && 2 * (size_ + 1) > keys_.size()) grow();
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t h = hash(key) & mask;; h = (h + 1) & mask) {
            if (keys_[h] == key + 1) return &heads_[h];
            if (keys_[h] == 0) {
                if (!insert) return nullptr;
                keys_[h] = key + 1;
                heads_[h] = kNone;
                ++size_;
                return &heads_[h];
            }
        }
    }
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

private:
    static std::size_t hash(std::uint64_t k) noexcept {
        k ^= k >> 31;
        k *= 0x9e3779b97f4a7c15ull;
        return static_cast<std::size_t>(k ^ (k >> 29));
    }
    void grow() {
        std::vector<std::uint64_t> keys = std::move(keys_);
        std::vector<std::uint32_t> heads = std::move(heads_);
        reset(keys.size());
        for (std::size_t s = 0; s < keys.size(); ++s)
            if (keys[s] != 0) *find(keys[s] - 1, true) = heads[s];
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint32_t> heads_;
    std::size_t size_ = 0;
};

template <int D>
struct Kept {
    std::uint32_t id;
    std::uint32_t next;  // the previous particle of its cell in the window, or kNone
    std::uint64_t cell;
    double c[D];
    double r, rho;
};

/// What pass 1 learns.
struct Survey {
    FolderSummary summary;
    FolderFiles files;
    int dimension = 2;
    std::uint64_t n = 0, contacts = 0;
    double rmin = 0.0, rmax = 0.0;
    double lowest[3] = {INFINITY, INFINITY, INFINITY};  // per axis, the lowest centre
    std::vector<double> low_from;                        // per block
    std::vector<std::vector<std::uint32_t>> wall_rows;   // per wall offset: the listed particles, sorted
};

/// Calls visit(value) for each value of the sample, in any order, as often
/// as asked; `total` values, `memory` sorted at once at most.
template <class Each>
double ks_in_range(Each& each, double lo, double hi, std::uint64_t first, std::uint64_t count, std::uint64_t total,
                   const RadiusDistribution& dist, std::size_t memory) {
    const auto in = [&](double x) { return x >= lo && x < hi; };
    if (count <= memory) {
        std::vector<double> v;
        v.reserve(static_cast<std::size_t>(count));
        each([&](double x) {
            if (in(x)) v.push_back(x);
        });
        std::sort(v.begin(), v.end());
        return ks_statistic(v.data(), v.size(), static_cast<std::size_t>(first), static_cast<std::size_t>(total), dist);
    }
    double mn = INFINITY, mx = -INFINITY;
    each([&](double x) {
        if (in(x)) mn = std::min(mn, x), mx = std::max(mx, x);
    });
    const double nn = static_cast<double>(total);
    if (mn == mx) {  // all equal: ks_statistic's terms are largest at the ends
        const double f = dist.cdf(mn);
        return std::max({0.0, f - static_cast<double>(first) / nn, static_cast<double>(first + count) / nn - f});
    }
    // Slices between edges (the last at mx, so that mn and mx part ways).
    constexpr int kSlices = 1 << 16;
    std::vector<double> edges;
    for (int j = 1; j < kSlices; ++j) edges.push_back(mn + (mx - mn) * (static_cast<double>(j) / kSlices));
    edges.push_back(mx);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<std::uint64_t> counts(edges.size() + 1, 0);
    each([&](double x) {
        if (in(x)) ++counts[static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin())];
    });
    const auto lower = [&](std::size_t b) { return b == 0 ? lo : edges[b - 1]; };
    const auto upper = [&](std::size_t b) { return b == edges.size() ? hi : edges[b]; };
    double d = 0.0;
    std::uint64_t rank = first;
    for (std::size_t b = 0; b < counts.size();) {
        std::size_t e = b;
        std::uint64_t sum = 0;
        while (e < counts.size() && (e == b || sum + counts[e] <= memory)) sum += counts[e++];
        if (sum > 0) d = std::max(d, ks_in_range(each, lower(b), upper(e - 1), rank, sum, total, dist, memory));
        rank += sum;
        b = e;
    }
    return d;
}

template <int D>
class Streamer {
public:
    Streamer(const Survey& s, const ValidationOptions& options, const StreamedValidationOptions& so)
        : s_(s), o_(options), so_(so), box_(s.summary.box), n_(s.n),
          reach_(reach_of(box_, D, options, s.rmax)), cos_rolling_(detail::rolling_cosine(options.rolling_angle)) {
        constexpr std::uint64_t kMaxCells = (std::uint64_t{1} << kBits) - 1;
        for (int a = 0; a < D; ++a) {
            const double L = box_.extent(a);
            wraps_[a] = box_.wraps(a) && std::isfinite(L) && L > 0.0;
            if (wraps_[a]) {
                const double m = std::clamp(std::floor(L / reach_.window), 1.0, static_cast<double>(kMaxCells));
                cells_[a] = static_cast<std::uint64_t>(m);
                side_[a] = L / m;
                origin_[a] = 0.0;
            } else {
                cells_[a] = kMaxCells;
                side_[a] = reach_.window;
                origin_[a] = s.lowest[a];
            }
        }
        map_.reset(1024);
    }

    StreamedValidation run() {
        ParticleFileReader particles(s_.files.particles);
        ContactFileReader contacts(s_.files.contacts, n_, D);
        Edge edge{};
        bool have_edge = next_edge(contacts, edge);
        wall_cursor_.assign(s_.wall_rows.size(), 0);
        const RadiusDistribution* dist = o_.radii;
        std::vector<std::uint32_t> listed;
        for (std::uint64_t i = 0; i < n_; ++i) {
            if (i % so_.block == 0) trim(s_.low_from[static_cast<std::size_t>(i / so_.block)]);
            Kept<D> k{};
            if (!particles.next(k.c, k.r)) throw InputError(s_.files.particles + " changed while being read");
            k.id = static_cast<std::uint32_t>(i);
            k.rho = o_.neck > 0.0 ? contact_radius(k.r, o_.neck) : k.r;
            k.cell = cell_of(k.c);
            listed.clear();
            while (have_edge && edge.row == i) {
                listed.push_back(edge.col);
                have_edge = next_edge(contacts, edge);
            }
            check(k, listed);
            if (dist != nullptr) radii_of(*dist, k);
            insert(k);
        }
        return finish(particles);
    }

private:
    static constexpr int kBits = 64 / D;

    bool next_edge(ContactFileReader& c, Edge& e) {
        // Pass 1 checked the order; duplicates dropped as the loader does.
        Edge f{};
        while (c.next(f)) {
            if (have_prev_ && f.row == prev_.row && f.col == prev_.col) continue;
            have_prev_ = true;
            prev_ = f;
            if (f.row >= n_) return false;  // the wall rows: kept from pass 1
            e = f;
            return true;
        }
        return false;
    }

    std::uint64_t cell_of(const double* c) const noexcept {
        std::uint64_t key = 0;
        for (int a = 0; a < D; ++a) {
            double u;
            if (wraps_[a]) {
                const double L = box_.extent(a);
                u = (c[a] - L * std::floor(c[a] / L)) / side_[a];
            } else {
                u = (c[a] - origin_[a]) / side_[a];
            }
            u = std::clamp(std::floor(u), 0.0, static_cast<double>(cells_[a] - 1));
            key |= static_cast<std::uint64_t>(u) << (kBits * a);
        }
        return key;
    }

    void insert(const Kept<D>& k) {
        window_.push_back(k);
        std::uint32_t* head = map_.find(k.cell, true);
        window_.back().next = *head;
        *head = static_cast<std::uint32_t>(window_.size() - 1);
        peak_ = std::max(peak_, window_.size());
    }

    /// Drops the particles no later one can reach (see the top of the file).
    void trim(double low) {
        const double window = reach_.window;
        std::size_t w = 0;
        for (const Kept<D>& k : window_)
            if (!(k.c[D - 1] + window < low)) window_[w++] = k;
        window_.resize(w);
        map_.reset(window_.size());
        std::vector<Kept<D>> kept;
        kept.swap(window_);
        window_.reserve(kept.size() + so_.block);
        for (const Kept<D>& k : kept) insert(k);
    }

    /// Calls visit(kept) for every kept particle in the cells around c.
    template <class Visit>
    void around(const Kept<D>& p, Visit&& visit) {
        constexpr int kNeighbours = D == 3 ? 27 : 9;
        constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
        std::uint64_t seen[kNeighbours];
        int count = 0;
        for (int o = 0; o < kNeighbours; ++o) {
            std::uint64_t key = 0;
            bool ok = true;
            int rest = o;
            for (int a = 0; a < D && ok; ++a) {
                const int off = rest % 3 - 1;
                rest /= 3;
                std::int64_t c = static_cast<std::int64_t>((p.cell >> (kBits * a)) & kMask) + off;
                const auto m = static_cast<std::int64_t>(cells_[a]);
                if (wraps_[a])
                    c = (c % m + m) % m;
                else if (c < 0 || c >= m)
                    ok = false;
                key |= static_cast<std::uint64_t>(c) << (kBits * a);
            }
            if (!ok || std::find(seen, seen + count, key) != seen + count) continue;
            seen[count++] = key;
            const std::uint32_t* head = map_.find(key, false);
            for (std::uint32_t t = head ? *head : CellMap::kNone; t != CellMap::kNone; t = window_[t].next)
                visit(window_[t]);
        }
    }

    std::string desc(const Kept<D>& k) const { return particle_desc(D, k.id, k.c, k.r); }

    void check(const Kept<D>& p, std::vector<std::uint32_t>& listed) {
        const std::uint64_t i = p.id;
        // Walls, as validate: inside, the wall contacts, the floor and side supports.
        std::vector<std::uint32_t> others;
        std::vector<std::array<double, 3>> normals, centres;
        int cylinder_wall = -1;
        bool on_floor = false;
        Contact wall_contact[6] = {};
        double wall_gap[6] = {};
        bool tested[6] = {};
        wall_tests<D>(
            box_, p.c, p.r, reach_, [&](auto&& what) { inside_.fail([&] { return desc(p) + what(); }); },
            [&](Wall w, int offset, double g, Contact k, bool reaches) {
                tested[offset] = true;
                wall_contact[offset] = k;
                wall_gap[offset] = g;
                if (!reaches) return;
                if (w == Wall::Floor) {
                    on_floor = true;
                } else if (w != Wall::Lid) {
                    others.push_back(static_cast<std::uint32_t>(n_ + static_cast<std::uint64_t>(offset)));
                    if (box_.cylinder && w == Wall::Left) cylinder_wall = static_cast<int>(normals.size());
                    normals.push_back(box_.wall_normal(w, p.c));
                    centres.push_back({0.0, 0.0, 0.0});
                }
            });
        // Earlier particles.
        struct Hit {
            std::uint32_t j;
            double depth;
        };
        std::vector<Hit> overlaps;
        definite_.clear();
        ambiguous_.clear();
        around(p, [&](const Kept<D>& q) {
            const double s = q.rho + p.rho;
            const PairTest t = pair_test<D>(box_, q.c, p.c, s, reach_);
            if (t.overlap) overlaps.push_back(Hit{q.id, s - t.d});
            if (t.contact == Contact::Definite) definite_.push_back(q.id);
            if (t.contact == Contact::Ambiguous) ambiguous_.push_back(q.id);
            if (t.support) {
                others.push_back(q.id);
                normals.push_back(support_normal<D>(box_, q.c, p.c));
                if constexpr (D == 3) centres.push_back({q.c[0], q.c[1], q.c[2]});
            }
        });
        std::sort(overlaps.begin(), overlaps.end(), [](const Hit& a, const Hit& b) { return a.j < b.j; });
        for (const Hit& h : overlaps)
            overlap_.fail([&] { return desc(p) + " overlaps " + desc(*find(h.j)) + " by " + num(h.depth); });

        bool valley = false;
        if constexpr (D == 3) valley = held_in_cylinder_valley(box_, p.c, normals, centres, cylinder_wall, cos_rolling_);
        if (o_.gravity && !on_floor && !held_up(normals, D, cos_rolling_) && !valley)
            stable_.fail([&] {
                std::sort(others.begin(), others.end());
                return unstable_text(D, desc(p), others.data(), others.size(), n_);
            });

        // Row i of the matrix (listed is sorted and unique: pass 1 checked).
        std::sort(definite_.begin(), definite_.end());
        std::sort(ambiguous_.begin(), ambiguous_.end());
        std::size_t a = 0, b = 0, c = 0;
        const auto where = [&](std::uint32_t j) { return node_name(D, i, n_) + " - " + node_name(D, j, n_); };
        while (a < definite_.size() || b < listed.size()) {
            if (b == listed.size() || (a < definite_.size() && definite_[a] < listed[b])) {
                ++missing_;
                if (missing_ex_.size() < kMaxExamples) missing_ex_.push_back(missing_text(where(definite_[a]), gap(p, *find(definite_[a])), o_.eps));
                ++a;
            } else if (a < definite_.size() && definite_[a] == listed[b]) {
                ++a;
                ++b;
            } else {
                while (c < ambiguous_.size() && ambiguous_[c] < listed[b]) ++c;
                if (!(c < ambiguous_.size() && ambiguous_[c] == listed[b])) {
                    ++extra_;
                    if (extra_ex_.size() < kMaxExamples) {
                        const Kept<D>* q = find(listed[b]);
                        if (q != nullptr) {
                            extra_ex_.push_back(extra_text(where(listed[b]), gap(p, *q), o_.eps));
                        } else {  // dropped from the window: its gap is found by a last pass
                            pending_.push_back(Pending{extra_ex_.size(), p, listed[b]});
                            extra_ex_.emplace_back();
                        }
                    }
                }
                ++b;
            }
        }
        // The wall rows' entries for particle i (rows n.., after every particle row).
        for (std::size_t w = 0; w < s_.wall_rows.size(); ++w) {
            const std::vector<std::uint32_t>& row = s_.wall_rows[w];
            const bool is_listed = wall_cursor_[w] < row.size() && row[wall_cursor_[w]] == i;
            if (is_listed) ++wall_cursor_[w];
            const Contact k = tested[w] ? wall_contact[w] : Contact::None;
            const auto text = [&] {
                return node_name(D, n_ + w, n_) + " - " + node_name(D, i, n_);
            };
            const double g = tested[w] ? wall_gap[w] : box_.gap(wall_at(static_cast<int>(w), D), p.c, p.r);
            if (k == Contact::Definite && !is_listed) {
                ++missing_;
                if (wall_missing_[w].size() < kMaxExamples) wall_missing_[w].push_back(missing_text(text(), g, o_.eps));
            } else if (is_listed && k == Contact::None) {
                ++extra_;
                if (wall_extra_[w].size() < kMaxExamples) wall_extra_[w].push_back(extra_text(text(), g, o_.eps));
            }
        }
    }

    double gap(const Kept<D>& row, const Kept<D>& col) const {
        double dv[D];
        return delta<D>(box_, col.c, row.c, dv) - row.rho - col.rho;
    }

    /// A kept particle by id (the window is in id order), or null.
    const Kept<D>* find(std::uint32_t id) const {
        const auto it = std::lower_bound(window_.begin(), window_.end(), id,
                                         [](const Kept<D>& k, std::uint32_t v) { return k.id < v; });
        return it != window_.end() && it->id == id ? &*it : nullptr;
    }

    void radii_of(const RadiusDistribution& dist, const Kept<D>& p) {
        const std::string problem = radius_problem(dist, p.r);
        if (!problem.empty()) radii_.fail([&] { return desc(p) + problem; });
        if (!o_.draws_known || undrawn_) return;
        // The placed radii, in order, among the attempts' draws.
        while (attempt_ < o_.attempts)
            if (detail::attempt_radius(dist, o_.seed, attempt_++) == p.r) return;
        undrawn_ = true;
        undrawn_text_ = undrawn_text(D, desc(p), o_);
    }

    StreamedValidation finish(ParticleFileReader& particles) {
        double c[3];
        double r = 0.0;
        if (particles.next(c, r)) throw InputError(s_.files.particles + " changed while being read");
        // The gaps of the extra contacts against dropped particles.
        if (!pending_.empty()) {
            ParticleFileReader again(s_.files.particles);
            std::uint32_t id = 0;
            while (again.next(c, r)) {
                for (const Pending& q : pending_) {
                    if (q.col != id) continue;
                    Kept<D> k{};
                    k.id = id;
                    for (int a = 0; a < D; ++a) k.c[a] = c[a];
                    k.rho = o_.neck > 0.0 ? contact_radius(r, o_.neck) : r;
                    extra_ex_[q.slot] = extra_text(node_name(D, q.row.id, n_) + " - " + node_name(D, id, n_),
                                                   gap(q.row, k), o_.eps);
                }
                ++id;
            }
        }
        // The wall rows come after every particle row.
        for (std::size_t w = 0; w < s_.wall_rows.size(); ++w) {
            for (const std::string& t : wall_missing_[w])
                if (missing_ex_.size() < kMaxExamples) missing_ex_.push_back(t);
            for (const std::string& t : wall_extra_[w])
                if (extra_ex_.size() < kMaxExamples) extra_ex_.push_back(t);
        }
        matrix_check(matrix_.get(), missing_, extra_, 0, 0, missing_ex_, extra_ex_, {});
        if (!o_.gravity) {
            stable_.get().not_checked = "rsa";
            stable_.get().not_applicable = true;
        }

        StreamedValidation out;
        out.dimension = D;
        out.particles = n_;
        out.contacts = s_.contacts;
        out.peak_window = peak_;
        ValidationReport& report = out.report;
        report.checks.push_back(std::move(inside_.get()));
        report.checks.push_back(std::move(overlap_.get()));
        report.checks.push_back(std::move(stable_.get()));
        report.checks.push_back(std::move(matrix_.get()));
        if (o_.radii != nullptr) {
            const RadiusDistribution& dist = *o_.radii;
            if (undrawn_) radii_.fail([&] { return undrawn_text_; });
            if (continuous(dist)) {
                const std::string& path = s_.files.particles;
                const std::uint64_t m = o_.draws_known ? o_.attempts : n_;
                // The sample: every attempt's draw, else the placed radii.
                auto each = [&](auto&& visit) {
                    if (o_.draws_known) {
                        for (std::uint64_t k = 0; k < o_.attempts; ++k) visit(detail::attempt_radius(dist, o_.seed, k));
                    } else {
                        ParticleFileReader file(path);
                        double cc[3], rr = 0.0;
                        while (file.next(cc, rr)) visit(rr);
                    }
                };
                if (m >= 50) {
                    const double d = ks_in_range(each, -INFINITY, INFINITY, 0, m, m, dist, so_.ks_memory);
                    const std::string failure = ks_failure(d, static_cast<std::size_t>(m), D, dist, o_);
                    if (!failure.empty()) radii_.fail([&] { return failure; });
                }
            }
            report.checks.push_back(std::move(radii_.get()));
        }
        return out;
    }

    struct Pending {
        std::size_t slot;
        Kept<D> row;
        std::uint32_t col;
    };

    const Survey& s_;
    const ValidationOptions& o_;
    const StreamedValidationOptions& so_;
    const Container& box_;
    const std::uint64_t n_;
    const Reach reach_;
    const double cos_rolling_;  // held_up's (rolling_cosine)
    bool wraps_[D] = {};
    std::uint64_t cells_[D] = {};
    double side_[D] = {}, origin_[D] = {};

    std::vector<Kept<D>> window_;
    CellMap map_;
    std::size_t peak_ = 0;
    Edge prev_{};
    bool have_prev_ = false;
    std::vector<std::size_t> wall_cursor_;
    std::vector<std::uint32_t> definite_, ambiguous_;

    CheckBuilder inside_{"inside"}, overlap_{"overlap"}, stable_{"stable"}, matrix_{"matrix"}, radii_{"radii"};
    std::size_t missing_ = 0, extra_ = 0;
    std::vector<std::string> missing_ex_, extra_ex_;
    std::vector<std::string> wall_missing_[6], wall_extra_[6];
    std::vector<Pending> pending_;
    std::uint64_t attempt_ = 0;
    bool undrawn_ = false;
    std::string undrawn_text_;
};

std::string box_text(const Container& box) {
    return text_17g(box.width) + (box.dimension == 3 ? " x " + text_17g(box.depth) : std::string()) + " x " +
           (box.has_lid() ? text_17g(box.height) : std::string("open top"));
}
const char* noun_of(int dimension) { return dimension == 3 ? "spheres (3D)" : "discs (2D)"; }

/// Pass 1, with load_folder's checks in its order.
Survey survey(const std::string& dir_name, std::size_t block) {
    const fs::path dir(dir_name);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError("'" + dir_name + "' is not a folder");
    Survey s;
    const fs::path summary = dir / "summary.json";
    if (!fs::exists(summary, ec))
        throw InputError("'" + dir_name + "' has no summary.json: streamed validation needs a folder of `pourpack generate`");
    s.summary = parse_summary(io::read_text_file(summary.string()), summary.string());
    const Container& box = s.summary.box;
    check_box(box, "'" + dir_name + "'");
    s.files = folder_files(dir);
    if (s.files.particles.empty()) throw InputError("'" + dir_name + "' has neither particles.csv nor particles.npy");

    ParticleFileReader particles(s.files.particles);
    const int dim = particles.dimension();
    const int up = dim - 1;
    std::string outside;  // the first particle finish() refuses
    std::vector<double> block_low;
    double c[3] = {0.0, 0.0, 0.0}, r = 0.0;
    s.rmin = INFINITY;
    s.rmax = 0.0;
    for (std::uint64_t i = 0; particles.next(c, r); ++i) {
        if (i > std::numeric_limits<std::uint32_t>::max())
            throw InputError(s.files.particles + ": more particles than 32-bit node numbers allow");
        s.rmin = std::min(s.rmin, r);
        s.rmax = std::max(s.rmax, r);
        for (int a = 0; a < dim; ++a) s.lowest[a] = std::min(s.lowest[a], c[a]);
        if (i % block == 0) block_low.push_back(INFINITY);
        block_low.back() = std::min(block_low.back(), c[up] - r);
        ++s.n;
        if (!outside.empty() || dim != box.dimension) continue;
        const auto particle = [&] {
            std::string at = "(";
            at += text_17g(c[0]);
            for (int a = 1; a <= up; ++a) at += ", " + text_17g(c[a]);
            return s.files.particles + ": particle " + std::to_string(i + 1) + " at " + at + ") of radius " + text_17g(r);
        };
        bool beyond = false, out = false;
        for (int a = 0; a <= up; ++a) {
            beyond = beyond || !std::isfinite(c[a] + r) || !std::isfinite(c[a] - r);
            out = out || c[a] + r < 0.0 || ((a < up || box.has_lid()) && c[a] - r > box.extent(a));
        }
        if (beyond)
            outside = particle() + " reaches beyond the largest number";
        else if (out)
            outside = particle() + " lies wholly outside the box " + box_text(box);
    }
    if (s.n == 0) s.rmin = 0.0;
    s.dimension = dim;
    if (dim != box.dimension)
        throw InputError(s.files.particles + " holds " + noun_of(dim) + " but summary.json says dimension " +
                         std::to_string(box.dimension));
    if (s.summary.has_n && s.summary.n != s.n)
        throw InputError(s.files.particles + " holds " + std::to_string(s.n) + " particles, summary.json says n = " +
                         std::to_string(s.summary.n));
    if (s.summary.rmax > 0.0 && s.n &&
        (s.rmax > s.summary.rmax * (1 + 1e-12) || s.rmin < s.summary.rmin * (1 - 1e-12)))
        throw InputError(s.files.particles + ": radii " + text_17g(s.rmin) + ".." + text_17g(s.rmax) +
                         " outside summary.json's rmin..rmax " + text_17g(s.summary.rmin) + ".." +
                         text_17g(s.summary.rmax));
    if (!outside.empty()) throw InputError(outside);
    const double eps = s.summary.eps, neck = s.summary.neck;
    if (!std::isfinite(eps) || eps < 0.0) throw InputError("eps must be a finite number >= 0, got " + text_17g(eps));
    if (!std::isfinite(neck) || neck < 0.0 || (s.n && neck >= s.rmin))
        throw InputError("neck must be >= 0 and below the smallest radius " + text_17g(s.rmin) + ", got " +
                         text_17g(neck));
    s.low_from.assign(block_low.size(), INFINITY);
    for (std::size_t b = block_low.size(); b-- > 0;)
        s.low_from[b] = std::min(block_low[b], b + 1 < block_low.size() ? s.low_from[b + 1] : INFINITY);

    // The contact file: checked whole, its order, its wall rows.
    if (s.files.contacts.empty()) throw InputError("validate: '" + dir_name + "' has neither contacts.mtx nor contacts.npy");
    ContactFileReader contacts(s.files.contacts, s.n, dim);
    const std::string& cf = s.files.contacts;
    std::string unsorted;
    Edge e{}, prev{};
    bool first = true;
    s.wall_rows.resize(static_cast<std::size_t>(wall_count(contacts.dimension())));
    while (contacts.next(e)) {
        const bool same = !first && e.row == prev.row && e.col == prev.col;
        if (!first && !same && (e.row < prev.row || (e.row == prev.row && e.col < prev.col)) && unsorted.empty())
            unsorted = cf + " " + contacts.where() + ": " + fs::path(cf).filename().string() +
                       " is not sorted by row (entry (" + std::to_string(std::uint64_t{e.row} + 1) + ", " +
                       std::to_string(std::uint64_t{e.col} + 1) + ") after (" + std::to_string(std::uint64_t{prev.row} + 1) +
                       ", " + std::to_string(std::uint64_t{prev.col} + 1) +
                       ")): streamed validation reads the rows in order, as generate writes them";
        if (same) continue;
        first = false;
        prev = e;
        ++s.contacts;
        if (e.row >= contacts.discs() && unsorted.empty())
            s.wall_rows[static_cast<std::size_t>(e.row - contacts.discs())].push_back(e.col);
    }
    if (contacts.discs() != s.n)
        throw InputError(cf + " has " + std::to_string(contacts.discs()) + " particle nodes, " + s.files.particles + " " +
                         std::to_string(s.n) + " particles");
    if (contacts.dimension() != box.dimension)
        throw InputError(cf + " is a " + std::to_string(contacts.dimension()) + "D matrix, the packing is " +
                         std::to_string(box.dimension) + "D");
    if (!unsorted.empty()) throw InputError(unsorted);
    return s;
}

}  // namespace streamed_validation

std::optional<std::uint64_t> generate_folder_count(const std::string& dir) {
    std::error_code ec;
    const fs::path summary = fs::path(dir) / "summary.json";
    if (!fs::is_directory(dir, ec) || !fs::exists(summary, ec)) return std::nullopt;
    const auto files = streamed_validation::folder_files(dir);
    if (files.particles.empty() || files.contacts.empty()) return std::nullopt;
    try {
        const FolderSummary s = parse_summary(io::read_text_file(summary.string()), summary.string());
        if (!s.has_n) return std::nullopt;
        return s.n;
    } catch (const InputError&) {
        return std::nullopt;  // the loader will say what is wrong
    }
}

StreamedValidation validate_streamed(const std::string& dir, const StreamedValidationOptions& so) {
    using namespace streamed_validation;
    StreamedValidationOptions o = so;
    o.block = std::max<std::size_t>(o.block, 1);
    o.ks_memory = std::max<std::size_t>(o.ks_memory, 1);
    const Survey s = survey(dir, o.block);
    ValidationOptions options;
    options.eps = s.summary.eps;
    options.neck = s.summary.neck;
    const SummaryChecks from_summary = summary_checks(s.summary.json);
    from_summary.apply(options);
    StreamedValidation out =
        s.dimension == 3 ? Streamer<3>(s, options, o).run() : Streamer<2>(s, options, o).run();
    out.radii_not_checked = from_summary.radii_not_checked;
    return out;
}

}  // namespace pourpack
