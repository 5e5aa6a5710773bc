#include "pourpack/tapping.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>

#include "deposition/exact_engine.hpp"
#include "deposition/sphere_engine.hpp"
#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"
#include "pourpack/random.hpp"
#include "io/number_text.hpp"

namespace pourpack {

namespace {

// Values in messages are shown as the user typed them (io/number_text.hpp).
using detail::shortest_text;

double parse_amplitude(std::string_view text, const std::string& whole) {
    double v = 0.0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v) || v < 0.0)
        throw InputError("amplitude must be a number >= 0 (in Rmax), or A0:A1, or a list A1,A2,...; got '" + whole +
                         "'");
    return v;
}

// Where particle i of the packing starts a tap of amplitude a (in Rmax), and
// the stream its re-settling draws from afterwards.
struct Start {
    double c[3];
    SplitMix64 coins;
};

Start start_of(const Packing& p, std::size_t i, double a, double rmax, std::uint64_t tap_seed) {
    const int dim = p.dimension();
    SplitMix64 g(derive_seed(tap_seed, i));
    const double u = 2.0 * g.uniform() - 1.0;
    const double v = 2.0 * g.uniform() - 1.0;
    const double w = dim == 3 ? 2.0 * g.uniform() - 1.0 : 0.0;
    Start s{{p.x[i], p.y[i], dim == 3 ? p.z[i] : 0.0}, g};
    const double amp = a * rmax;
    const double shift[2] = {amp * v, amp * w};
    for (int axis = 0; axis + 1 < dim; ++axis) {
        // A = 0 leaves the start where the particle is, bit for bit (even
        // one touching a wall to within the tolerance).
        if (shift[axis] == 0.0) continue;
        const double extent = p.box.extent(axis);
        double x = s.c[axis] + shift[axis];
        if (p.box.periodic) x -= extent * std::floor(x / extent);
        else x = std::clamp(x, p.r[i], extent - p.r[i]);
        s.c[axis] = x;
    }
    if (p.box.cylinder && (shift[0] != 0.0 || shift[1] != 0.0)) {
        // Back inside the cylinder radially (its bounding box clamped above).
        const double rc = p.box.cyl_radius, lim = rc - p.r[i];
        const double dx = s.c[0] - rc, dy = s.c[1] - rc, d = std::hypot(dx, dy);
        if (d > lim) s.c[0] = rc + dx * (lim / d), s.c[1] = rc + dy * (lim / d);
    }
    s.c[dim - 1] += amp * (1.0 + u);
    return s;
}

// One tap with engine E (ExactEngine: discs; SphereEngine: spheres).
template <class E>
void tap_once(const Packing& from, Packing& to, double a, const TapOptions& o, std::uint64_t tap, TapRecord& rec) {
    const std::size_t n = from.size();
    const int dim = from.dimension();
    const double rmax = n ? *std::max_element(from.r.begin(), from.r.end()) : 1.0;
    const std::uint64_t tap_seed = derive_seed(o.seed, tap);
    std::vector<Start> starts;
    starts.reserve(n);
    for (std::size_t i = 0; i < n; ++i) starts.push_back(start_of(from, i, a, rmax, tap_seed));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (o.order == TapOrder::Height)
        std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
            return starts[i].c[dim - 1] < starts[j].c[dim - 1];
        });

    Container box = from.box;
    box.height = std::numeric_limits<double>::infinity();  // the lid is lifted
    DepositionOptions eo;
    eo.box = box;
    eo.neck = o.neck;
    eo.rolling_angle = o.rolling_angle;
    eo.count = n;
    E engine(box, rmax, eo);
    engine.reserve(n);
    to = Packing{};
    to.box = box;  // open top
    to.reserve(n);
    double moved = 0.0;
    std::uint64_t moved_count = 0;
    for (const std::size_t i : order) {
        Start& s = starts[i];
        double c[3];
        bool locked = false, raised = false;
        if constexpr (std::is_same_v<E, detail::SphereEngine>) {
            const detail::SpherePlacement q = engine.settle(from.r[i], s.c[0], s.c[1], s.c[2], s.coins);
            c[0] = q.x, c[1] = q.y, c[2] = q.z;
            locked = q.locked, raised = q.raised;
            engine.insert(q.x, q.y, q.z, from.r[i]);
            to.push_back(q.x, q.y, q.z, from.r[i]);
        } else {
            const detail::Placement q = engine.settle(from.r[i], s.c[0], s.c[1], s.coins);
            c[0] = q.x, c[1] = q.y, c[2] = 0.0;
            locked = q.locked, raised = q.raised;
            engine.insert(q.x, q.y, from.r[i]);
            to.push_back(q.x, q.y, from.r[i]);
        }
        rec.raised += raised;
        rec.locked += locked;
        double d2 = 0.0;
        for (int axis = 0; axis < dim; ++axis) {
            double d = c[axis] - from.coord(axis)[i];
            if (from.box.periodic && axis + 1 < dim) d = from.box.min_image(axis, d);
            d2 += d * d;
        }
        const double d = std::sqrt(d2);
        moved += d;
        moved_count += d > 1e-9 * rmax;
    }
    rec.moved_mean = n ? moved / static_cast<double>(n) / rmax : 0.0;
    rec.moved_fraction = n ? static_cast<double>(moved_count) / static_cast<double>(n) : 0.0;
}

// The statistics of a packing into its record; returns the contact graph
// they were computed on.
ContactGraph measure(const Packing& p, const TapOptions& o, TapRecord& rec) {
    ContactGraph graph = ContactGraph::build(p, o.eps, o.neck);
    AnalysisOptions ao;
    ao.zone = o.zone;
    ao.profiles = false;
    ao.bond_order = true;
    PackingAnalysis analysis(ao);
    analysis.compute(p, graph);
    const AnalysisResult& res = analysis.result();
    rec.packing_fraction_interior = res.packing_fraction_interior;
    rec.coordination_mean = res.coordination.mean;
    rec.bond_order = res.bond_order_mean;
    double top = 0.0;
    const auto& h = p.height();
    for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, h[i] + p.r[i]);
    rec.height = top;
    return graph;
}

}  // namespace

void check_tap_options(const TapOptions& o) {
    if (o.amplitudes.empty()) throw InputError("taps must be at least 1, got 0");
    for (const double a : o.amplitudes)
        if (!std::isfinite(a) || a < 0.0) throw InputError("amplitude must be a number >= 0 (in Rmax), got " + shortest_text(a));
    if (!std::isfinite(o.eps) || o.eps < 0.0) throw InputError("eps must be >= 0, got " + shortest_text(o.eps));
    if (!std::isfinite(o.zone) || o.zone < 0.0) throw InputError("zone must be >= 0, got " + shortest_text(o.zone));
    if (!(o.rolling_angle >= 0.0 && o.rolling_angle < 90.0))
        throw InputError("rolling angle must be >= 0 and below 90 degrees, got " + shortest_text(o.rolling_angle));
}

std::vector<double> amplitude_schedule(const std::string& text, std::uint64_t taps) {
    std::vector<double> out;
    const std::string_view t = text;
    if (t.find(',') != std::string_view::npos) {
        std::size_t at = 0;
        while (at <= t.size()) {
            const std::size_t comma = std::min(t.find(',', at), t.size());
            out.push_back(parse_amplitude(t.substr(at, comma - at), text));
            at = comma + 1;
        }
        if (taps != 0 && out.size() != taps)
            throw InputError("amplitude list '" + text + "' has " + std::to_string(out.size()) +
                             " values for --taps " + std::to_string(taps));
        return out;
    }
    if (taps == 0) throw InputError("taps must be at least 1, got 0");
    if (taps > 100000000) throw InputError("taps must be at most 10^8, got " + std::to_string(taps));
    const std::size_t colon = t.find(':');
    if (colon == std::string_view::npos) return std::vector<double>(taps, parse_amplitude(t, text));
    const double a0 = parse_amplitude(t.substr(0, colon), text), a1 = parse_amplitude(t.substr(colon + 1), text);
    out.resize(taps);
    for (std::uint64_t k = 0; k < taps; ++k)
        out[k] = taps == 1 ? a0 : a0 + (a1 - a0) * static_cast<double>(k) / static_cast<double>(taps - 1);
    return out;
}

Tapping::Tapping(TapOptions options) : options_(std::move(options)) { check_tap_options(options_); }

void Tapping::compute(const Packing& start) {
    if (start.dimension() == 3 && start.z.size() != start.size())
        throw InputError("a sphere packing needs z for every particle");
    records_.clear();
    TapRecord first;
    graph_ = measure(start, options_, first);
    records_.push_back(first);
    packing_ = start;
    Packing next;
    for (std::size_t t = 0; t < options_.amplitudes.size(); ++t) {
        TapRecord rec;
        rec.tap = t + 1;
        rec.amplitude = options_.amplitudes[t];
        if (start.dimension() == 3)
            tap_once<detail::SphereEngine>(packing_, next, rec.amplitude, options_, rec.tap, rec);
        else
            tap_once<detail::ExactEngine>(packing_, next, rec.amplitude, options_, rec.tap, rec);
        std::swap(packing_, next);
        graph_ = measure(packing_, options_, rec);
        records_.push_back(rec);
        if (options_.after_tap) options_.after_tap(rec.tap, packing_, graph_);
    }
}

}  // namespace pourpack
