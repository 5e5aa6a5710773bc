// The plots of `pourpack plot`, as figures (figure.hpp) built from the
// library's results: the analysis of one packing (analysis.hpp), the pooled
// results of an ensemble (ensemble.hpp), the placed radii, and the
// compaction curve of `pourpack tap` (tapping.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/render/figure.hpp"
#include "pourpack/sweep.hpp"
#include "pourpack/tapping.hpp"

namespace pourpack::render {

enum class PlotKind { Coordination, Profile, Radius, Compaction, Rdf, Sweep, Radial };
/// "coordination", "profile", "radius", "compaction", "rdf", "sweep", "radial"; else InputError naming
/// the value.
PlotKind parse_plot_kind(std::string_view name);

/// The interior coordination histogram, as fractions of the discs counted:
/// one bar per entry of the histogram. For an ensemble the histogram is
/// pooled over the runs, with error bars of 1.96 binomial standard errors of
/// each fraction. InputError when the histogram is empty.
Figure coordination_figure(const AnalysisResult& analysis);
Figure coordination_figure(const EnsembleResult& ensemble);
/// Packing fraction and mean coordination against the distance from the
/// nearest wall (two panels, one point per profile bin at its middle; the
/// coordination panel skips empty bins), with the interior values and the
/// boundary zone (zone * Rmax) as dashed guides. Ensemble: means with their
/// 95 % confidence intervals as error bars (no zone guide when rmax is NaN).
/// InputError when there are no profile bins.
Figure profile_figure(const AnalysisResult& analysis);
Figure profile_figure(const EnsembleResult& ensemble);
/// A cylinder's radial profile (AnalysisResult::radial_profile): the same two
/// panels against the distance from the curved wall, the window's edge
/// (zone * Rmax) as the dashed guide. InputError when the
/// analysis has no radial profile (a box).
Figure radial_profile_figure(const AnalysisResult& analysis);
/// Histogram of the placed radii, with the counts the requested distribution
/// expects (n * (cdf(b) - cdf(a)) per bin, or n * fraction per radius of a
/// mono/mixture distribution). `requested` may be null (histogram only);
/// `description` is summary.json's distribution_description (for the title,
/// and for the radii of a mixture). `bins` 0: clamp(round(sqrt n), 5, 30).
/// `runs` > 1: the radii are pooled over that many packings, and each bar gets
/// a Poisson error bar of +-1.96 sqrt(count).
Figure radius_figure(const std::vector<double>& radii, const RadiusDistribution* requested,
                     const std::string& description, int bins = 0, std::size_t runs = 1);

/// The compaction curve of taps.csv (read_taps_csv): two panels against the
/// tap number t on a log axis, from tap 1 (tap 0, the start, cannot be on a
/// log axis: it is the dashed horizontal guide of each panel). Top: the
/// interior packing fraction, one point per tap, and the Knight et al. law
/// fit_knight() fits to every record (tap 0 included; records with a NaN
/// packing fraction left out) drawn as a line from tap 1 to the last, its
/// parameters in the panel's title (no curve with fewer than 5 points: the
/// title says so). Middle: the mean coordination of the interior particles.
/// Bottom, when some tap has a bond_order that is not NaN: the mean bond
/// order (|psi6| of discs, Q6 of spheres), its start as the dashed guide.
/// InputError when there is no tap after the start.
Figure compaction_figure(const std::vector<TapRecord>& records);

/// The radial distribution function of rdf.csv (read_rdf_csv, rdf.hpp): g
/// against r (length units), one bar per bin (the y axis from 0), g = 1 as a
/// dashed guide and, when `diameter` > 0 (equal particles), dashed guides at
/// the neighbour distances of the densest lattice of touching particles of
/// that diameter: d, sqrt 3 d, 2 d (hexagonal, 2D); d, sqrt 2 d, sqrt 3 d,
/// 2 d (fcc, 3D). InputError when r is empty or r and g differ in length.
Figure rdf_figure(const std::vector<double>& r, const std::vector<double>& g, double diameter, int dimension,
                  const std::string& title);

/// A metric of a sweep (sweep.csv, read_sweep_csv) against one parameter:
/// the points' means with their 95 % intervals as error bars, one series per
/// combination of the other parameters' values. The parameter's values are
/// the x axis when they are all numbers, else they sit at 1, 2, ... in the
/// order of the table, named in the axis label. InputError naming `x` or
/// `metric` when the table has no such parameter or metric.
Figure sweep_figure(const SweepTable& table, const std::string& x, const std::string& metric);

}  // namespace pourpack::render
