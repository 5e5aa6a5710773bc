// Shaping the network before percolating it: subgraphs of one class of discs
// (conduction), and the top zone of a poured packing as lid contacts.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "percolation/sweep_network.hpp"
#include "percolation/union_find.hpp"
#include "pourpack/container.hpp"
#include "pourpack/error.hpp"
#include "pourpack/percolation/conduction.hpp"
#include "pourpack/percolation/network.hpp"

namespace pourpack {

using namespace percolation_detail;

namespace {

[[noreturn]] void bad_condition(std::string_view text, const std::string& why) {
    // Control characters escaped, so that the message stays on one line.
    std::string shown;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c != 0x7f) {
            shown.push_back(ch);
        } else {
            static constexpr char hex[] = "0123456789abcdef";
            shown += "\\x";
            shown.push_back(hex[c >> 4]);
            shown.push_back(hex[c & 0xF]);
        }
    }
    throw InputError("--conducting: '" + shown + "' " + why);
}

const char* const kForms = "is not a radius condition (r<R, r<=R, r>R, r>=R or A<=r<=B)";

/// A comparison at the start of s: "<", "<=", ">" or ">="; its length (0 if
/// none).
std::size_t comparison(std::string_view s, char& op, bool& inclusive) {
    if (s.empty() || (s[0] != '<' && s[0] != '>')) return 0;
    op = s[0];
    inclusive = s.size() > 1 && s[1] == '=';
    return inclusive ? 2 : 1;
}

double bound(std::string_view original, std::string_view s) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) bad_condition(original, kForms);
    if (!std::isfinite(v)) bad_condition(original, "has a bound that is not a finite number");
    return v;
}

}  // namespace

RadiusCondition RadiusCondition::parse(std::string_view text) {
    std::string s;
    for (char c : text)
        if (c != ' ' && c != '\t') s.push_back(c);
    RadiusCondition cond;
    cond.text_ = std::string(text);
    const std::size_t at = s.find('r');
    if (at == std::string::npos || s.find('r', at + 1) != std::string::npos) bad_condition(text, kForms);
    const std::string_view left = std::string_view(s).substr(0, at);
    const std::string_view right = std::string_view(s).substr(at + 1);
    char op = 0;
    bool inclusive = false;
    const std::size_t len = comparison(right, op, inclusive);
    if (len == 0) bad_condition(text, kForms);
    const double b = bound(text, right.substr(len));
    if (left.empty()) {
        // r<B, r<=B, r>A, r>=A
        if (op == '<') {
            cond.upper = b;
            cond.upper_inclusive = inclusive;
        } else {
            cond.lower = b;
            cond.lower_inclusive = inclusive;
        }
        return cond;
    }
    // A<r<B and the <= variants.
    if (op != '<') bad_condition(text, kForms);
    cond.upper = b;
    cond.upper_inclusive = inclusive;
    std::string_view l = left;
    bool l_inclusive = false;
    if (l.size() >= 2 && l.substr(l.size() - 2) == "<=") {
        l_inclusive = true;
        l.remove_suffix(2);
    } else if (!l.empty() && l.back() == '<') {
        l.remove_suffix(1);
    } else {
        bad_condition(text, kForms);
    }
    cond.lower = bound(text, l);
    cond.lower_inclusive = l_inclusive;
    if (cond.lower > cond.upper || (cond.lower == cond.upper && !(cond.lower_inclusive && cond.upper_inclusive)))
        bad_condition(text, "is an empty range");
    return cond;
}

bool RadiusCondition::operator()(double r) const noexcept {
    const bool above = lower_inclusive ? r >= lower : r > lower;
    const bool below = upper_inclusive ? r <= upper : r < upper;
    return above && below;
}

ContactGraph induced_subgraph(const ContactGraph& graph, const std::vector<bool>& keep,
                              std::vector<std::uint32_t>* ids) {
    const std::size_t n = graph.discs();
    if (keep.size() != n)
        throw InputError("subgraph: a mask of " + std::to_string(keep.size()) + " discs for a graph of " +
                         std::to_string(n));
    constexpr std::uint32_t none = 0xFFFFFFFFu;
    std::vector<std::uint32_t> new_id(n, none);
    std::uint32_t m = 0;
    if (ids) ids->clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (!keep[i]) continue;
        if (ids) ids->push_back(static_cast<std::uint32_t>(i));
        new_id[i] = m++;
    }
    auto map = [&](std::uint32_t node) -> std::uint32_t {
        if (node >= n) return static_cast<std::uint32_t>(m + (node - n));  // a wall
        return new_id[node];
    };
    std::vector<Edge> edges;
    for (const Edge& e : graph.edges()) {
        const std::uint32_t r = map(e.row), c = map(e.col);
        if (r == none || c == none) continue;
        edges.push_back({std::max(r, c), std::min(r, c)});
    }
    return ContactGraph(m, std::move(edges), graph.dimension());
}

NetworkGeometry NetworkGeometry::of(const Packing& packing) noexcept {
    NetworkGeometry g;
    g.dimension = packing.dimension();
    g.x = packing.x;
    g.y = packing.y;
    if (g.dimension == 3) g.z = packing.z;
    for (int axis = 0; axis < 2; ++axis)
        if (packing.box.wraps(axis)) g.period[static_cast<std::size_t>(axis)] = packing.box.extent(axis);
    return g;
}

NetworkGeometry NetworkGeometry::plane(std::span<const double> x, std::span<const double> y) noexcept {
    NetworkGeometry g;
    g.x = x;
    g.y = y;
    return g;
}

Packing induced_packing(const Packing& packing, const std::vector<bool>& keep) {
    const std::size_t n = packing.size();
    if (keep.size() != n)
        throw InputError("subgraph: a mask of " + std::to_string(keep.size()) + " particles for a packing of " +
                         std::to_string(n));
    Packing out;
    out.box = packing.box;
    const bool three = packing.dimension() == 3;
    for (std::size_t i = 0; i < n; ++i) {
        if (!keep[i]) continue;
        if (three)
            out.push_back(packing.x[i], packing.y[i], packing.z[i], packing.r[i]);
        else
            out.push_back(packing.x[i], packing.y[i], packing.r[i]);
    }
    return out;
}

Conduction conduction(const ContactGraph& graph, const std::vector<bool>& conducting,
                      const NetworkGeometry& geometry) {
    std::vector<std::uint32_t> ids;
    const ContactGraph sub = induced_subgraph(graph, conducting, &ids);
    // The conducting discs' positions, when the wrapping is to be found.
    std::array<std::vector<double>, 3> kept;
    NetworkGeometry geo;
    geo.dimension = graph.dimension();
    if (geometry.has_positions()) {
        if (geometry.dimension != graph.dimension())
            throw InputError("conduction: " + std::to_string(geometry.dimension) + "D positions for a " +
                             std::to_string(graph.dimension()) + "D contact network");
        for (int axis = 0; axis < geometry.dimension; ++axis) {
            const std::span<const double> c = geometry.coord(axis);
            if (c.size() != graph.discs())
                throw InputError("conduction: " + std::to_string(c.size()) + " positions for a graph of " +
                                 std::to_string(graph.discs()) + " discs");
            for (std::uint32_t i : ids) kept[static_cast<std::size_t>(axis)].push_back(c[i]);
        }
        geo.x = kept[0];
        geo.y = kept[1];
        geo.z = kept[2];
        geo.period = geometry.period;
    }
    Conduction c;
    c.discs = graph.discs();
    c.conducting = sub.discs();
    c.fraction = c.discs > 0 ? static_cast<double>(c.conducting) / static_cast<double>(c.discs) : 0.0;
    const std::size_t m = sub.discs();
    const SweepNetwork net = make_sweep_network(sub, geo);
    UnionFind uf(m, net.wrapping);
    for (std::uint32_t i = 0; i < m; ++i) uf.make(i, net.walls[i]);
    for (std::size_t k = 0; k < net.bonds.size(); ++k) {
        const auto& b = net.bonds[k];
        if (b[1] >= m) continue;  // wall bits are in make()
        if (net.wrapping) {
            Shift sa, sb;
            const std::uint32_t ra = uf.find(b[0], sa), rb = uf.find(b[1], sb);
            uf.join(ra, sa, rb, sb, net.bond_shift[k]);
        } else {
            const std::uint32_t ra = uf.find(b[0]), rb = uf.find(b[1]);
            if (ra != rb) uf.unite_roots(ra, rb);
        }
    }
    std::array<std::uint8_t, kSpanDirections> bits{};
    std::array<bool, kSpanDirections> exists{};
    for (std::size_t d = 0; d < kSpanDirections; ++d) {
        const auto dir = static_cast<SpanDirection>(d);
        exists[d] = direction_exists(dir, graph.dimension());
        bits[d] = span_bits(dir, geo);
    }
    for (std::uint32_t i = 0; i < m; ++i) {
        if (uf.find(i) != i) continue;
        ++c.clusters;
        c.largest_cluster = std::max<std::size_t>(c.largest_cluster, uf.size(i));
        for (std::size_t d = 0; d < kSpanDirections; ++d) {
            if (!exists[d] || (uf.walls(i) & bits[d]) != bits[d]) continue;
            c.spans[d] = true;
            c.spanning_cluster[d] = std::max<std::size_t>(c.spanning_cluster[d], uf.size(i));
        }
    }
    return c;
}

std::vector<bool> top_zone(const Packing& packing, double zone, double rmax) {
    const std::size_t n = packing.size();
    std::vector<bool> mark(n, false);
    if (!std::isfinite(zone) || zone < 0.0)
        throw InputError("--top-zone: " + std::to_string(zone) + " is not a number >= 0");
    if (zone == 0.0 || n == 0) return mark;
    if (!(rmax > 0.0) || !std::isfinite(rmax))
        throw InputError("--top-zone: Rmax " + std::to_string(rmax) + " is not a positive number");
    const double level = packing.top() - zone * rmax;
    const std::vector<double>& h = packing.height();
    for (std::size_t i = 0; i < n; ++i) mark[i] = h[i] + packing.r[i] >= level;
    return mark;
}

ContactGraph with_lid_contacts(const ContactGraph& graph, const std::vector<bool>& touches_lid) {
    const std::size_t n = graph.discs();
    if (touches_lid.size() != n)
        throw InputError("lid contacts: a mask of " + std::to_string(touches_lid.size()) + " discs for a graph of " +
                         std::to_string(n));
    const std::uint32_t lid = graph.wall_node(Wall::Lid);
    std::vector<bool> has(n, false);
    for (const Edge& e : graph.edges())
        if (e.row == lid && e.col < n) has[e.col] = true;
    std::vector<Edge> edges = graph.edges();
    for (std::size_t i = 0; i < n; ++i)
        if (touches_lid[i] && !has[i]) edges.push_back({lid, static_cast<std::uint32_t>(i)});
    return ContactGraph(n, std::move(edges), graph.dimension());
}

}  // namespace pourpack
