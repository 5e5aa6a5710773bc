// Newman-Ziff percolation (M. E. J. Newman, R. M. Ziff, Phys. Rev. E 64,
// 016706, 2001): the sites (or bonds) are occupied one at a time in a random
// order and clusters are merged with a union-find, so one sweep gives the
// microcanonical observables at every number k of occupied elements.
// Averaging over runs and convolving with binomial weights gives the
// canonical curves at any p.
#include <algorithm>
#include <array>
#include <bit>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "percolation/fractal.hpp"
#include "percolation/random_order.hpp"
#include "pourpack/statistics.hpp"
#include "percolation/sweep_network.hpp"
#include "percolation/union_find.hpp"
#include "pourpack/error.hpp"
#include "pourpack/percolation/newman_ziff.hpp"
#include "pourpack/random.hpp"

namespace pourpack {

using namespace percolation_detail;

const char* mode_name(PercolationMode m) noexcept { return m == PercolationMode::Site ? "site" : "bond"; }

const char* direction_name(SpanDirection d) noexcept {
    switch (d) {
        case SpanDirection::Vertical: return "vertical";
        case SpanDirection::Horizontal: return "horizontal";
        case SpanDirection::Depth: return "depth";
    }
    return "?";
}

std::optional<SpanDirection> parse_direction(std::string_view name, int dimension) noexcept {
    std::optional<SpanDirection> d;
    if (name == "vertical") d = SpanDirection::Vertical;
    else if (name == "horizontal" || name == "x") d = SpanDirection::Horizontal;
    else if (name == "depth") d = SpanDirection::Depth;
    else if (name == "y") d = dimension == 3 ? SpanDirection::Depth : SpanDirection::Vertical;
    else if (name == "z" && dimension == 3) d = SpanDirection::Vertical;
    if (d && !direction_exists(*d, dimension)) return std::nullopt;
    return d;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint64_t kSandboxStream = 0x5A4DB0C5EED5A4DBULL;

std::size_t dir_index(SpanDirection d) noexcept { return static_cast<std::size_t>(d); }

/// One random order, swept step by step.
class Sweep {
public:
    Sweep(const SweepNetwork& net, PercolationMode mode, std::uint64_t seed)
        : net_(net), site_(mode == PercolationMode::Site), uf_(net.n, net.wrapping) {
        SplitMix64 rng(seed);
        order_.resize(site_ ? net.n : net.bonds.size());
        for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
        shuffle(order_, rng);
        if (site_) {
            present_.assign(net.n, 0);
        } else {
            for (std::size_t i = 0; i < net.n; ++i) uf_.make(static_cast<std::uint32_t>(i), 0);
            sum_sq_ = net.n;
            largest_ = net.n > 0 ? 1 : 0;
            present_count_ = net.n;
        }
    }

    std::size_t total() const noexcept { return order_.size(); }
    std::size_t done() const noexcept { return k_; }

    /// Occupies the next element; returns the walls now touched by the
    /// cluster that changed (the only one whose walls can have changed).
    std::uint8_t step() noexcept {
        const std::uint32_t item = order_[k_++];
        std::uint32_t root;
        if (site_) {
            const std::uint32_t i = item;
            uf_.make(i, net_.walls[i]);
            present_[i] = 1;
            ++present_count_;
            ++sum_sq_;
            root = i;
            if (net_.wrapping) {
                for (std::uint32_t s = net_.start[i]; s < net_.start[i + 1]; ++s) {
                    const std::uint32_t j = net_.adjacent[s];
                    if (!present_[j]) continue;
                    Shift si, sj;
                    const std::uint32_t ri = uf_.find(i, si), rj = uf_.find(j, sj);
                    root = join(ri, si, rj, sj, net_.adjacent_shift[s]);
                }
            } else {
                for (std::uint32_t s = net_.start[i]; s < net_.start[i + 1]; ++s) {
                    const std::uint32_t j = net_.adjacent[s];
                    if (!present_[j]) continue;
                    const std::uint32_t rj = uf_.find(j);
                    if (rj != root) root = merge(root, rj);
                }
            }
        } else {
            const auto& b = net_.bonds[item];
            if (b[1] >= net_.n) {
                root = uf_.find(b[0]);
                uf_.add_walls(root, net_.wall_bits[b[1] - net_.n]);
            } else if (net_.wrapping) {
                Shift sa, sb;
                const std::uint32_t ra = uf_.find(b[0], sa), rb = uf_.find(b[1], sb);
                root = join(ra, sa, rb, sb, net_.bond_shift[item]);
            } else {
                root = uf_.find(b[0]);
                const std::uint32_t rb = uf_.find(b[1]);
                if (rb != root) root = merge(root, rb);
            }
        }
        if (uf_.size(root) > largest_) {
            largest_ = uf_.size(root);
            largest_root_ = root;
        }
        return uf_.walls(root);
    }

    std::uint32_t largest() const noexcept { return largest_; }

    /// S: sum of s^2 over s over every cluster but the largest.
    double mean_finite() const noexcept {
        const std::uint64_t rest = present_count_ - largest_;
        if (rest == 0) return 0.0;
        const std::uint64_t big = std::uint64_t{largest_} * largest_;
        return static_cast<double>(sum_sq_ - big) / static_cast<double>(rest);
    }

    bool present(std::uint32_t i) const noexcept { return !site_ || present_[i] != 0; }

    /// Adds one to counts[s] for every cluster of s discs; returns the number
    /// of clusters.
    std::size_t histogram(std::vector<std::uint64_t>& counts) {
        std::size_t clusters = 0;
        for (std::uint32_t i = 0; i < net_.n; ++i) {
            if (!present(i) || uf_.find(i) != i) continue;
            ++counts[uf_.size(i)];
            ++clusters;
        }
        return clusters;
    }

    /// The discs of the largest cluster (empty when nothing is occupied).
    std::vector<std::uint32_t> largest_members() {
        std::vector<std::uint32_t> m;
        if (largest_ == 0) return m;
        const std::uint32_t root = uf_.find(largest_root_);
        m.reserve(largest_);
        for (std::uint32_t i = 0; i < net_.n; ++i)
            if (present(i) && uf_.find(i) == root) m.push_back(i);
        return m;
    }

private:
    std::uint32_t merge(std::uint32_t ra, std::uint32_t rb) noexcept {
        // (a + b)^2 - a^2 - b^2
        sum_sq_ += 2 * std::uint64_t{uf_.size(ra)} * uf_.size(rb);
        return uf_.unite_roots(ra, rb);
    }

    /// merge() with the image shifts of a periodic box; ra == rb allowed (a
    /// contact inside one cluster, which may close a loop around the box).
    std::uint32_t join(std::uint32_t ra, Shift sa, std::uint32_t rb, Shift sb, Shift k) noexcept {
        if (ra != rb) sum_sq_ += 2 * std::uint64_t{uf_.size(ra)} * uf_.size(rb);
        return uf_.join(ra, sa, rb, sb, k);
    }

    const SweepNetwork& net_;
    bool site_;
    UnionFind uf_;
    std::vector<std::uint32_t> order_;
    std::vector<std::uint8_t> present_;
    std::size_t k_ = 0;
    std::uint64_t present_count_ = 0;
    std::uint64_t sum_sq_ = 0;
    std::uint32_t largest_ = 0;
    std::uint32_t largest_root_ = 0;
};

/// Binomial weights C(N,k) p^k (1-p)^(N-k) over k = 0..N, by the ratio
/// recursion outwards from the mode (no factorials, no underflow of the
/// terms that matter); terms below 1e-20 of the mode are dropped.
void binomial_weights(std::size_t N, double p, std::vector<double>& w, std::size_t& lo, std::size_t& hi) {
    w.assign(N + 1, 0.0);
    if (p <= 0.0) {
        w[0] = 1.0;
        lo = hi = 0;
        return;
    }
    if (p >= 1.0) {
        w[N] = 1.0;
        lo = hi = N;
        return;
    }
    const double q = 1.0 - p;
    const auto mode = std::min(N, static_cast<std::size_t>(std::floor(static_cast<double>(N + 1) * p)));
    constexpr double cut = 1e-20;
    w[mode] = 1.0;
    double sum = 1.0;
    hi = mode;
    for (std::size_t k = mode; k < N; ++k) {
        const double next = w[k] * static_cast<double>(N - k) / static_cast<double>(k + 1) * (p / q);
        if (next < cut) break;
        w[k + 1] = next;
        sum += next;
        hi = k + 1;
    }
    lo = mode;
    for (std::size_t k = mode; k > 0; --k) {
        const double next = w[k] * static_cast<double>(k) / static_cast<double>(N - k + 1) * (q / p);
        if (next < cut) break;
        w[k - 1] = next;
        sum += next;
        lo = k - 1;
    }
    for (std::size_t k = lo; k <= hi; ++k) w[k] /= sum;
}

void check_probability(double p, const char* name) {
    if (!std::isnan(p) && !(p >= 0.0 && p <= 1.0))
        throw InputError(std::string("percolation: ") + name + " " + std::to_string(p) + " is not in [0, 1]");
}

void check_options(const PercolationOptions& o) {
    if (o.runs == 0) throw InputError("percolation: runs must be at least 1");
    if (o.points < 2) throw InputError("percolation: points " + std::to_string(o.points) + " is below 2");
    if (o.directions.empty()) throw InputError("percolation: no direction asked");
    for (std::size_t i = 0; i < o.directions.size(); ++i) {
        if (static_cast<std::size_t>(o.directions[i]) >= kSpanDirections)
            throw InputError("percolation: direction " + std::to_string(static_cast<int>(o.directions[i])) +
                             " is not one");
        for (std::size_t j = 0; j < i; ++j)
            if (o.directions[j] == o.directions[i])
                throw InputError(std::string("percolation: direction ") + direction_name(o.directions[i]) +
                                 " given twice");
    }
    check_probability(o.cluster_sizes_at, "cluster_sizes_at");
    check_probability(o.fractal_at, "fractal_at");
    if (!(o.fit_min > 0.0) || !std::isfinite(o.fit_min))
        throw InputError("percolation: fit_min " + std::to_string(o.fit_min) + " is not a positive number");
    if (!(o.fit_max > 0.0 && o.fit_max <= 1.0))
        throw InputError("percolation: fit_max " + std::to_string(o.fit_max) + " is not in (0, 1]");
}

std::size_t occupied_for(double p, std::size_t N) {
    return std::min(N, static_cast<std::size_t>(std::llround(p * static_cast<double>(N))));
}

}  // namespace

Percolation::Percolation(PercolationOptions options) : options_(std::move(options)) { check_options(options_); }

bool Percolation::measured(SpanDirection d) const noexcept {
    return std::find(options_.directions.begin(), options_.directions.end(), d) != options_.directions.end();
}

const ThresholdEstimate& Percolation::threshold() const noexcept { return threshold(options_.directions[0]); }

const ThresholdEstimate& Percolation::threshold(SpanDirection d) const noexcept {
    return thresholds_[dir_index(d)];
}

const std::vector<double>& Percolation::run_thresholds(SpanDirection d) const noexcept {
    return run_thresholds_[dir_index(d)];
}

void Percolation::compute(const ContactGraph& graph, std::span<const double> x, std::span<const double> y) {
    const bool have_positions = !x.empty() || !y.empty();
    if (have_positions && (x.size() != graph.discs() || y.size() != graph.discs()))
        throw InputError("percolation: positions of " + std::to_string(x.size()) + " and " +
                         std::to_string(y.size()) + " discs for a graph of " + std::to_string(graph.discs()));
    NetworkGeometry geometry = NetworkGeometry::plane(x, y);
    geometry.dimension = have_positions ? 2 : graph.dimension();
    compute(graph, geometry);
}

namespace {

// ---------------------------------------------------------------- exact sums
// Every sum over runs is exact, so a split of the runs over threads or
// processes (PercolationJob) cannot change a bit. The largest cluster, the
// cluster counts and the fractal profiles (masses, box counts) are integers.
// S = sum' s^2 / sum' s is 0 or at least 1 (every s^2 >= s), so as a double
// its ulp is at least 2^-52: S * 2^52 is an integer, below 2^84 for n < 2^32,
// and it is summed as an unsigned 128-bit integer and rounded once at the end.
__extension__ typedef unsigned __int128 FixedSum;
constexpr double kFixedScale = 0x1p52;

inline void add_fixed(FixedSum& sum, double s) noexcept {
    const double scaled = s * kFixedScale;  // exact: a power of two
    if (scaled < 0x1p64) sum += static_cast<std::uint64_t>(scaled);
    else sum += static_cast<FixedSum>(scaled);
}

double fixed_value(FixedSum sum) noexcept { return static_cast<double>(sum) / kFixedScale; }

/// Pass 1 over a block of runs: the microcanonical sums by k, and each run's
/// first spanning.
struct OrderSums {
    std::size_t runs = 0;
    std::vector<std::uint64_t> largest;  // by k: the largest cluster, summed over runs
    std::vector<FixedSum> finite;        // by k: S * 2^52, summed over runs
    std::array<std::vector<std::uint64_t>, kSpanDirections> first;  // per run: k of the first spanning, 0: never

    void add(const OrderSums& o) {
        if (o.largest.size() != largest.size() || o.finite.size() != finite.size())
            throw std::runtime_error("percolation: the processes' sums are of different networks");
        runs += o.runs;
        for (std::size_t k = 0; k < largest.size(); ++k) {
            largest[k] += o.largest[k];
            finite[k] += o.finite[k];
        }
        for (std::size_t d = 0; d < kSpanDirections; ++d) first[d].insert(first[d].end(), o.first[d].begin(), o.first[d].end());
    }
};

/// One fit's sums: the run-summed profile and its weights, and each run's
/// own slope in run order.
struct FitSums {
    std::vector<double> sum, count, slopes;
};

/// Pass 2 over a block of runs: the cluster sizes and the fractal profiles
/// at their p.
struct ClusterSums {
    std::size_t runs = 0;
    std::vector<std::uint64_t> counts;  // clusters of s discs, summed over runs
    std::uint64_t clusters = 0, largest = 0, fractal_runs = 0, mass = 0;
    std::array<FitSums, 3> fits;  // sandbox, centre, boxes

    void add(const ClusterSums& o) {
        bool same = o.counts.size() == counts.size();
        for (std::size_t f = 0; f < fits.size(); ++f) same = same && o.fits[f].sum.size() == fits[f].sum.size();
        if (!same) throw std::runtime_error("percolation: the processes' sums are of different networks");
        runs += o.runs;
        for (std::size_t s = 0; s < counts.size(); ++s) counts[s] += o.counts[s];
        clusters += o.clusters;
        largest += o.largest;
        fractal_runs += o.fractal_runs;
        mass += o.mass;
        for (std::size_t f = 0; f < fits.size(); ++f) {
            for (std::size_t j = 0; j < fits[f].sum.size(); ++j) {
                fits[f].sum[j] += o.fits[f].sum[j];  // integers: exact
                fits[f].count[j] += o.fits[f].count[j];
            }
            fits[f].slopes.insert(fits[f].slopes.end(), o.fits[f].slopes.begin(), o.fits[f].slopes.end());
        }
    }
};

// ------------------------------------------------------------ the sums' bytes
// What the processes of a job exchange: fixed-width little-endian words.
class SumsWriter {
public:
    void word(std::uint64_t v) {
        for (int b = 0; b < 8; ++b) bytes_.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
    }
    void number(double v) { word(std::bit_cast<std::uint64_t>(v)); }
    void fixed(FixedSum v) {
        word(static_cast<std::uint64_t>(v));
        word(static_cast<std::uint64_t>(v >> 64));
    }
    template <class T, class F>
    void list(const std::vector<T>& v, F put) {
        word(v.size());
        for (const T& x : v) put(x);
    }
    void words(const std::vector<std::uint64_t>& v) { list(v, [this](std::uint64_t x) { word(x); }); }
    void numbers(const std::vector<double>& v) { list(v, [this](double x) { number(x); }); }
    std::string take() { return std::move(bytes_); }

private:
    std::string bytes_;
};

class SumsReader {
public:
    SumsReader(std::string_view bytes, std::string who) : bytes_(bytes), who_(std::move(who)) {}
    std::uint64_t word() {
        if (bytes_.size() - at_ < 8) fail();
        std::uint64_t v = 0;
        for (int b = 0; b < 8; ++b) v |= std::uint64_t{static_cast<unsigned char>(bytes_[at_ + static_cast<std::size_t>(b)])} << (8 * b);
        at_ += 8;
        return v;
    }
    double number() { return std::bit_cast<double>(word()); }
    FixedSum fixed() {
        const FixedSum lo = word();
        return lo | (static_cast<FixedSum>(word()) << 64);
    }
    /// A list's length, checked against what is left (each item >= `item` bytes).
    std::size_t length(std::size_t item) {
        const std::uint64_t n = word();
        if (n > (bytes_.size() - at_) / item) fail();
        return static_cast<std::size_t>(n);
    }
    std::vector<std::uint64_t> words() {
        std::vector<std::uint64_t> v(length(8));
        for (auto& x : v) x = word();
        return v;
    }
    std::vector<double> numbers() {
        std::vector<double> v(length(8));
        for (auto& x : v) x = number();
        return v;
    }
    void end() const {
        if (at_ != bytes_.size()) fail();
    }
    [[noreturn]] void fail() const { throw std::runtime_error("percolation: " + who_ + " sent malformed sums"); }

private:
    std::string_view bytes_;
    std::string who_;
    std::size_t at_ = 0;
};

std::string encode(const OrderSums& s) {
    SumsWriter w;
    w.word(s.runs);
    w.words(s.largest);
    w.list(s.finite, [&w](FixedSum x) { w.fixed(x); });
    for (const auto& f : s.first) w.words(f);
    return w.take();
}

void decode(SumsReader& r, OrderSums& s) {
    s.runs = r.word();
    s.largest = r.words();
    s.finite.resize(r.length(16));
    for (auto& x : s.finite) x = r.fixed();
    if (s.finite.size() != s.largest.size()) r.fail();
    for (auto& f : s.first) {
        f = r.words();
        if (!f.empty() && f.size() != s.runs) r.fail();
    }
    r.end();
}

std::string encode(const ClusterSums& s) {
    SumsWriter w;
    w.word(s.runs);
    w.words(s.counts);
    for (std::uint64_t v : {s.clusters, s.largest, s.fractal_runs, s.mass}) w.word(v);
    for (const FitSums& f : s.fits) {
        w.numbers(f.sum);
        w.numbers(f.count);
        w.numbers(f.slopes);
    }
    return w.take();
}

void decode(SumsReader& r, ClusterSums& s) {
    s.runs = r.word();
    s.counts = r.words();
    s.clusters = r.word();
    s.largest = r.word();
    s.fractal_runs = r.word();
    s.mass = r.word();
    for (FitSums& f : s.fits) {
        f.sum = r.numbers();
        f.count = r.numbers();
        f.slopes = r.numbers();
        if (f.count.size() != f.sum.size()) r.fail();
    }
    r.end();
}

// --------------------------------------------------------- spreading the runs
/// The sums of runs [first, last), `block(a, b)` computing those of [a, b),
/// over `threads` threads in contiguous blocks, added in run order.
template <class Sums>
Sums sum_over_threads(std::size_t first, std::size_t last, unsigned threads,
                      const std::function<Sums(std::size_t, std::size_t)>& block) {
    const std::size_t len = last - first;
    const std::size_t T = std::max<std::size_t>(1, std::min<std::size_t>(threads, len));
    if (T == 1) return block(first, last);
    std::vector<Sums> parts(T);
    std::vector<std::exception_ptr> errors(T);
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < T; ++t)
        pool.emplace_back([&, t] {
            try {
                parts[t] = block(first + len * t / T, first + len * (t + 1) / T);
            } catch (...) {
                errors[t] = std::current_exception();
            }
        });
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    Sums all = std::move(parts[0]);
    for (std::size_t t = 1; t < T; ++t) all.add(parts[t]);
    return all;
}

/// This process's sums, `local()`, added to every other process's through
/// the job's all-gather (in process order, the order of the runs), or alone
/// without one. A process whose local() threw makes every process throw.
template <class Sums>
Sums sum_over_processes(const PercolationJob& job, const std::function<Sums()>& local) {
    if (!job.all_gather) return local();
    std::string payload;
    try {
        payload = "K" + encode(local());
    } catch (const std::exception& e) {
        std::string what = e.what();
        payload = "E" + what;
    }
    const std::vector<std::string> all = job.all_gather(payload);
    std::optional<Sums> total;
    for (std::size_t p = 0; p < all.size(); ++p) {
        const std::string who = "process " + std::to_string(p + 1) + " of " + std::to_string(all.size());
        if (all[p].empty() || (all[p][0] != 'K' && all[p][0] != 'E'))
            throw std::runtime_error("percolation: " + who + " sent malformed sums");
        if (all[p][0] == 'E') throw std::runtime_error("percolation: " + who + " failed: " + all[p].substr(1));
        SumsReader r(std::string_view(all[p]).substr(1), who);
        Sums sums;
        decode(r, sums);
        if (total) total->add(sums);
        else total = std::move(sums);
    }
    if (!total) throw std::runtime_error("percolation: the job has no processes");
    return std::move(*total);
}

}  // namespace

void Percolation::compute(const ContactGraph& graph, const NetworkGeometry& geometry) {
    compute(graph, geometry, PercolationJob{});
}

void Percolation::compute(const ContactGraph& graph, const NetworkGeometry& geometry, const PercolationJob& job) {
    for (SpanDirection d : options_.directions)
        if (!direction_exists(d, graph.dimension()))
            throw InputError(std::string("percolation: direction ") + direction_name(d) + " needs a 3D network, and this one is " +
                             std::to_string(graph.dimension()) + "D");
    const std::size_t M = options_.runs;
    const std::size_t run_first = std::min(job.first, M), run_last = std::min(job.last, M);
    if (run_first > run_last)
        throw std::logic_error("percolation: runs " + std::to_string(job.first) + ".." + std::to_string(job.last) +
                               " are not a range");
    if (job.threads == 0) throw InputError("percolation: threads must be at least 1");
    const SweepNetwork net = make_sweep_network(graph, geometry);
    const bool have_positions = geometry.has_positions();
    const int dim = graph.dimension();
    const bool site = options_.mode == PercolationMode::Site;
    const std::size_t N = site ? net.n : net.bonds.size();
    discs_ = net.n;
    elements_ = N;

    constexpr std::size_t D = kSpanDirections;
    std::array<bool, D> asked{};
    std::array<std::uint8_t, D> span{};
    for (std::size_t d = 0; d < D; ++d) {
        const auto dir = static_cast<SpanDirection>(d);
        asked[d] = measured(dir);
        span[d] = span_bits(dir, geometry);
        wrapping_[d] = asked[d] && dir != SpanDirection::Vertical && net.wrapping &&
                       geometry.wraps(direction_axis(dir, dim));
        thresholds_[d] = ThresholdEstimate{};
        run_thresholds_[d].assign(asked[d] ? M : 0, kNaN);
    }
    std::mutex hook_mutex;
    auto before_run = [&](std::size_t run) {
        if (!job.on_run) return;
        const std::lock_guard<std::mutex> lock(hook_mutex);
        job.on_run(run);
    };

    // Pass 1: the microcanonical sums and the first spanning of every run.
    const std::function<OrderSums(std::size_t, std::size_t)> orders = [&](std::size_t a, std::size_t b) {
        OrderSums s;
        s.runs = b - a;
        s.largest.assign(N + 1, 0);
        s.finite.assign(N + 1, 0);
        for (std::size_t d = 0; d < D; ++d)
            if (asked[d]) s.first[d].assign(b - a, 0);
        for (std::size_t run = a; run < b; ++run) {
            before_run(run);
            Sweep sweep(net, options_.mode, derive_seed(options_.seed, run));
            s.largest[0] += sweep.largest();
            add_fixed(s.finite[0], sweep.mean_finite());
            std::array<bool, D> spanned{};
            for (std::size_t d = 0; d < D; ++d) spanned[d] = !asked[d];
            for (std::size_t k = 1; k <= N; ++k) {
                const std::uint8_t walls = sweep.step();
                for (std::size_t d = 0; d < D; ++d) {
                    if (spanned[d] || (walls & span[d]) != span[d]) continue;
                    spanned[d] = true;
                    s.first[d][run - a] = k;
                }
                s.largest[k] += sweep.largest();
                add_fixed(s.finite[k], sweep.mean_finite());
            }
        }
        return s;
    };
    const OrderSums pass1 = sum_over_processes<OrderSums>(
        job, [&] { return sum_over_threads<OrderSums>(run_first, run_last, job.threads, orders); });
    if (pass1.runs != M || pass1.largest.size() != N + 1)
        throw std::runtime_error("percolation: the processes swept " + std::to_string(pass1.runs) + " of " +
                                 std::to_string(M) + " runs");

    std::array<std::vector<std::uint64_t>, D> first_count;  // runs first spanning at k
    for (std::size_t d = 0; d < D; ++d) {
        if (!asked[d]) continue;
        if (pass1.first[d].size() != M)
            throw std::runtime_error("percolation: the processes sent the spanning of " +
                                     std::to_string(pass1.first[d].size()) + " of " + std::to_string(M) + " runs");
        first_count[d].assign(N + 1, 0);
        for (std::size_t run = 0; run < M; ++run) {
            const std::uint64_t k = pass1.first[d][run];
            if (k == 0) continue;
            if (k > N)
                throw std::runtime_error("percolation: run " + std::to_string(run + 1) + " spans at " +
                                         std::to_string(k) + " of " + std::to_string(N) + " elements");
            ++first_count[d][k];
            run_thresholds_[d][run] = static_cast<double>(k) / static_cast<double>(N);
        }
    }

    for (std::size_t d = 0; d < D; ++d) {
        if (!asked[d]) continue;
        std::vector<double> v;
        for (double t : run_thresholds_[d])
            if (!std::isnan(t)) v.push_back(t);
        ThresholdEstimate& est = thresholds_[d];
        est.runs = v.size();
        // Every run ends with the same, fully occupied network, so either all
        // runs span or none does.
        est.defined = !v.empty() && v.size() == M;
        if (!est.defined) continue;
        const Estimate s = estimate(v);
        est.mean = s.mean;
        est.sd = s.count > 1 ? s.std : std::numeric_limits<double>::quiet_NaN();
        est.ci95 = s.count > 1 ? s.ci95 : std::numeric_limits<double>::quiet_NaN();
        est.min = *std::min_element(v.begin(), v.end());
        est.max = *std::max_element(v.begin(), v.end());
    }

    // Microcanonical averages.
    const double inv_runs = 1.0 / static_cast<double>(M);
    const double inv_discs = net.n > 0 ? 1.0 / static_cast<double>(net.n) : 0.0;
    micro_ = PercolationCurve{};
    micro_.p.resize(N + 1);
    micro_.largest.resize(N + 1);
    micro_.mean_finite.resize(N + 1);
    for (std::size_t k = 0; k <= N; ++k) {
        micro_.p[k] = N > 0 ? static_cast<double>(k) / static_cast<double>(N) : 0.0;
        micro_.largest[k] = static_cast<double>(pass1.largest[k]) * inv_runs * inv_discs;
        micro_.mean_finite[k] = fixed_value(pass1.finite[k]) * inv_runs;
    }
    for (std::size_t d = 0; d < D; ++d) {
        if (!asked[d]) continue;
        micro_.spanning[d].resize(N + 1);
        std::uint64_t cumulative = 0;
        for (std::size_t k = 0; k <= N; ++k) {
            cumulative += first_count[d][k];
            micro_.spanning[d][k] = static_cast<double>(cumulative) * inv_runs;
        }
    }

    // Canonical curves.
    curve_ = PercolationCurve{};
    const std::size_t P = options_.points;
    curve_.p.resize(P);
    curve_.largest.assign(P, 0.0);
    curve_.mean_finite.assign(P, 0.0);
    for (std::size_t d = 0; d < D; ++d)
        if (asked[d]) curve_.spanning[d].assign(P, 0.0);
    std::vector<double> w;
    for (std::size_t i = 0; i < P; ++i) {
        const double p = i + 1 == P ? 1.0 : static_cast<double>(i) / static_cast<double>(P - 1);
        curve_.p[i] = p;
        std::size_t lo = 0, hi = 0;
        binomial_weights(N, p, w, lo, hi);
        for (std::size_t k = lo; k <= hi; ++k) {
            curve_.largest[i] += w[k] * micro_.largest[k];
            curve_.mean_finite[i] += w[k] * micro_.mean_finite[k];
            for (std::size_t d = 0; d < D; ++d)
                if (asked[d]) curve_.spanning[d][i] += w[k] * micro_.spanning[d][k];
        }
    }

    // Pass 2: the same orders again (same seeds), stopped at the p of the
    // cluster statistics, which needs the mean threshold of pass 1.
    // The p of the cluster statistics: the first asked direction that spans.
    ThresholdEstimate primary;
    for (SpanDirection d : options_.directions) {
        if (!threshold(d).defined) continue;
        primary = threshold(d);
        break;
    }
    sizes_ = ClusterSizeDistribution{};
    fractal_ = FractalDimension{};
    const double p_sizes = std::isnan(options_.cluster_sizes_at) ? primary.mean : options_.cluster_sizes_at;
    double p_fractal = std::isnan(options_.fractal_at) ? primary.mean : options_.fractal_at;

    // Fit range from the geometry: spacing = mean contact length; the window
    // is the positions' bounding box grown by half a spacing.
    double spacing = kNaN, extent = 0.0;
    Window window;
    Points all;  // every disc, for the minimum image of the contact lengths
    all.dimension = dim;
    for (int a = 0; a < dim && have_positions; ++a) {
        all.c[static_cast<std::size_t>(a)] = geometry.coord(a);
        if (a < 2 && geometry.wraps(a)) all.period[static_cast<std::size_t>(a)] = geometry.period[static_cast<std::size_t>(a)];
    }
    if (have_positions && net.disc_edges > 0) {
        double sum = 0.0;
        for (const auto& b : net.bonds) {
            if (b[1] >= net.n) continue;
            const double dx = all.delta(0, all.c[0][b[1]], all.c[0][b[0]]);
            const double dy = all.delta(1, all.c[1][b[1]], all.c[1][b[0]]);
            sum += dim == 3 ? std::hypot(dx, dy, all.delta(2, all.c[2][b[1]], all.c[2][b[0]])) : std::hypot(dx, dy);
        }
        spacing = sum / static_cast<double>(net.disc_edges);
        extent = std::numeric_limits<double>::infinity();
        for (int a = 0; a < dim; ++a) {
            const auto ua = static_cast<std::size_t>(a);
            const auto [lo, hi] = std::minmax_element(all.c[ua].begin(), all.c[ua].end());
            window.lo[ua] = *lo - 0.5 * spacing;
            window.hi[ua] = *hi + 0.5 * spacing;
            extent = std::min(extent, window.hi[ua] - window.lo[ua]);
        }
    }
    const std::vector<double> scales =
        std::isfinite(spacing) && spacing > 0.0
            ? geometric_scales(options_.fit_min * spacing, options_.fit_max * extent)
            : std::vector<double>{};
    if (scales.size() < 2) p_fractal = kNaN;

    const bool want_sizes = !std::isnan(p_sizes);
    const bool want_fractal = !std::isnan(p_fractal);
    if (!want_sizes && !want_fractal) return;
    const std::size_t k_sizes = want_sizes ? occupied_for(p_sizes, N) : 0;
    const std::size_t k_fractal = want_fractal ? occupied_for(p_fractal, N) : 0;
    const std::size_t k_end = std::max(k_sizes, k_fractal);
    const std::size_t S = scales.size();
    enum : std::size_t { kSandbox, kCentre, kBoxes };

    const std::function<ClusterSums(std::size_t, std::size_t)> clusters = [&](std::size_t a, std::size_t b) {
        ClusterSums s;
        s.runs = b - a;
        s.counts.assign(want_sizes ? net.n + 1 : 0, 0);
        for (FitSums& f : s.fits) {
            f.sum.assign(S, 0.0);
            f.count.assign(S, 0.0);
        }
        auto add_run = [&](FitSums& acc, const std::vector<double>& profile, double sign) {
            for (std::size_t j = 0; j < S; ++j) {
                acc.sum[j] += profile[j];
                acc.count[j] += 1.0;
            }
            const LineFit f = fit_log_log(scales, profile);
            if (std::isfinite(f.slope)) acc.slopes.push_back(sign * f.slope);
        };
        std::vector<double> profile, run_sum, run_count;
        std::array<std::vector<double>, 3> cc;  // the cluster's coordinates
        Points cluster = all;
        for (std::size_t run = a; run < b; ++run) {
            Sweep sweep(net, options_.mode, derive_seed(options_.seed, run));
            for (std::size_t k = 0;; ++k) {
                if (want_sizes && k == k_sizes) {
                    s.clusters += sweep.histogram(s.counts);
                    s.largest += sweep.largest();
                }
                if (want_fractal && k == k_fractal) {
                    const std::vector<std::uint32_t> members = sweep.largest_members();
                    if (!members.empty()) {
                        for (int ax = 0; ax < dim; ++ax) {
                            const auto ua = static_cast<std::size_t>(ax);
                            cc[ua].resize(members.size());
                            for (std::size_t i = 0; i < members.size(); ++i) cc[ua][i] = all.c[ua][members[i]];
                            cluster.c[ua] = cc[ua];
                        }
                        ++s.fractal_runs;
                        s.mass += members.size();
                        run_sum.assign(S, 0.0);
                        run_count.assign(S, 0.0);
                        // Centres from a stream of their own, apart from the order's.
                        const std::vector<std::size_t> picked =
                            sample_indices(members.size(), options_.sandbox_centres,
                                           derive_seed(options_.seed ^ kSandboxStream, run));
                        sandbox_profile(cluster, window, scales, picked, run_sum, run_count);
                        FitSums& sandbox = s.fits[kSandbox];
                        for (std::size_t j = 0; j < S; ++j) {
                            sandbox.sum[j] += run_sum[j];
                            sandbox.count[j] += run_count[j];
                            run_sum[j] = run_count[j] > 0.0 ? run_sum[j] / run_count[j] : 0.0;
                        }
                        const LineFit fs = fit_log_log(scales, run_sum);
                        if (std::isfinite(fs.slope)) sandbox.slopes.push_back(fs.slope);
                        mass_profile(cluster, scales, profile);
                        add_run(s.fits[kCentre], profile, 1.0);
                        box_profile(cluster, window.lo, scales, profile);
                        add_run(s.fits[kBoxes], profile, -1.0);
                    }
                }
                if (k == k_end) break;
                sweep.step();
            }
        }
        return s;
    };
    const ClusterSums pass2 = sum_over_processes<ClusterSums>(
        job, [&] { return sum_over_threads<ClusterSums>(run_first, run_last, job.threads, clusters); });
    bool fits_sized = true;
    for (const FitSums& f : pass2.fits) fits_sized = fits_sized && f.sum.size() == S;
    if (pass2.runs != M || pass2.counts.size() != (want_sizes ? net.n + 1 : 0) || !fits_sized)
        throw std::runtime_error("percolation: the processes measured the clusters of " + std::to_string(pass2.runs) +
                                 " of " + std::to_string(M) + " runs");

    if (want_sizes) {
        sizes_.defined = true;
        sizes_.p = p_sizes;
        sizes_.occupied = k_sizes;
        sizes_.mean_largest = static_cast<double>(pass2.largest) * inv_runs;
        sizes_.mean_clusters = static_cast<double>(pass2.clusters) * inv_runs;
        for (std::size_t sz = 1; sz < pass2.counts.size(); ++sz) {
            if (pass2.counts[sz] == 0) continue;
            sizes_.size.push_back(sz);
            sizes_.count.push_back(pass2.counts[sz]);
            sizes_.n_s.push_back(static_cast<double>(pass2.counts[sz]) * inv_runs * inv_discs);
        }
    }
    if (want_fractal && pass2.fractal_runs > 0) {
        fractal_.p = p_fractal;
        fractal_.occupied = k_fractal;
        fractal_.spacing = spacing;
        fractal_.mean_mass = static_cast<double>(pass2.mass) / static_cast<double>(pass2.fractal_runs);
        auto finish = [&](PowerLawFit& f, const FitSums& acc, double sign) {
            f.scale = scales;
            f.value.resize(S);
            for (std::size_t j = 0; j < S; ++j) f.value[j] = acc.count[j] > 0.0 ? acc.sum[j] / acc.count[j] : 0.0;
            const LineFit line = fit_log_log(f.scale, f.value);
            f.defined = std::isfinite(line.slope);
            f.exponent = sign * line.slope;
            f.error = line.error;
            const Estimate e = estimate(acc.slopes);
            f.runs_mean = e.count ? e.mean : std::numeric_limits<double>::quiet_NaN();
            f.runs_ci95 = e.count > 1 ? e.ci95 : std::numeric_limits<double>::quiet_NaN();
            f.runs_fitted = acc.slopes.size();
        };
        finish(fractal_.mass_radius, pass2.fits[kSandbox], 1.0);
        finish(fractal_.mass_radius_centre, pass2.fits[kCentre], 1.0);
        finish(fractal_.box_counting, pass2.fits[kBoxes], -1.0);
        fractal_.defined =
            fractal_.mass_radius.defined || fractal_.mass_radius_centre.defined || fractal_.box_counting.defined;
    }
}

}  // namespace pourpack
