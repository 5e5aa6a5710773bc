// The plots of `pourpack plot`, as figures (data only): built from
// analysis.json, ensemble.json and the placed radii.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render.hpp"

namespace pourpack::render {

namespace {

using nlohmann::json;

constexpr Colour kExpected = 0xD1495B;
constexpr Colour kSeries = 0x31688E;

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

/// doc[a][b]... as a double, or NaN when a key is missing or not a number.
double number_at(const json& doc, std::initializer_list<const char*> path) {
    const json* j = &doc;
    for (const char* key : path) {
        if (!j->is_object() || !j->contains(key)) return std::nan("");
        j = &(*j)[key];
    }
    return j->is_number() ? j->get<double>() : std::nan("");
}

std::vector<double> numbers(const json& array) {
    std::vector<double> v;
    for (const json& x : array) v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
    return v;
}

/// A JSON histogram {"2": 37, "3": 120, ...} sorted by value.
std::map<long, double> histogram(const json& h) {
    std::map<long, double> out;
    for (const auto& [key, count] : h.items()) {
        std::size_t used = 0;
        const long f = std::stol(key, &used);
        if (used != key.size()) throw InputError("histogram key '" + key + "' is not a whole number");
        out[f] = count.get<double>();
    }
    return out;
}

template <class Build>
Figure guarded(const char* what, Build&& build) {
    try {
        return build();
    } catch (const json::exception& e) {
        throw InputError(std::string(what) + ": " + e.what());
    } catch (const std::logic_error& e) {  // std::stol
        throw InputError(std::string(what) + ": " + e.what());
    }
}

}  // namespace

PlotKind parse_plot_kind(std::string_view name) {
    if (name == "coordination") return PlotKind::Coordination;
    if (name == "profile") return PlotKind::Profile;
    if (name == "radius") return PlotKind::Radius;
    throw InputError("--what: '" + std::string(name) + "' is not one of coordination|profile|radius");
}

Figure coordination_figure(const json& doc) {
    return guarded("coordination plot", [&] {
        const bool ensemble = doc.contains("coordination_histogram");
        if (!ensemble && !doc.contains("coordination"))
            throw InputError(
                "coordination plot: neither 'coordination' (analysis.json) nor "
                "'coordination_histogram' (ensemble.json) is there");
        const std::map<long, double> h =
            histogram(ensemble ? doc.at("coordination_histogram") : doc.at("coordination").at("histogram"));
        double total = 0.0, sum = 0.0;
        for (const auto& [f, c] : h) {
            total += c;
            sum += static_cast<double>(f) * c;
        }
        if (!(total > 0.0)) throw InputError("coordination plot: the histogram is empty");
        Figure fig;
        fig.title = "Coordination number of the interior discs";
        PlotPanel p;
        p.x_label = "contacts per disc (disc-disc)";
        p.y_label = "fraction of discs";
        p.integer_x = true;
        for (const auto& [f, c] : h) {
            const double q = c / total;
            const double err = ensemble ? 1.96 * std::sqrt(q * (1.0 - q) / total) : 0.0;
            p.bars.push_back({static_cast<double>(f) - 0.4, static_cast<double>(f) + 0.4, q, err});
        }
        const double mean = sum / total;
        if (ensemble) {
            const double runs = number_at(doc, {"runs"});
            p.title = fmt("%.0f discs", total) + (std::isnan(runs) ? "" : fmt(" pooled over %.0f runs", runs)) +
                      fmt(", mean %.3f", mean);
            const double ci = number_at(doc, {"metrics", "f_mean", "ci95"});
            if (!std::isnan(ci)) p.title += fmt(" +- %.3f", ci);
            p.bars_label = "pooled fraction (95 % error bars)";
        } else {
            const double sd = number_at(doc, {"coordination", "std"});
            p.title =
                fmt("%.0f discs", total) + fmt(", mean %.3f", mean) + (std::isnan(sd) ? "" : fmt(", std %.3f", sd));
            p.bars_label = "interior discs";
        }
        p.guides.push_back({true, mean, fmt("mean %.2f", mean)});
        fig.panels.push_back(std::move(p));
        return fig;
    });
}

Figure profile_figure(const json& doc) {
    return guarded("profile plot", [&] {
        if (!doc.contains("profiles")) throw InputError("profile plot: no 'profiles' in the file");
        const json& pr = doc.at("profiles");
        const std::vector<double> lo = numbers(pr.at("d_lo")), hi = numbers(pr.at("d_hi"));
        if (lo.size() != hi.size() || lo.empty())
            throw InputError("profile plot: 'd_lo' and 'd_hi' are empty or differ");
        const bool ensemble = pr.at("packing_fraction").is_object();
        auto top_or_parameters = [&](const char* key) {
            const double v = number_at(doc, {key});
            return std::isnan(v) ? number_at(doc, {"parameters", key}) : v;
        };
        const double rmax = top_or_parameters("rmax"), zone = top_or_parameters("zone");
        Figure fig;
        fig.share_x = true;
        fig.title = ensemble ? "Profiles against the distance from the walls (ensemble mean, 95 % CI)"
                             : "Profiles against the distance from the walls";
        const std::string x_label = "distance of the centre from the nearest wall (floor, left, right)" +
                                    (std::isnan(rmax) ? std::string() : fmt(";  Rmax = %g", rmax));
        struct Quantity {
            const char* key;
            const char* title;
            const char* y_label;
            double interior;
            bool skip_empty;
        };
        const Quantity quantities[] = {
            {"packing_fraction", "packing fraction", "packing fraction",
             ensemble ? number_at(doc, {"metrics", "packing_fraction_interior", "mean"})
                      : number_at(doc, {"packing_fraction_interior"}),
             false},
            {"mean_coordination", "mean coordination", "mean contacts per disc",
             ensemble ? number_at(doc, {"metrics", "f_mean", "mean"}) : number_at(doc, {"coordination", "mean"}), true},
        };
        for (const Quantity& q : quantities) {
            PlotPanel p;
            p.title = q.title;
            p.x_label = x_label;
            p.y_label = q.y_label;
            PlotSeries s;
            s.label = ensemble ? "mean over runs" : "per band";
            s.colour = kSeries;
            const json& node = pr.at(q.key);
            const std::vector<double> y = numbers(ensemble ? node.at("mean") : node);
            const std::vector<double> err =
                ensemble && node.contains("ci95") ? numbers(node.at("ci95")) : std::vector<double>{};
            std::vector<double> weight;  // discs (single) or runs (ensemble) behind each bin
            if (!ensemble && pr.contains("count")) weight = numbers(pr.at("count"));
            if (ensemble && node.contains("runs")) weight = numbers(node.at("runs"));
            for (std::size_t i = 0; i < lo.size() && i < y.size(); ++i) {
                if (std::isnan(y[i])) continue;
                if (q.skip_empty && i < weight.size() && !(weight[i] > 0.0)) continue;
                s.x.push_back(0.5 * (lo[i] + hi[i]));
                s.y.push_back(y[i]);
                if (!err.empty()) s.err.push_back(i < err.size() && !std::isnan(err[i]) ? err[i] : 0.0);
            }
            p.series.push_back(std::move(s));
            if (!std::isnan(q.interior)) p.guides.push_back({false, q.interior, fmt("interior %.3f", q.interior)});
            if (!std::isnan(rmax) && !std::isnan(zone) && zone > 0.0)
                p.guides.push_back({true, zone * rmax, fmt("zone %g Rmax", zone)});
            fig.panels.push_back(std::move(p));
        }
        return fig;
    });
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
