// Percolation on a contact network (docs/percolation.md): site or bond
// percolation by the Newman-Ziff algorithm, spanning thresholds between
// opposite walls, the percolation curves R(p), P_inf(p), S(p), cluster-size
// distributions, the fractal dimension of the largest cluster, and conduction
// through a subset of the discs chosen by radius.
//
// The network is a ContactGraph: n discs (nodes 0..n-1) and the four walls
// (nodes n..n+3 = floor, left, right, lid). Walls are terminals, never
// occupied or removed, and never conduct: a cluster *touches* a wall when one
// of its discs has a contact with it, and a cluster spans vertically when it
// touches both the floor and the lid (horizontally: both side walls). So any
// graph works, lattices included; positions are needed only for the fractal
// dimension.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

/// Site: the discs are occupied one by one in random order. Bond: every disc
/// is present and the contacts (disc-disc and disc-wall) are added one by one.
enum class PercolationMode : std::uint8_t { Site, Bond };

/// Vertical: floor to lid. Horizontal: left wall to right wall.
enum class SpanDirection : std::uint8_t { Vertical = 0, Horizontal = 1 };

const char* mode_name(PercolationMode m) noexcept;       // "site", "bond"
const char* direction_name(SpanDirection d) noexcept;    // "vertical", "horizontal"

struct PercolationOptions {
    PercolationMode mode = PercolationMode::Site;
    /// Number of random occupation orders averaged over (>= 1).
    std::size_t runs = 100;
    /// Master seed; run k uses the stream derive_seed(seed, k).
    std::uint64_t seed = 1;
    /// Directions measured, without repeats; the first is the primary one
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
    std::array<std::vector<double>, 2> spanning;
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

/// A power law fitted in log-log coordinates: value ~ scale^(+-exponent).
struct PowerLawFit {
    bool defined = false;
    /// The fit of the run-averaged curve, and the standard error of its slope.
    double exponent = std::numeric_limits<double>::quiet_NaN();
    double error = std::numeric_limits<double>::quiet_NaN();
    /// The same fit done on each run alone: mean and 95 % interval over runs.
    double runs_mean = std::numeric_limits<double>::quiet_NaN();
    double runs_ci95 = std::numeric_limits<double>::quiet_NaN();
    std::size_t runs_fitted = 0;
    std::vector<double> scale;  ///< r (mass-radius) or box side (box counting)
    std::vector<double> value;  ///< mean M(r) or mean N(box), over runs
};

/// Fractal dimension of the largest cluster at one occupation probability,
/// three ways (docs/percolation.md compares them):
///  - mass_radius, the sandbox method: M(r) = discs of the cluster within r
///    of a disc of the cluster, averaged over centres whose disc of radius r
///    lies inside the box; M ~ r^D;
///  - mass_radius_centre: M(r) about the cluster's centre of mass. Around a
///    point that is not on the cluster the mean mass grows like r^2 until r
///    nears the cluster's size, so this one is biased towards 2;
///  - box_counting: N(e) = boxes of side e holding a disc centre of the
///    cluster; N ~ e^-D.
struct FractalDimension {
    bool defined = false;
    double p = std::numeric_limits<double>::quiet_NaN();
    std::size_t occupied = 0;
    double spacing = std::numeric_limits<double>::quiet_NaN();  ///< mean centre distance of a contact
    double mean_mass = std::numeric_limits<double>::quiet_NaN();  ///< mean largest cluster, discs
    PowerLawFit mass_radius;
    PowerLawFit mass_radius_centre;
    PowerLawFit box_counting;
};

/// The region a point set lives in: [x0, x1] x [y0, y1].
struct FractalWindow {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// Newman-Ziff percolation over many random orders. Usage:
///   Percolation perc(options);
///   perc.compute(graph, x, y);   // x, y optional (size n each)
///   perc.threshold().mean ...
class Percolation {
public:
    explicit Percolation(PercolationOptions options = {});

    /// Throws InputError on bad options (naming the value) or positions of
    /// the wrong size, std::invalid_argument on an edge outside the graph.
    /// Wall-wall edges are ignored.
    void compute(const ContactGraph& graph, std::span<const double> x = {}, std::span<const double> y = {});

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
    /// Defined when positions were given, the network has disc-disc
    /// contacts, and the p is known (threshold defined or fractal_at given).
    const FractalDimension& fractal() const noexcept { return fractal_; }

private:
    PercolationOptions options_;
    std::size_t discs_ = 0;
    std::size_t elements_ = 0;
    std::array<ThresholdEstimate, 2> thresholds_;
    std::array<std::vector<double>, 2> run_thresholds_;
    PercolationCurve curve_;
    PercolationCurve micro_;
    ClusterSizeDistribution sizes_;
    FractalDimension fractal_;
};

/// Fractal fits of one point set (one cluster), no averaging over runs
/// (runs_mean and runs_ci95 stay NaN). Scales run geometrically (ratio
/// 2^(1/4)) from rmin to rmax. Sandbox: `centres` distinct points drawn at
/// random (stream `seed`); box counting: boxes anchored at the origin.
PowerLawFit sandbox_dimension(std::span<const double> x, std::span<const double> y, const FractalWindow& window,
                              double rmin, double rmax, std::size_t centres = 64, std::uint64_t seed = 1);
PowerLawFit mass_radius_dimension(std::span<const double> x, std::span<const double> y, double rmin, double rmax);
PowerLawFit box_counting_dimension(std::span<const double> x, std::span<const double> y, double origin_x,
                                   double origin_y, double emin, double emax);

/// A condition on the radius, for conduction through one class of discs:
/// "r<5", "r<=5", "r>3.5", "r>=3.5", "A<=r<=B" (also "A<r<B" and the mixed
/// forms); blanks are allowed anywhere.
class RadiusCondition {
public:
    /// InputError naming the text when it is not one of the forms, a bound
    /// is not a finite number, or the range is empty.
    static RadiusCondition parse(std::string_view text);

    bool operator()(double r) const noexcept;
    const std::string& text() const noexcept { return text_; }

    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    bool lower_inclusive = false;
    bool upper_inclusive = false;

private:
    std::string text_;
};

/// Conduction through the conducting discs alone (every one of them present,
/// the others removed: p = 1 of the subgraph).
struct Conduction {
    std::size_t discs = 0;       ///< all discs
    std::size_t conducting = 0;  ///< discs that conduct
    double fraction = 0.0;       ///< conducting / discs
    /// Indexed by SpanDirection: whether a cluster of conducting discs spans,
    /// and the size (discs) of the largest spanning cluster (0 if none).
    std::array<bool, 2> spans{false, false};
    std::array<std::size_t, 2> spanning_cluster{0, 0};
    std::size_t largest_cluster = 0;  ///< largest conducting cluster, spanning or not
    std::size_t clusters = 0;         ///< number of conducting clusters
};
Conduction conduction(const ContactGraph& graph, const std::vector<bool>& conducting);

/// The subgraph of the kept discs: their disc-disc contacts and their wall
/// contacts, discs renumbered in order, the four walls kept. `ids`, when
/// given, receives the original id of each kept disc.
ContactGraph induced_subgraph(const ContactGraph& graph, const std::vector<bool>& keep,
                              std::vector<std::uint32_t>* ids = nullptr);

/// Discs whose top (y + r) lies within zone * rmax of the highest disc top:
/// treated as touching the lid of a poured packing, whose rough free surface
/// rarely touches it. zone <= 0 selects none.
std::vector<bool> top_zone(const Packing& packing, double zone, double rmax);

/// The graph with a disc-lid contact added for every marked disc that lacks
/// one.
ContactGraph with_lid_contacts(const ContactGraph& graph, const std::vector<bool>& touches_lid);

}  // namespace pourpack
