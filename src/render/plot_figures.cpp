// The plots of `pourpack plot`, as figures (data only): built from the
// analysis of one packing, the pooled results of an ensemble, and the placed
// radii.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render/plots.hpp"
#include "io/number_text.hpp"

namespace pourpack::render {

namespace {

constexpr Colour kExpected = 0xD1495B;
constexpr Colour kSeries = 0x31688E;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using pourpack::detail::printf_text;

/// The mean of an ensemble metric, or NaN when the ensemble lacks it.
double metric(const EnsembleResult& e, const char* name, double Estimate::*field) {
    const auto it = e.metrics.find(name);
    return it == e.metrics.end() ? kNaN : it->second.*field;
}

/// The coordination histogram as bars of fractions, and the panel around them.
struct Histogram {
    PlotPanel panel;
    double total = 0.0;
    double mean = 0.0;
};

const char* particles(int dimension) { return dimension == 3 ? "spheres" : "discs"; }
const char* particle(int dimension) { return dimension == 3 ? "sphere" : "disc"; }

Histogram histogram_panel(const std::map<std::uint32_t, std::size_t>& h, bool error_bars, int dimension) {
    Histogram out;
    double sum = 0.0;
    for (const auto& [f, c] : h) {
        out.total += static_cast<double>(c);
        sum += static_cast<double>(f) * static_cast<double>(c);
    }
    if (!(out.total > 0.0)) throw InputError("coordination plot: the histogram is empty");
    PlotPanel& p = out.panel;
    const std::string one = particle(dimension);
    p.x_label = "contacts per " + one + " (" + one + "-" + one + ")";
    p.y_label = std::string("fraction of ") + particles(dimension);
    p.integer_x = true;
    for (const auto& [f, c] : h) {
        const double q = static_cast<double>(c) / out.total;
        const double err = error_bars ? 1.96 * std::sqrt(q * (1.0 - q) / out.total) : 0.0;
        p.bars.push_back({static_cast<double>(f) - 0.4, static_cast<double>(f) + 0.4, q, err});
    }
    out.mean = sum / out.total;
    p.guides.push_back({true, out.mean, printf_text("mean %.2f", out.mean)});
    return out;
}

Figure coordination_plot(Histogram h, int dimension) {
    Figure fig;
    fig.title = std::string("Coordination number of the interior ") + particles(dimension);
    fig.panels.push_back(std::move(h.panel));
    return fig;
}

/// One quantity of the profile plot: per bin its value, its error bar (empty
/// for none) and the discs or runs behind it; and its interior value.
struct ProfileQuantity {
    std::vector<double> y, err, weight;
    double interior = kNaN;
};

struct ProfileData {
    bool ensemble = false;
    std::vector<double> lo, hi;
    ProfileQuantity packing_fraction, coordination;
    double rmax = kNaN, zone = kNaN;
    int dimension = 2;
    bool periodic = false;
    bool radial = false;    ///< a cylinder's radial profile (distance from the curved wall)
    bool cylinder = false;  ///< the container is a cylinder (its walls: floor and the curved one)
};

Figure profile_plot(const ProfileData& d) {
    if (d.lo.empty() || d.lo.size() != d.hi.size()) throw InputError("profile plot: there are no profile bins");
    Figure fig;
    fig.share_x = true;
    fig.title = d.radial     ? "Radial profiles against the distance from the cylinder wall (interior z range)"
                : d.ensemble ? "Profiles against the distance from the walls (ensemble mean, 95 % CI)"
                             : "Profiles against the distance from the walls";
    const char* walls = d.cylinder ? "(floor, cylinder)"
                        : d.periodic ? "(the floor; periodic sides)"
                        : d.dimension == 3 ? "(floor, left, right, front, back)"
                                           : "(floor, left, right)";
    const std::string x_label = (d.radial ? std::string("distance from the cylinder wall (volume: annuli; coordination: centres)")
                                          : std::string("distance of the centre from the nearest wall ") + walls) +
                                (std::isnan(d.rmax) ? std::string() : printf_text(";  Rmax = %g", d.rmax));
    struct Panel {
        const char* title;
        const char* y_label;
        const ProfileQuantity& q;
        bool skip_empty;
    };
    const Panel panels[] = {
        {"packing fraction", "packing fraction", d.packing_fraction, false},
        {"mean coordination", d.dimension == 3 ? "mean contacts per sphere" : "mean contacts per disc", d.coordination, true},
    };
    for (const Panel& panel : panels) {
        const ProfileQuantity& q = panel.q;
        PlotPanel p;
        p.title = panel.title;
        p.x_label = x_label;
        p.y_label = panel.y_label;
        PlotSeries s;
        s.label = d.ensemble ? "mean over runs" : d.radial ? "per annulus" : "per band";
        s.colour = kSeries;
        for (std::size_t i = 0; i < d.lo.size() && i < q.y.size(); ++i) {
            if (std::isnan(q.y[i])) continue;
            if (panel.skip_empty && i < q.weight.size() && !(q.weight[i] > 0.0)) continue;
            s.x.push_back(0.5 * (d.lo[i] + d.hi[i]));
            s.y.push_back(q.y[i]);
            if (!q.err.empty()) s.err.push_back(i < q.err.size() && !std::isnan(q.err[i]) ? q.err[i] : 0.0);
        }
        p.series.push_back(std::move(s));
        if (!std::isnan(q.interior)) p.guides.push_back({false, q.interior, printf_text("interior %.3f", q.interior)});
        if (!std::isnan(d.rmax) && !std::isnan(d.zone) && d.zone > 0.0)
            p.guides.push_back({true, d.zone * d.rmax, printf_text("zone %g Rmax", d.zone)});
        fig.panels.push_back(std::move(p));
    }
    return fig;
}

}  // namespace

PlotKind parse_plot_kind(std::string_view name) {
    if (name == "coordination") return PlotKind::Coordination;
    if (name == "profile") return PlotKind::Profile;
    if (name == "radius") return PlotKind::Radius;
    if (name == "compaction") return PlotKind::Compaction;
    if (name == "rdf") return PlotKind::Rdf;
    if (name == "sweep") return PlotKind::Sweep;
    if (name == "radial") return PlotKind::Radial;
    throw InputError("--what: '" + std::string(name) +
                     "' is not one of coordination|profile|radial|radius|voronoi|compaction|rdf|sweep");
}

Figure coordination_figure(const AnalysisResult& a) {
    Histogram h = histogram_panel(a.coordination.histogram, false, a.dimension);
    h.panel.title = printf_text("%.0f ", h.total) + particles(a.dimension) + printf_text(", mean %.3f", h.mean) +
                    printf_text(", std %.3f", a.coordination.std);
    h.panel.bars_label = std::string("interior ") + particles(a.dimension);
    return coordination_plot(std::move(h), a.dimension);
}

Figure coordination_figure(const EnsembleResult& e) {
    Histogram h = histogram_panel(e.coordination_histogram, true, e.dimension);
    h.panel.title = printf_text("%.0f ", h.total) + particles(e.dimension) +
                    (e.runs > 0 ? printf_text(" pooled over %.0f runs", static_cast<double>(e.runs)) : std::string()) +
                    printf_text(", mean %.3f", h.mean);
    const double ci = metric(e, "f_mean", &Estimate::ci95);
    if (!std::isnan(ci)) h.panel.title += printf_text(" +- %.3f", ci);
    h.panel.bars_label = "pooled fraction (95 % error bars)";
    return coordination_plot(std::move(h), e.dimension);
}

Figure profile_figure(const AnalysisResult& a) {
    ProfileData d;
    d.dimension = a.dimension;
    d.periodic = a.periodic;
    d.cylinder = a.cylinder;
    d.rmax = a.rmax;
    d.zone = a.zone;
    d.packing_fraction.interior = a.packing_fraction_interior;
    d.coordination.interior = a.coordination.mean;
    for (const ProfileBin& b : a.profiles) {
        d.lo.push_back(b.d_lo);
        d.hi.push_back(b.d_hi);
        d.packing_fraction.y.push_back(b.packing_fraction);
        d.coordination.y.push_back(b.mean_coordination);
        d.coordination.weight.push_back(static_cast<double>(b.count));
    }
    d.packing_fraction.weight = d.coordination.weight;
    return profile_plot(d);
}

Figure radial_profile_figure(const AnalysisResult& a) {
    if (a.radial_profile.empty())
        throw InputError("radial plot: the analysis has no radial profile (only a cylinder's has one)");
    ProfileData d;
    d.radial = true;
    d.cylinder = true;
    d.dimension = a.dimension;
    d.rmax = a.rmax;
    d.zone = a.zone;
    d.packing_fraction.interior = a.packing_fraction_interior;
    d.coordination.interior = a.coordination.mean;
    for (const ProfileBin& b : a.radial_profile) {
        d.lo.push_back(b.d_lo);
        d.hi.push_back(b.d_hi);
        d.packing_fraction.y.push_back(b.packing_fraction);
        d.coordination.y.push_back(b.mean_coordination);
        d.coordination.weight.push_back(static_cast<double>(b.count));
    }
    d.packing_fraction.weight = d.coordination.weight;
    return profile_plot(d);
}

Figure profile_figure(const EnsembleResult& e) {
    ProfileData d;
    d.ensemble = true;
    d.dimension = e.dimension;
    d.periodic = e.periodic;
    d.rmax = e.rmax;
    d.zone = e.zone;
    d.packing_fraction.interior = metric(e, "packing_fraction_interior", &Estimate::mean);
    d.coordination.interior = metric(e, "f_mean", &Estimate::mean);
    for (const PooledProfileBin& b : e.profiles) {
        d.lo.push_back(b.d_lo);
        d.hi.push_back(b.d_hi);
        for (auto [q, est] : {std::pair{&d.packing_fraction, &b.packing_fraction},
                              std::pair{&d.coordination, &b.mean_coordination}}) {
            q->y.push_back(est->mean);
            q->err.push_back(est->ci95);
            q->weight.push_back(static_cast<double>(est->count));
        }
    }
    return profile_plot(d);
}

namespace {

// The radii of "mixture:R:F,R:F,...[:basis]" (the description written by
// RadiusDistribution::describe()); empty when it is not a mixture.
std::vector<double> mixture_radii(const std::string& description) {
    std::vector<double> out;
    const std::string prefix = "mixture:";
    if (description.rfind(prefix, 0) != 0) return out;
    std::string rest = description.substr(prefix.size());
    std::size_t pos = 0;
    while (pos < rest.size()) {
        const std::size_t comma = rest.find(',', pos);
        const std::string item = rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        try {
            out.push_back(std::stod(item));  // "R:F" or "R:F:basis": the radius comes first
        } catch (const std::logic_error&) {
            return {};
        }
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return out;
}

}  // namespace

Figure radius_figure(const std::vector<double>& radii, const RadiusDistribution* requested,
                     const std::string& description, int bins, std::size_t runs) {
    const std::size_t n = radii.size();
    if (n == 0) throw InputError("radius plot: the packing has no discs");
    const auto [data_lo, data_hi] = std::minmax_element(radii.begin(), radii.end());
    double lo = *data_lo, hi = *data_hi;
    if (requested != nullptr) {
        lo = std::min(lo, requested->rmin());
        hi = std::max(hi, requested->rmax());
    }
    Figure fig;
    fig.title = "Radii of the " + std::to_string(n) + " placed discs" +
                (runs > 1 ? " of " + std::to_string(runs) + " packings" : std::string());
    PlotPanel p;
    p.title = description.empty() ? std::string("radius distribution") : "requested: " + description;
    p.x_label = "radius";
    p.y_label = "discs";
    p.bars_label = runs > 1 ? "placed discs (95 % Poisson error bars)" : "placed discs";
    const auto poisson = [&](double count) { return runs > 1 ? 1.96 * std::sqrt(count) : 0.0; };
    const double dn = static_cast<double>(n);
    std::set<double> distinct(radii.begin(), radii.end());
    const bool discrete_kind = requested != nullptr && (requested->kind() == RadiusDistribution::Kind::Mono ||
                                                        requested->kind() == RadiusDistribution::Kind::Mixture);
    if (discrete_kind || hi <= lo || (requested == nullptr && distinct.size() <= 8)) {
        // One bar per radius.
        for (double r : mixture_radii(description)) distinct.insert(r);
        if (requested != nullptr && requested->kind() == RadiusDistribution::Kind::Mono)
            distinct.insert(requested->rmin());
        const std::vector<double> rs(distinct.begin(), distinct.end());
        double spacing = rs.back() > 0.0 ? 0.25 * rs.back() : 1.0;
        for (std::size_t k = 1; k < rs.size(); ++k) spacing = std::min(spacing, rs[k] - rs[k - 1]);
        const double half = 0.3 * spacing;
        p.x_min = 0.0;  // radii in context: from 0 to a little beyond the largest
        p.x_max = rs.back() + std::max(3.0 * half, 0.15 * rs.back());
        std::map<double, double> count;
        for (double r : radii) count[r] += 1.0;
        PlotSeries expected;
        expected.label = "requested (n x fraction)";
        expected.line = false;
        expected.colour = kExpected;
        double previous = 0.0;
        for (double r : rs) {
            p.bars.push_back({r - half, r + half, count[r], poisson(count[r])});
            if (requested != nullptr) {
                const double c = requested->cdf(r);
                expected.x.push_back(r);
                expected.y.push_back(dn * (c - previous));
                previous = c;
            }
        }
        if (requested != nullptr) p.series.push_back(std::move(expected));
    } else {
        const int nb = bins > 0 ? bins : std::clamp(static_cast<int>(std::lround(std::sqrt(dn))), 5, 30);
        const double width = (hi - lo) / nb;
        std::vector<double> count(static_cast<std::size_t>(nb), 0.0);
        for (double r : radii) {
            const auto k = static_cast<std::size_t>(std::clamp(std::floor((r - lo) / width), 0.0, nb - 1.0));
            count[k] += 1.0;
        }
        PlotSeries expected;
        expected.label = "requested distribution";
        expected.colour = kExpected;
        for (int k = 0; k < nb; ++k) {
            const double a = lo + k * width, b = k + 1 == nb ? hi : lo + (k + 1) * width;
            const double c = count[static_cast<std::size_t>(k)];
            p.bars.push_back({a, b, c, poisson(c)});
            if (requested != nullptr) {
                expected.x.push_back(0.5 * (a + b));
                expected.y.push_back(dn * (requested->cdf(b) - requested->cdf(a)));
            }
        }
        p.y_label = "discs per bin";
        if (requested != nullptr) p.series.push_back(std::move(expected));
    }
    fig.panels.push_back(std::move(p));
    return fig;
}

}  // namespace pourpack::render
