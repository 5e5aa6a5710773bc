// The plots of `pourpack plot`, as figures (figure.hpp) built from the
// library's results: the analysis of one packing (analysis.hpp), the pooled
// results of an ensemble (ensemble.hpp), and the placed radii.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/render/figure.hpp"

namespace pourpack::render {

enum class PlotKind { Coordination, Profile, Radius };
/// "coordination", "profile", "radius"; else InputError naming the value.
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
/// Histogram of the placed radii, with the counts the requested distribution
/// expects (n * (cdf(b) - cdf(a)) per bin, or n * fraction per radius of a
/// mono/mixture distribution). `requested` may be null (histogram only);
/// `description` is summary.json's distribution_description (for the title,
/// and for the radii of a mixture). `bins` 0: clamp(round(sqrt n), 5, 30).
/// `runs` > 1: the radii are pooled over that many packings, and each bar gets
/// a Poisson error bar of +-1.96 sqrt(count).
Figure radius_figure(const std::vector<double>& radii, const RadiusDistribution* requested,
                     const std::string& description, int bins = 0, std::size_t runs = 1);

}  // namespace pourpack::render
