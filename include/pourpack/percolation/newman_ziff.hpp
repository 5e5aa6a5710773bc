// Site or bond percolation on a contact network by the Newman-Ziff algorithm
// (docs/percolation.md): spanning thresholds between opposite walls, the
// percolation curves R(p), P_inf(p), S(p), cluster-size distributions and the
// fractal dimension of the largest cluster.
//
// The network is a ContactGraph: n discs (nodes 0..n-1) and the walls (the
// nodes past them, wall.hpp: floor, left, right, lid in 2D; floor, left,
// right, front, back, lid in 3D). Walls are terminals, never occupied or
// removed, and never conduct: a cluster *touches* a wall when one of its
// discs has a contact with it, and a cluster spans vertically when it
// touches both the floor and the lid (horizontally: the left and right
// walls; in depth, 3D: the front and back walls). So any graph works,
// lattices included. Positions (NetworkGeometry) are needed for the fractal
// dimension and in a periodic box, where a side axis has no walls and a
// cluster spans it when it wraps around the box (found from the
// minimum-image displacements along its contacts, union_find.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/percolation/direction.hpp"
#include "pourpack/percolation/fractal.hpp"
#include "pourpack/percolation/network.hpp"

namespace pourpack {

/// Site: the discs are occupied one by one in random order. Bond: every disc
/// is present and the contacts (disc-disc and disc-wall) are added one by one.
enum class PercolationMode : std::uint8_t { Site, Bond };

const char* mode_name(PercolationMode m) noexcept;  // "site", "bond"

struct PercolationOptions {
    PercolationMode mode = PercolationMode::Site;
    /// Number of random occupation orders averaged over (>= 1).
    std::size_t runs = 100;
    /// Master seed; run k uses the stream derive_seed(seed, k).
    std::uint64_t seed = 1;
    /// Directions measured, without repeats (depth only for a 3D network);
    /// the first is the primary one
    /// (threshold()). The cluster statistics are taken by default at the mean
    /// threshold of the first of them that spans.
    std::vector<SpanDirection> directions{SpanDirection::Vertical};
    /// Points of the canonical curve, p = 0, 1/(points-1), ..., 1 (>= 2).
    std::size_t points = 201;
    /// Occupation probability of the cluster-size distribution; NaN: the mean
    /// threshold (see directions).
    double cluster_sizes_at = std::numeric_limits<double>::quiet_NaN();
    /// Occupation probability of the fractal-dimension measurement; NaN: the
    /// mean threshold (see directions).
    double fractal_at = std::numeric_limits<double>::quiet_NaN();
    /// Fit range of the fractal dimension: radii (mass-radius) and box sizes
    /// (box counting) from fit_min times the mean contact length up to
    /// fit_max times the smaller extent of the disc positions.
    double fit_min = 2.0;
    double fit_max = 0.25;
    /// Centres per run of the sandbox mass-radius method, drawn at random
    /// among the cluster's discs.
    std::size_t sandbox_centres = 64;
};

/// The spanning threshold of one direction: per run, the occupied fraction
/// (sites/N or bonds/B) at which a spanning cluster first appears; its mean
/// over the runs estimates p_c.
struct ThresholdEstimate {
    /// False when even the fully occupied network does not span (then no run
    /// spans, and the numbers are NaN).
    bool defined = false;
    double mean = std::numeric_limits<double>::quiet_NaN();
    double sd = std::numeric_limits<double>::quiet_NaN();    ///< over runs
    double ci95 = std::numeric_limits<double>::quiet_NaN();  ///< half-width, Student t, runs - 1 dof
    double min = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    std::size_t runs = 0;
};

/// Curves on a grid of p. The canonical ones are the Newman-Ziff convolution
/// of the microcanonical averages with binomial weights,
/// Q(p) = sum_k C(N,k) p^k (1-p)^(N-k) Q_k.
struct PercolationCurve {
    std::vector<double> p;
    /// Spanning probability R(p), indexed by SpanDirection; empty for a
    /// direction not asked.
    std::array<std::vector<double>, kSpanDirections> spanning;
    /// P_inf(p): mean size of the largest cluster over the number of discs.
    std::vector<double> largest;
    /// S(p): mean size of the finite clusters, sum' s^2 / sum' s over every
    /// cluster but the largest (0 when there is no other cluster).
    std::vector<double> mean_finite;
};

/// The cluster-size distribution at one occupation probability: n_s is the
/// number of clusters of s discs per disc, averaged over the runs (the
/// largest cluster included).
struct ClusterSizeDistribution {
    bool defined = false;
    double p = std::numeric_limits<double>::quiet_NaN();
    std::size_t occupied = 0;  ///< sites or bonds present, round(p * N)
    std::vector<std::uint64_t> size;   ///< cluster sizes s present, ascending
    std::vector<std::uint64_t> count;  ///< clusters of that size, summed over runs
    std::vector<double> n_s;           ///< count / (runs * discs)
    double mean_largest = std::numeric_limits<double>::quiet_NaN();  ///< in discs
    double mean_clusters = std::numeric_limits<double>::quiet_NaN();  ///< clusters per run
};

/// How compute() spreads its runs: over worker threads, and over the
/// processes of a job (the ranks of `mpirun`). Every sum over runs is exact
/// (integers, and S in fixed point), so the results do not depend on how the
/// runs are split: any number of threads or processes gives the same bytes.
struct PercolationJob {
    /// This process's runs, [first, last) of options().runs (last is capped
    /// at runs; the default, every run); a job's processes cover 0..runs-1
    /// in contiguous blocks in process order (a process may have none).
    std::size_t first = 0, last = std::numeric_limits<std::size_t>::max();
    /// Worker threads of this process (>= 1).
    unsigned threads = 1;
    /// The job's all-gather: every process's bytes, in process order, on
    /// every process. Called twice by every process (the curves' sums, then
    /// the cluster statistics' sums), never from a worker thread. Empty for
    /// one process.
    std::function<std::vector<std::string>(const std::string&)> all_gather;
    /// Called before each run of this process is swept (0-based run), never
    /// concurrently (progress; a test's injected failure). What it throws
    /// makes this process fail: with all_gather, every process then throws
    /// std::runtime_error "percolation: process P of K failed: ...".
    std::function<void(std::size_t run)> on_run;
};

/// Newman-Ziff percolation over many random orders. Usage:
///   Percolation perc(options);
///   perc.compute(graph, x, y);   // x, y optional (size n each), 2D
///   perc.compute(graph, NetworkGeometry::of(packing));  // 2D or 3D, periodic
///   perc.threshold().mean ...
class Percolation {
public:
    explicit Percolation(PercolationOptions options = {});

    /// Throws InputError on bad options (naming the value) or positions of
    /// the wrong size (the graph's edges were checked when it was built).
    void compute(const ContactGraph& graph, std::span<const double> x = {}, std::span<const double> y = {});
    /// Any dimension: the positions (optional, of the graph's dimension) and
    /// the periodic axes, along which spanning means wrapping around. Throws
    /// InputError as above, and for the depth direction on a 2D network.
    void compute(const ContactGraph& graph, const NetworkGeometry& geometry);
    /// The same, with the runs spread as `job` says (threads, processes).
    /// Throws InputError as above (on every process alike) and
    /// std::runtime_error when a process failed or sent malformed sums.
    void compute(const ContactGraph& graph, const NetworkGeometry& geometry, const PercolationJob& job);

    const PercolationOptions& options() const noexcept { return options_; }
    std::size_t discs() const noexcept { return discs_; }
    /// N of the sweep: the discs (site) or the usable edges (bond).
    std::size_t elements() const noexcept { return elements_; }
    bool measured(SpanDirection d) const noexcept;

    /// The primary direction's threshold (options().directions[0]).
    const ThresholdEstimate& threshold() const noexcept;
    const ThresholdEstimate& threshold(SpanDirection d) const noexcept;
    /// Per run thresholds (NaN where the run never spans).
    const std::vector<double>& run_thresholds(SpanDirection d) const noexcept;

    /// Canonical curves on options().points values of p.
    const PercolationCurve& curve() const noexcept { return curve_; }
    /// Microcanonical averages, index k = 0..N, p = k / N.
    const PercolationCurve& microcanonical() const noexcept { return micro_; }

    const ClusterSizeDistribution& cluster_sizes() const noexcept { return sizes_; }
    /// Whether spanning along direction d was taken as wrapping around the
    /// box (a periodic side axis) in the last compute().
    bool wraps(SpanDirection d) const noexcept { return wrapping_[static_cast<std::size_t>(d)]; }

    /// Defined when positions were given, the network has disc-disc
    /// contacts, and the p is known (threshold defined or fractal_at given).
    const FractalDimension& fractal() const noexcept { return fractal_; }

private:
    PercolationOptions options_;
    std::size_t discs_ = 0;
    std::size_t elements_ = 0;
    std::array<ThresholdEstimate, kSpanDirections> thresholds_;
    std::array<std::vector<double>, kSpanDirections> run_thresholds_;
    std::array<bool, kSpanDirections> wrapping_{};
    PercolationCurve curve_;
    PercolationCurve micro_;
    ClusterSizeDistribution sizes_;
    FractalDimension fractal_;
};

}  // namespace pourpack
