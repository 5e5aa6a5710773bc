#include "disc_style.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "pourpack/bond_order.hpp"

namespace pourpack::render::detail {

namespace {

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

constexpr std::size_t kClusterSwatches = 6;
constexpr double kQ6Top = 0.6;  // the top of the q6 colour bar (fcc 0.575)

DiscStyle clusters(const ContactGraph& graph) {
    DiscStyle s;
    const std::vector<std::uint32_t> rank = contact_clusters(graph);
    std::vector<std::size_t> size;
    for (std::uint32_t k : rank) {
        if (k >= size.size()) size.resize(k + 1, 0);
        ++size[k];
    }
    s.colours.resize(rank.size());
    for (std::size_t i = 0; i < rank.size(); ++i) s.colours[i] = cluster_colour(rank[i], size[rank[i]]);
    // Ranks are by size, so the clusters of two or more discs come first.
    const auto big =
        static_cast<std::size_t>(std::count_if(size.begin(), size.end(), [](std::size_t c) { return c > 1; }));
    const std::size_t isolated = size.size() - big;
    s.legend.kind = Legend::Kind::Swatches;
    s.legend.title = std::to_string(size.size()) + (size.size() == 1 ? " cluster" : " clusters");
    for (std::size_t k = 0; k < std::min(big, kClusterSwatches); ++k)
        s.legend.swatches.emplace_back(cluster_colour(static_cast<std::uint32_t>(k), size[k]),
                                       std::to_string(size[k]) + " discs");
    if (big > kClusterSwatches) {
        // (Appended, not "+" + ...: g++ 12 warns wrongly about that, PR 105329.)
        s.legend.note = std::to_string(big - kClusterSwatches);
        s.legend.note.insert(0, 1, '+');
        s.legend.note += " more";
    }
    if (isolated > 0) s.legend.swatches.emplace_back(cluster_colour(0, 1), std::to_string(isolated) + " isolated");
    return s;
}

}  // namespace

ColourScale colour_scale(const Packing& full, const RenderOptions& options) {
    ColourScale s;
    s.coloring = options.coloring;
    if (s.coloring == Coloring::Radius) {
        const bool given = options.radius_lo > 0.0 && options.radius_hi >= options.radius_lo;
        s.lo = given ? options.radius_lo : full.min_radius();
        s.hi = given ? options.radius_hi : full.max_radius();
    } else if (s.coloring == Coloring::Order) {
        s.lo = 1.0;
        s.hi = static_cast<double>(std::max<std::size_t>(1, full.size()));
    }
    return s;
}

DiscStyle style_discs(const Packing& shown, const ContactGraph& graph, const ColourScale& scale) {
    const std::size_t n = shown.size();
    DiscStyle s;
    auto t_of = [&](double v) { return scale.hi > scale.lo ? (v - scale.lo) / (scale.hi - scale.lo) : 0.5; };
    switch (scale.coloring) {
        case Coloring::None: s.colours.assign(n, kPlainDisc); break;
        case Coloring::Radius:
            s.colours.resize(n);
            for (std::size_t i = 0; i < n; ++i) s.colours[i] = colour_map(t_of(shown.r[i]));
            s.legend.title = "radius";
            if (scale.hi > scale.lo) {
                s.legend.kind = Legend::Kind::Bar;
                s.legend.lo = scale.lo;
                s.legend.hi = scale.hi;
            } else {
                s.legend.kind = Legend::Kind::Swatches;
                s.legend.swatches.emplace_back(colour_map(0.5), "R = " + format_number(scale.lo));
            }
            break;
        case Coloring::Order:
            s.colours.resize(n);
            for (std::size_t i = 0; i < n; ++i) s.colours[i] = colour_map(t_of(static_cast<double>(i + 1)));
            s.legend.kind = Legend::Kind::Bar;
            s.legend.title = "placement order";
            s.legend.lo = scale.lo;
            s.legend.hi = scale.hi;
            s.legend.integer_ticks = true;
            break;
        case Coloring::Coordination: {
            const std::vector<std::uint32_t> f = graph.coordination();
            s.colours.resize(n);
            std::map<std::uint32_t, std::size_t> seen;
            for (std::size_t i = 0; i < n; ++i) {
                s.colours[i] = coordination_colour(f[i]);
                ++seen[f[i]];
            }
            s.legend.kind = Legend::Kind::Swatches;
            s.legend.title = "contacts per disc";
            for (const auto& [value, count] : seen)
                s.legend.swatches.emplace_back(coordination_colour(value), std::to_string(value));
            break;
        }
        case Coloring::Cluster: s = clusters(graph); break;
        case Coloring::Psi6: {
            // |psi6| of discs on [0, 1]; q6 of spheres on [0, 0.6].
            BondOrder order(6);
            order.compute(shown, graph);
            const bool spheres = shown.dimension() == 3;
            const double top = spheres ? kQ6Top : 1.0;
            s.colours.resize(n);
            for (std::size_t i = 0; i < n; ++i) s.colours[i] = colour_map(order.values()[i] / top);
            s.legend.kind = Legend::Kind::Bar;
            s.legend.title = spheres ? "local bond order q6 (fcc 0.575)" : "bond order |psi6|";
            s.legend.lo = 0.0;
            s.legend.hi = top;
            break;
        }
    }
    return s;
}

}  // namespace pourpack::render::detail
