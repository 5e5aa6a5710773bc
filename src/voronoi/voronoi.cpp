// VoronoiTessellation: the back end of the packing's dimension, then what both
// dimensions share: neighbour lists, local packing fractions, the contacts
// that are (not) cell neighbours, and the interior statistics.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "pourpack/analysis.hpp"
#include "pourpack/coordination.hpp"
#include "pourpack/error.hpp"
#include "pourpack/voronoi.hpp"
#include "voronoi/backends.hpp"

namespace pourpack {

namespace {

double particle_measure(double r, int dimension) {
    return dimension == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
}

FractionHistogram fraction_histogram(const std::vector<double>& v, const std::vector<std::uint8_t>& mask, int bins) {
    FractionHistogram h;
    h.edges.resize(static_cast<std::size_t>(bins) + 1);
    for (int k = 0; k <= bins; ++k) h.edges[static_cast<std::size_t>(k)] = static_cast<double>(k) / bins;
    h.counts.assign(static_cast<std::size_t>(bins), 0);
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!mask[i]) continue;
        const double x = v[i];
        if (h.count == 0) h.min = h.max = x;
        ++h.count;
        sum += x;
        sum2 += x * x;
        h.min = std::min(h.min, x);
        h.max = std::max(h.max, x);
        const double b = std::floor(std::clamp(x, 0.0, 1.0) * bins);
        ++h.counts[std::min(static_cast<std::size_t>(b), static_cast<std::size_t>(bins) - 1)];
    }
    if (h.count) {
        const double c = static_cast<double>(h.count);
        h.mean = sum / c;
        h.std = std::sqrt(std::max(0.0, sum2 / c - h.mean * h.mean));
    }
    return h;
}


// Radius classes as analyze's by_radius (analysis.hpp), of the mean local
// packing fraction.
std::vector<FractionByClass> by_radius(const Packing& p, const std::vector<double>& phi,
                                       const std::vector<std::uint8_t>& mask, int bins) {
    std::vector<FractionByClass> out;
    for (const RadiusClass& c : radius_class_means(p, phi, mask, bins))
        out.push_back({c.r_lo, c.r_hi, c.count, c.mean_coordination});
    return out;
}

}  // namespace

VoronoiTessellation::VoronoiTessellation(VoronoiOptions options) : options_(options) {
    if (!(options_.zone >= 0.0 && options_.zone <= 1e6))
        throw InputError("voronoi: zone must be in [0, 1e6], got " + std::to_string(options_.zone));
    if (options_.fraction_bins < 1 || options_.fraction_bins > 100000)
        throw InputError("voronoi: fraction_bins must be in [1, 100000], got " + std::to_string(options_.fraction_bins));
    if (options_.radius_classes < 1) throw InputError("voronoi: radius_classes must be >= 1");
}

void VoronoiTessellation::compute(const Packing& p, const ContactGraph& g) {
    const int dim = p.dimension();
    if (dim != 2 && dim != 3) throw InputError("voronoi: dimension must be 2 or 3, got " + std::to_string(dim));
    const std::size_t n = p.size();
    if (n == 0) throw InputError("voronoi: the packing holds no particles");
    if (g.discs() != n || g.dimension() != dim)
        throw InputError("voronoi: the contact graph has " + std::to_string(g.discs()) + " particles, the packing " +
                         std::to_string(n));
    VoronoiResult& res = result_;
    res = VoronoiResult{};
    res.dimension = dim;
    res.n = n;
    res.periodic = p.box.periodic;
    res.width = p.box.width;
    res.depth = dim == 3 ? p.box.depth : 0.0;
    res.height = p.box.has_lid() ? p.box.height : p.top();
    res.cylinder = dim == 3 && p.box.cylinder;
    res.cyl_radius = res.cylinder ? p.box.cyl_radius : 0.0;
    res.box_measure = res.cylinder ? std::numbers::pi * res.cyl_radius * res.cyl_radius * res.height
                                   : res.width * res.height * (dim == 3 ? res.depth : 1.0);
    res.zone = options_.zone;

    voronoi_detail::CellOutput out;
    if (dim == 2)
        voronoi_detail::laguerre_2d(p, res.height, options_.keep_cells, out);
    else
        voronoi_detail::radical_3d(p, res.height, options_.keep_cells, out);
    res.periodic_band = out.periodic_band;
    res.measure = std::move(out.measure);

    // Neighbour lists: the distinct particles across a face of positive extent.
    const VoronoiCells& cells = out.cells;
    const double rmax = p.max_radius();
    const double tiny = dim == 2 ? 1e-9 * rmax : 1e-14 * rmax * rmax;
    res.neighbour_offsets.assign(n + 1, 0);
    res.neighbour_ids.reserve(cells.face_neighbour.size());
    std::vector<std::uint32_t> scratch;
    for (std::size_t i = 0; i < n; ++i) {
        scratch.clear();
        for (std::size_t f = cells.cell_faces[i]; f < cells.cell_faces[i + 1]; ++f) {
            const std::int64_t j = cells.face_neighbour[f];
            if (j >= 0 && static_cast<std::size_t>(j) != i && cells.face_extent[f] > tiny)
                scratch.push_back(static_cast<std::uint32_t>(j));
        }
        std::sort(scratch.begin(), scratch.end());
        scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
        res.neighbour_ids.insert(res.neighbour_ids.end(), scratch.begin(), scratch.end());
        res.neighbour_offsets[i + 1] = res.neighbour_ids.size();
    }
    res.neighbours.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        res.neighbours[i] = static_cast<std::uint32_t>(res.neighbour_offsets[i + 1] - res.neighbour_offsets[i]);
    auto neighbours_of = [&](std::uint32_t i, std::uint32_t j) {
        const auto b = res.neighbour_ids.begin() + static_cast<std::ptrdiff_t>(res.neighbour_offsets[i]);
        const auto e = res.neighbour_ids.begin() + static_cast<std::ptrdiff_t>(res.neighbour_offsets[i + 1]);
        return std::binary_search(b, e, j);
    };

    res.local_packing_fraction.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        res.measure_sum += res.measure[i];
        res.local_packing_fraction[i] = res.measure[i] > 0.0 ? particle_measure(p.r[i], dim) / res.measure[i] : 0.0;
        if (!(res.measure[i] > 0.0)) ++res.empty_cells;
        else if (!out.holds_centre[i]) ++res.centres_outside;
    }
    res.tiling_error = std::abs(res.measure_sum - res.box_measure) / res.box_measure;

    // Contacts against the cells.
    res.contacts = g.coordination();
    res.contacts_shared.assign(n, 0);
    for (const Edge& e : g.edges()) {
        if (e.row >= n) continue;
        ++res.contact_pairs;
        const bool shared = neighbours_of(e.row, e.col) && neighbours_of(e.col, e.row);
        if (shared) {
            ++res.contact_pairs_shared;
            ++res.contacts_shared[e.row];
            ++res.contacts_shared[e.col];
            continue;
        }
        if (res.exceptions.size() >= 100) continue;
        double d2 = 0.0;
        for (int a = 0; a < dim; ++a) {
            const double d = p.box.min_image(a, p.coord(a)[e.row] - p.coord(a)[e.col]);
            d2 += d * d;
        }
        const double gap = std::sqrt(d2) - p.r[e.row] - p.r[e.col];
        std::string why;
        if (!(res.measure[e.row] > 0.0) || !(res.measure[e.col] > 0.0))
            why = "a cell is empty (the particles overlap)";
        else if (gap > 0.0)
            why = "not touching (gap " + std::to_string(gap) + " within eps): another particle's cell lies between";
        else
            why = "touching, yet no shared face (a degenerate vertex)";
        res.exceptions.push_back({e.row, e.col, gap, why});
    }
    res.contacts_shared_fraction =
        res.contact_pairs ? static_cast<double>(res.contact_pairs_shared) / static_cast<double>(res.contact_pairs) : 1.0;

    // Interior statistics, over analyze's interior.
    res.interior = interior_mask(p, options_.zone);
    res.neighbour_stats = summarize_counts(res.neighbours, res.interior);
    res.interior_n = res.neighbour_stats.count;
    res.fraction = fraction_histogram(res.local_packing_fraction, res.interior, options_.fraction_bins);
    std::map<std::uint32_t, std::pair<std::size_t, double>> by_f;
    for (std::size_t i = 0; i < n; ++i) {
        if (!res.interior[i]) continue;
        auto& [count, sum] = by_f[res.contacts[i]];
        ++count;
        sum += res.local_packing_fraction[i];
    }
    for (const auto& [f, cs] : by_f)
        res.by_coordination.push_back({static_cast<double>(f), static_cast<double>(f), cs.first,
                                       cs.second / static_cast<double>(cs.first)});
    if (p.min_radius() != p.max_radius())
        res.by_radius = by_radius(p, res.local_packing_fraction, res.interior, options_.radius_classes);
    if (options_.keep_cells) res.cells = std::move(out.cells);
}

}  // namespace pourpack
