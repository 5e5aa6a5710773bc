// The compaction plot of `pourpack plot --what compaction`: the records of
// taps.csv against the tap number on a log axis, with the Knight et al. law
// fitted to them (fit_knight, the fit summary.json's knight_fit holds).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render/plots.hpp"

namespace pourpack::render {

namespace {

constexpr Colour kPoints = 0x31688E;
constexpr Colour kFit = 0xD1495B;

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

const char* kXLabel = "tap number t (log scale, from tap 1; the start, t = 0, is the dashed line)";

}  // namespace

Figure compaction_figure(const std::vector<TapRecord>& records) {
    if (records.size() < 2) throw InputError("compaction plot: there is no tap after the start (tap 0)");
    const TapRecord& start = records.front();
    double t_max = 0.0;
    bool constant = true;
    for (std::size_t k = 1; k < records.size(); ++k) {
        t_max = std::max(t_max, static_cast<double>(records[k].tap));
        constant = constant && records[k].amplitude == records[1].amplitude;
    }
    if (!(t_max >= 1.0)) throw InputError("compaction plot: there is no tap after the start (tap 0)");
    Figure fig;
    fig.share_x = true;
    fig.title = "Compaction by tapping: " + std::to_string(records.size() - 1) + " taps of amplitude " +
                (constant ? fmt("%g", records[1].amplitude) + " Rmax"
                          : fmt("%g", records[1].amplitude) + fmt(" -> %g Rmax", records.back().amplitude));

    // Top: the interior packing fraction and the Knight law.
    std::vector<double> t, rho;
    for (const TapRecord& r : records)
        if (!std::isnan(r.packing_fraction_interior))
            t.push_back(static_cast<double>(r.tap)), rho.push_back(r.packing_fraction_interior);
    const KnightFit fit = fit_knight(t, rho);
    PlotPanel eta;
    eta.log_x = true;
    eta.x_label = kXLabel;
    eta.y_label = "interior packing fraction";
    eta.title = fit.ok ? fmt("Knight fit: rho_f = %.4f", fit.rho_f) + fmt(", delta = %.4f", fit.delta) +
                             fmt(", B = %.3g", fit.B) + fmt(", tau = %.3g", fit.tau) + fmt(", rms %.2g", fit.rms)
                       : std::string("packing fraction (no Knight fit: fewer than 5 points)");
    PlotSeries points;
    points.label = "per tap";
    points.line = false;
    points.colour = kPoints;
    for (std::size_t k = 1; k < records.size(); ++k)
        if (!std::isnan(records[k].packing_fraction_interior)) {
            points.x.push_back(static_cast<double>(records[k].tap));
            points.y.push_back(records[k].packing_fraction_interior);
        }
    eta.series.push_back(std::move(points));
    if (fit.ok) {
        // rho(t) = rho_f - delta / (1 + B ln(1 + t / tau)), log-spaced from tap 1.
        PlotSeries curve;
        curve.label = "Knight law";
        curve.markers = false;
        curve.colour = kFit;
        constexpr int kSamples = 256;
        for (int k = 0; k < kSamples; ++k) {
            const double tk = std::pow(t_max, static_cast<double>(k) / (kSamples - 1));
            curve.x.push_back(tk);
            curve.y.push_back(fit.rho_f - fit.delta / (1.0 + fit.B * std::log1p(tk / fit.tau)));
        }
        eta.series.push_back(std::move(curve));
    }
    if (!std::isnan(start.packing_fraction_interior))
        eta.guides.push_back({false, start.packing_fraction_interior, fmt("start %.4f", start.packing_fraction_interior)});
    fig.panels.push_back(std::move(eta));

    // Bottom: the mean coordination.
    PlotPanel z;
    z.log_x = true;
    z.x_label = kXLabel;
    z.y_label = "mean contacts per particle";
    z.title = "mean coordination of the interior particles";
    PlotSeries zs;
    zs.label = "per tap";
    zs.line = false;
    zs.colour = kPoints;
    for (std::size_t k = 1; k < records.size(); ++k)
        if (!std::isnan(records[k].coordination_mean)) {
            zs.x.push_back(static_cast<double>(records[k].tap));
            zs.y.push_back(records[k].coordination_mean);
        }
    z.series.push_back(std::move(zs));
    if (!std::isnan(start.coordination_mean))
        z.guides.push_back({false, start.coordination_mean, fmt("start %.3f", start.coordination_mean)});
    fig.panels.push_back(std::move(z));
    return fig;
}

}  // namespace pourpack::render
