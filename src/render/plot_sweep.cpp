// The plot of `pourpack plot --what sweep`: one metric of sweep.csv against
// one parameter, a series per combination of the other parameters.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/error.hpp"
#include "pourpack/render/plots.hpp"

namespace pourpack::render {

namespace {

bool finite_number(const std::string& text, double& v) { return io::detail::parse_double(text, v) && std::isfinite(v); }

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

Figure sweep_figure(const SweepTable& t, const std::string& x, const std::string& metric) {
    const auto xi = std::find(t.parameters.begin(), t.parameters.end(), x);
    if (xi == t.parameters.end())
        throw InputError("--x: '" + x + "' is not a parameter of the sweep (" + joined(t.parameters) + ")");
    const auto mi = std::find(t.metrics.begin(), t.metrics.end(), metric);
    if (mi == t.metrics.end()) throw InputError("--y: '" + metric + "' is not a metric (" + joined(t.metrics) + ")");
    const std::size_t px = static_cast<std::size_t>(xi - t.parameters.begin());
    const std::size_t m = static_cast<std::size_t>(mi - t.metrics.begin());

    // The x positions: the values themselves when all are numbers, else
    // 1, 2, ... in their first appearance.
    std::vector<std::string> levels;
    bool numeric = true;
    for (const auto& row : t.values) {
        double v = 0.0;
        numeric = numeric && finite_number(row[px], v);
        if (std::find(levels.begin(), levels.end(), row[px]) == levels.end()) levels.push_back(row[px]);
    }
    auto position = [&](const std::string& value) {
        double v = 0.0;
        if (numeric && finite_number(value, v)) return v;
        return 1.0 + static_cast<double>(std::find(levels.begin(), levels.end(), value) - levels.begin());
    };

    static const Colour kColours[] = {0x31688E, 0xD1495B, 0x35B779, 0xE8A33D, 0x6A4C93, 0x444444, 0x1F9E89, 0xB5651D};
    PlotPanel p;
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < t.values.size(); ++i) {
        std::string key;
        for (std::size_t j = 0; j < t.parameters.size(); ++j)
            if (j != px) key += (key.empty() ? "" : ", ") + t.parameters[j] + " = " + t.values[i][j];
        auto k = static_cast<std::size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
        if (k == keys.size()) {
            keys.push_back(key);
            PlotSeries s;
            s.label = key.empty() ? metric : key;
            s.colour = kColours[k % (sizeof kColours / sizeof kColours[0])];
            p.series.push_back(std::move(s));
        }
        PlotSeries& s = p.series[k];
        s.x.push_back(position(t.values[i][px]));
        s.y.push_back(t.mean[m][i]);
        s.err.push_back(std::isfinite(t.ci95[m][i]) ? t.ci95[m][i] : 0.0);
    }
    // Each series in increasing x (a line joins its points in that order).
    for (PlotSeries& s : p.series) {
        std::vector<std::size_t> order(s.x.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
        PlotSeries sorted = s;
        for (std::size_t k = 0; k < order.size(); ++k) {
            sorted.x[k] = s.x[order[k]];
            sorted.y[k] = s.y[order[k]];
            sorted.err[k] = s.err[order[k]];
        }
        s = std::move(sorted);
    }
    p.x_label = x;
    if (!numeric) {
        p.integer_x = true;
        p.x_min = 0.5;
        p.x_max = static_cast<double>(levels.size()) + 0.5;
        p.x_label += ":";
        for (std::size_t k = 0; k < levels.size(); ++k)
            p.x_label += (k ? ", " : " ") + std::to_string(k + 1) + " = " + levels[k];
    }
    p.y_label = metric + " (mean, 95 % interval)";
    const std::uint64_t runs_min = *std::min_element(t.runs.begin(), t.runs.end());
    const std::uint64_t runs_max = *std::max_element(t.runs.begin(), t.runs.end());
    p.title = std::to_string(t.values.size()) + " points, " +
              (runs_min == runs_max ? std::to_string(runs_min) : std::to_string(runs_min) + ".." + std::to_string(runs_max)) +
              " runs each";
    Figure fig;
    fig.title = "sweep: " + metric + " against " + x;
    fig.panels.push_back(std::move(p));
    return fig;
}

}  // namespace pourpack::render
