// The radial distribution function g(r) (rdf.hpp): centres from the window
// a band of max(zone, r_max / Rmax) Rmax inside the packed region, every
// particle a neighbour, pairs binned through a cell grid of side >= r_max.
#include "pourpack/rdf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "geometry/neighbour_grid.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"

namespace pourpack {

// (Named for the file: a unity build batches it with others' helpers.)
namespace {

std::string rdf_text(double v) { return pourpack::detail::shortest_text(v); }

// The measure of a ball of radius r: pi r^2 (2D), 4/3 pi r^3 (3D).
double rdf_ball(double r, int dim) noexcept {
    return dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
}

}  // namespace

RadialDistribution::RadialDistribution(RdfOptions options) : options_(options) {
    if (!std::isfinite(options_.r_max) || options_.r_max < 0.0)
        throw InputError("rdf: r_max must be a finite number >= 0 (0: 5 Rmax), got " + rdf_text(options_.r_max));
    if (!std::isfinite(options_.bin) || options_.bin < 0.0)
        throw InputError("rdf: bin must be a finite number >= 0 (0: 6 Rmin / 121), got " + rdf_text(options_.bin));
    if (!std::isfinite(options_.zone) || options_.zone < 0.0)
        throw InputError("rdf: zone must be a finite number >= 0, got " + rdf_text(options_.zone));
}

void RadialDistribution::compute(const Packing& p) {
    const std::size_t n = p.size();
    if (n == 0) throw InputError("rdf: the packing holds no particles");
    const int dim = p.dimension(), up = dim - 1;
    const double rmax = p.max_radius(), rmin = p.min_radius();
    r_max_ = options_.r_max > 0.0 ? options_.r_max : 5.0 * rmax;
    // 6 Rmin / 121 (about Rmin / 20): 2 Rmin = 40 1/3 bins and 4 Rmin =
    // 80 2/3 bins, so the contact shells of equal particles lie inside a
    // bin, not on an edge where rounding would split them between two.
    bin_ = options_.bin > 0.0 ? options_.bin : 6.0 * rmin / 121.0;
    if (!(bin_ > 0.0)) throw InputError("rdf: the bin width is 0 (particles of radius 0?)");
    const double bins_real = std::ceil(r_max_ / bin_);
    if (!(bins_real <= 1e7))
        throw InputError("rdf: " + rdf_text(r_max_) + " / " + rdf_text(bin_) + " gives more than 10^7 bins");
    const auto bins = static_cast<std::size_t>(bins_real);
    for (int a = 0; a < up; ++a)
        if (p.box.wraps(a) && r_max_ > 0.5 * p.box.extent(a))
            throw InputError("rdf: r_max " + rdf_text(r_max_) + " is more than half the periodic side " +
                             rdf_text(p.box.extent(a)));

    // The centre window: a band from the floor, the side walls and the top surface.
    band_ = std::max(options_.zone * rmax, r_max_);
    std::array<double, 3> lo{}, hi{};
    double window = 1.0;
    for (int a = 0; a < up; ++a) {
        lo[a] = p.box.wraps(a) ? 0.0 : band_;
        hi[a] = p.box.wraps(a) ? p.box.extent(a) : p.box.extent(a) - band_;
        window *= std::max(0.0, hi[a] - lo[a]);
    }
    lo[up] = band_;
    hi[up] = lowest_surface(p) - band_;
    window *= std::max(0.0, hi[up] - lo[up]);

    std::vector<std::size_t> centre_ids;
    for (std::size_t i = 0; i < n; ++i) {
        double c[3];
        p.centre(i, c);
        bool in = true;
        for (int a = 0; a < dim && in; ++a) in = c[a] >= lo[a] && c[a] < hi[a];
        if (in) centre_ids.push_back(i);
    }
    centres_ = centre_ids.size();
    density_ = window > 0.0 ? static_cast<double>(centres_) / window : 0.0;

    // The cell grid over the centres' extent, cells of side >= r_max.
    std::array<detail::NeighbourGrid::Axis, 3> axes{};
    for (int a = 0; a < dim; ++a) {
        const std::vector<double>& c = p.coord(a);
        const auto [mn, mx] = std::minmax_element(c.begin(), c.end());
        detail::NeighbourGrid::Axis& ax = axes[a];
        ax.origin = p.box.wraps(a) ? 0.0 : *mn;
        const double extent = p.box.wraps(a) ? p.box.extent(a) : *mx - *mn;
        // At most 4096 cells per axis in 2D, 256 in 3D (2^24 in all) keep the grid small.
        const double k = std::floor(extent / r_max_);
        ax.cells = static_cast<std::size_t>(std::clamp(k, 1.0, dim == 3 ? 256.0 : 4096.0));
        ax.side = extent > 0.0 ? extent / static_cast<double>(ax.cells) : 1.0;
        ax.period = p.box.wraps(a) ? p.box.extent(a) : 0.0;
    }
    detail::NeighbourGrid grid;
    grid.build(dim, n, {p.x.data(), p.y.data(), p.z.data()}, axes);

    counts_.assign(bins, 0);
    const double r2_max = r_max_ * r_max_;
    for (const std::size_t i : centre_ids) {
        grid.for_each_near(i, [&](std::uint32_t j) {
            if (j == i) return;
            // From i to j, as coord[a][j] - coord[a][i].
            const double d2 = grid.distance2(j, i);
            if (d2 >= r2_max) return;
            const auto k = static_cast<std::size_t>(std::sqrt(d2) / bin_);
            if (k < bins) ++counts_[k];
        });
    }

    r_.resize(bins);
    g_.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k) {
        const double r0 = static_cast<double>(k) * bin_, r1 = r0 + bin_;
        r_[k] = r0 + 0.5 * bin_;
        const double shell = rdf_ball(r1, dim) - rdf_ball(r0, dim);
        if (centres_ > 0 && density_ > 0.0)
            g_[k] = static_cast<double>(counts_[k]) / (static_cast<double>(centres_) * density_ * shell);
    }
}

std::string rdf_csv_text(const RadialDistribution& rdf) {
    std::string out = "r,g\n";
    char line[96];
    for (std::size_t k = 0; k < rdf.r().size(); ++k) {
        std::snprintf(line, sizeof line, "%.17g,%.17g\n", rdf.r()[k], rdf.g()[k]);
        out += line;
    }
    return out;
}

void write_rdf_csv(const std::string& path, const RadialDistribution& rdf) {
    io::write_text_file(path, rdf_csv_text(rdf));
}

void read_rdf_csv(const std::string& path, std::vector<double>& r, std::vector<double>& g) {
    using io::detail::bad_line;
    using io::detail::quote;
    io::detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) throw InputError(path + ": empty file (rdf.csv starts with its header r,g)");
    if (line != "r,g") bad_line(path, 1, "the header is " + quote(line) + ", expected 'r,g'");
    r.clear();
    g.clear();
    std::string_view f[2];
    while (reader.next(line)) {
        const std::size_t k = reader.line_number();
        const std::size_t count = io::detail::split_fields(line, f, 2);
        if (count != 2) bad_line(path, k, "expected 2 columns, found " + std::to_string(count));
        double rv = 0.0, gv = 0.0;
        if (!io::detail::parse_double(f[0], rv) || !std::isfinite(rv) || rv < 0.0)
            bad_line(path, k, "r " + quote(f[0]) + " is not a finite number >= 0");
        if (!r.empty() && !(rv > r.back())) bad_line(path, k, "r " + quote(f[0]) + " does not increase");
        if (!io::detail::parse_double(f[1], gv) || !std::isfinite(gv) || gv < 0.0)
            bad_line(path, k, "g " + quote(f[1]) + " is not a finite number >= 0");
        r.push_back(rv);
        g.push_back(gv);
    }
    if (r.empty()) throw InputError(path + ": no line after the header r,g");
}

}  // namespace pourpack
