// The compaction plot of `pourpack plot --what compaction`: the records of
// taps.csv against the tap number on a log axis, with the Knight et al. law
// fitted to them (fit_knight, the fit summary.json's knight_fit holds), the
// mean coordination and, when the records have it, the mean bond order.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "pourpack/error.hpp"
#include "pourpack/render/plots.hpp"
#include "io/number_text.hpp"

namespace pourpack::render {

namespace {

constexpr Colour kPoints = 0x31688E;
constexpr Colour kFit = 0xD1495B;

using pourpack::detail::printf_text;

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
                (constant ? printf_text("%g", records[1].amplitude) + " Rmax"
                          : printf_text("%g", records[1].amplitude) + printf_text(" -> %g Rmax", records.back().amplitude));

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
    eta.title = fit.ok ? printf_text("Knight fit: rho_f = %.4f", fit.rho_f) + printf_text(", delta = %.4f", fit.delta) +
                             printf_text(", B = %.3g", fit.B) + printf_text(", tau = %.3g", fit.tau) + printf_text(", rms %.2g", fit.rms)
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
        eta.guides.push_back({false, start.packing_fraction_interior, printf_text("start %.4f", start.packing_fraction_interior)});
    fig.panels.push_back(std::move(eta));

    // Below: one panel per statistic of the records, its start the guide.
    const auto per_tap = [&](double TapRecord::*field, const char* y_label, const char* title) {
        PlotPanel panel;
        panel.log_x = true;
        panel.x_label = kXLabel;
        panel.y_label = y_label;
        panel.title = title;
        PlotSeries s;
        s.label = "per tap";
        s.line = false;
        s.colour = kPoints;
        for (std::size_t k = 1; k < records.size(); ++k)
            if (!std::isnan(records[k].*field)) {
                s.x.push_back(static_cast<double>(records[k].tap));
                s.y.push_back(records[k].*field);
            }
        const bool any = !s.x.empty();
        panel.series.push_back(std::move(s));
        if (!std::isnan(start.*field)) panel.guides.push_back({false, start.*field, printf_text("start %.3f", start.*field)});
        return std::pair{std::move(panel), any};
    };
    // The mean coordination, always; the mean bond order when the records
    // have it (|psi6| of discs, Q6 of spheres: the file does not say which).
    fig.panels.push_back(
        per_tap(&TapRecord::coordination_mean, "mean contacts per particle", "mean coordination of the interior particles")
            .first);
    auto [order, any] = per_tap(&TapRecord::bond_order, "mean bond order",
                                "mean bond order of the interior particles: |psi6| (discs), Q6 (spheres)");
    if (any) fig.panels.push_back(std::move(order));
    return fig;
}

}  // namespace pourpack::render
