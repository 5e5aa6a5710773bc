// The plot of `pourpack plot --what rdf`: g(r) of rdf.csv (rdf.hpp) as one
// bar per bin, the ideal gas g = 1 and, for equal particles, the neighbour shells of
// the densest lattice as guides.
#include <cmath>
#include <cstdio>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render/plots.hpp"

namespace pourpack::render {

Figure rdf_figure(const std::vector<double>& r, const std::vector<double>& g, double diameter, int dimension,
                  const std::string& title) {
    if (r.empty()) throw InputError("rdf plot: no bins");
    if (r.size() != g.size()) throw InputError("rdf plot: r and g differ in length");
    Figure fig;
    fig.title = title;
    PlotPanel p;
    p.x_label = "r (length units)";
    p.y_label = "g(r)";
    char buf[160];
    std::snprintf(buf, sizeof buf, "radial distribution function, %zu bins of %.3g", r.size(),
                  r.size() > 1 ? r[1] - r[0] : 2.0 * r[0]);
    p.title = buf;
    p.x_min = 0.0;
    p.x_max = r.back() + 0.5 * (r.size() > 1 ? r[1] - r[0] : 2.0 * r[0]);
    // One bar per bin (g is a histogram), so the axis starts at g = 0.
    const double half = 0.5 * (r.size() > 1 ? r[1] - r[0] : 2.0 * r[0]);
    for (std::size_t k = 0; k < r.size(); ++k) p.bars.push_back({r[k] - half, r[k] + half, g[k], 0.0});
    p.bars_label = "g(r), one bar per bin";
    p.bar_colour = 0xD1495B;
    p.guides.push_back({false, 1.0, "ideal gas, g = 1"});
    if (diameter > 0.0) {
        const double shells2[] = {1.0, std::sqrt(3.0), 2.0};
        const double shells3[] = {1.0, std::sqrt(2.0), std::sqrt(3.0), 2.0};
        const bool three = dimension == 3;
        const std::size_t n = three ? 4 : 3;
        for (std::size_t k = 0; k < n; ++k) {
            const double d = diameter * (three ? shells3[k] : shells2[k]);
            if (d > p.x_max) break;
            p.guides.push_back({true, d, k == 0 ? (three ? "fcc shells d, sqrt2 d, sqrt3 d, 2d"
                                                         : "hexagonal shells d, sqrt3 d, 2d")
                                                : ""});
        }
    }
    fig.panels.push_back(std::move(p));
    return fig;
}

}  // namespace pourpack::render
