#include "sphere_style.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "pourpack/error.hpp"
#include "scene.hpp"

namespace pourpack::render::detail {

namespace {

// The coordination palette is centred on 4, the isostatic number of discs;
// spheres have 6, so the 3D picture reads f as f - 2 (0 stays grey, 1 and 2
// share the colour of 3).
Colour sphere_coordination_colour(std::uint32_t f) noexcept {
    if (f == 0) return coordination_colour(0);
    return coordination_colour(std::max<std::uint32_t>(1, f - std::min<std::uint32_t>(f, 2)));
}

DiscStyle by_height(const Packing& p) {
    DiscStyle s;
    const std::vector<double>& z = p.z;
    double lo = 0.0, hi = 0.0;
    if (!z.empty()) {
        const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
        lo = *mn;
        hi = *mx;
    }
    s.colours.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) s.colours[i] = colour_map(hi > lo ? (z[i] - lo) / (hi - lo) : 0.5);
    s.legend.title = "height z";
    if (hi > lo) {
        s.legend.kind = Legend::Kind::Bar;
        s.legend.lo = lo;
        s.legend.hi = hi;
    } else {
        char buf[48];
        std::snprintf(buf, sizeof buf, "z = %g", lo);
        s.legend.kind = Legend::Kind::Swatches;
        s.legend.swatches.emplace_back(colour_map(0.5), buf);
    }
    return s;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
}

}  // namespace

DiscStyle style_spheres(const Packing& p, const ContactGraph* graph, const RenderOptions& o, bool height) {
    if (height) return by_height(p);
    const bool needed =
        o.coloring == Coloring::Coordination || o.coloring == Coloring::Cluster || o.coloring == Coloring::Psi6;
    if (needed && graph == nullptr)
        throw InputError(std::string("render: --color ") + coloring_name(o.coloring) + " needs the contacts");
    const ContactGraph none;
    const ContactGraph& g = graph != nullptr ? *graph : none;
    RenderOptions checked = o;
    checked.contacts = false;  // never drawn in 3D
    if (needed) check_graph(p, g, checked);
    DiscStyle s = style_discs(p, g, colour_scale(p, checked));
    if (o.coloring == Coloring::Coordination) {
        const std::vector<std::uint32_t> f = g.coordination();
        for (std::size_t i = 0; i < p.size(); ++i) s.colours[i] = sphere_coordination_colour(f[i]);
        std::map<std::uint32_t, std::size_t> seen;
        for (std::uint32_t v : f) ++seen[v];
        s.legend.title = "contacts per sphere";
        // One swatch per colour: the counts sharing one are a range "1-3".
        s.legend.swatches.clear();
        for (auto it = seen.begin(); it != seen.end();) {
            const Colour colour = sphere_coordination_colour(it->first);
            const std::uint32_t first = it->first;
            std::uint32_t last = first;
            for (++it; it != seen.end() && sphere_coordination_colour(it->first) == colour; ++it) last = it->first;
            std::string label = std::to_string(first);
            if (last != first) {  // appended, not "-" + ...: g++ 12 warns wrongly (PR 105329)
                label += '-';
                label += std::to_string(last);
            }
            s.legend.swatches.emplace_back(colour, label);
        }
    }
    for (auto& swatch : s.legend.swatches) replace_all(swatch.second, " discs", " spheres");
    return s;
}

}  // namespace pourpack::render::detail
