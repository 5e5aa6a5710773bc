#include "contacts/contact_finder.hpp"

#include <algorithm>
#include <stdexcept>

#include "deposition/growing_grid.hpp"
#include "deposition/sphere_grid.hpp"
#include "memory/huge_pages.hpp"

namespace pourpack::detail {

// Columns of side >= the contact reach; one grid or the other by dimension.
struct ContactFinder::Grids {
    std::unique_ptr<GrowingGrid> discs;
    std::unique_ptr<SphereGrid> spheres;
};

ContactFinder::ContactFinder(const Container& box, double eps, double neck, double rmax, std::uint64_t expected,
                             bool reserve)
    : box_(box),
      eps_(eps),
      neck_(neck),
      reach_(2.0 * contact_radius(rmax, neck) + eps),
      grids_(std::make_unique<Grids>()) {
    if (box_.dimension == 3 && !(box_.depth > 0.0)) box_.depth = box_.width;  // SPEC section 6
    const double columns = expected ? 4.0 * static_cast<double>(expected) + 64.0 : 1e15;
    if (box_.dimension == 3)
        grids_->spheres = std::make_unique<SphereGrid>(box_.width, box_.depth, reach_, columns);
    else
        grids_->discs = std::make_unique<GrowingGrid>(box_.width, reach_, columns);
    if (expected) {
        // A streaming run: room for twice the default window.
        const auto n = static_cast<std::size_t>(reserve ? expected : std::min<std::uint64_t>(expected, 1 << 21));
        x_.reserve(n), y_.reserve(n), r_.reserve(n), degree_.reserve(n);
        if (box_.dimension == 3) z_.reserve(n);
        edges_.reserve(n * (box_.dimension == 3 ? 4 : 3));
        for (const Doubles* v : {&x_, &y_, &z_, &r_}) prefault_async(v->origin(), v->capacity() * sizeof(double));
    }
}

ContactFinder::~ContactFinder() = default;

void ContactFinder::add(std::size_t count, const double* x, const double* y, const double* z, const double* r) {
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = x_.size();
        x_.push_back(x[k]);
        y_.push_back(y[k]);
        if (box_.dimension == 3) z_.push_back(z[k]);
        r_.push_back(r[k]);
        degree_.push_back(0);
        add_one(i);
    }
}

void ContactFinder::add_one(std::size_t i) {
    const int dim = box_.dimension;
    const double* const xs = x_.origin();
    const double* const ys = y_.origin();
    const double* const zs = z_.origin();
    const double* const rs = r_.origin();
    const double c[3] = {xs[i], ys[i], dim == 3 ? zs[i] : 0.0};
    const double rho = contact_radius(rs[i], neck_);
    // NeighbourGrid::difference2's arithmetic, axis by axis, in its order
    // (the minimum image on a wrapping axis: Container::min_image).
    auto difference2 = [&](int axis, double a, double b) {
        const double d = box_.min_image(axis, a - b);
        return d * d;
    };
    found_.clear();
    auto test = [&](std::int32_t id) {
        const auto j = static_cast<std::size_t>(id);
        double d2 = difference2(0, c[0], xs[j]) + difference2(1, c[1], ys[j]);
        if (dim == 3) d2 += difference2(2, c[2], zs[j]);
        const double reach = rho + contact_radius(rs[j], neck_) + eps_;
        if (d2 <= reach * reach) found_.push_back(static_cast<std::uint32_t>(j));
    };
    // The candidates: every column and row within the reach (a wrapping
    // axis scanned unwrapped, widened for the rounding of u / cell, so that
    // a narrow box may show a particle twice), before i is inserted.
    const double h = box_.periodic ? reach_ * (1.0 + 1e-12) + 1e-14 * std::max(box_.width, box_.depth) : reach_;
    if (dim == 3) {
        SphereGrid& g = *grids_->spheres;
        const std::int64_t r0 = g.row_of(c[2] - reach_), r1 = g.row_of(c[2] + reach_);
        if (r0 >= 0) {
            if (box_.periodic) {
                const std::int64_t x0 = g.unwrapped_x(c[0] - h), x1 = g.unwrapped_x(c[0] + h);
                const std::int64_t y0 = g.unwrapped_y(c[1] - h), y1 = g.unwrapped_y(c[1] + h);
                for (std::int64_t row = r0; row <= r1; ++row)
                    g.for_each_wrapped(x0, x1, y0, y1, row, box_.width, box_.depth,
                                       [&](std::int32_t id, double, double) { test(id); });
            } else {
                const std::int64_t x0 = g.column_x(c[0] - h), x1 = g.column_x(c[0] + h);
                const std::int64_t y0 = g.column_y(c[1] - h), y1 = g.column_y(c[1] + h);
                for (std::int64_t row = r0; row <= r1; ++row) g.for_each(x0, x1, y0, y1, row, test);
            }
        }
        g.insert(static_cast<std::int32_t>(i), c[0], c[1], c[2]);
    } else {
        GrowingGrid& g = *grids_->discs;
        const std::int64_t r0 = g.row_of(c[1] - reach_), r1 = g.row_of(c[1] + reach_);
        if (r0 >= 0) {
            if (box_.periodic) {
                const std::int64_t c0 = g.unwrapped_column(c[0] - h), c1 = g.unwrapped_column(c[0] + h);
                for (std::int64_t row = r0; row <= r1; ++row)
                    g.for_each_wrapped(c0, c1, row, box_.width, [&](std::int32_t id, double) { test(id); });
            } else {
                g.for_each(g.column_of(c[0] - h), g.column_of(c[0] + h), r0, r1, test);
            }
        }
        g.insert(static_cast<std::int32_t>(i), c[0], c[1]);
    }
    std::sort(found_.begin(), found_.end());
    found_.erase(std::unique(found_.begin(), found_.end()), found_.end());
    std::uint32_t* const degree = degree_.origin();
    for (const std::uint32_t j : found_) {
        edges_.push_back({static_cast<std::uint32_t>(i), j});
        ++degree[j];
    }
    degree[i] += static_cast<std::uint32_t>(found_.size());
    // Container::gap is infinite for a wrapping side and an open top.
    for (const Wall w : box_.walls()) {
        if (box_.gap(w, c, rs[i]) <= eps_) walls_[static_cast<std::size_t>(w)].push_back(static_cast<std::uint32_t>(i));
    }
}

void ContactFinder::drop_edges() noexcept {
    dropped_edges_ += edges_.size();
    edges_.clear();
}

std::vector<Edge> ContactFinder::wall_edges() const {
    const std::size_t n = size();
    std::vector<Edge> out;
    for (const Wall w : box_.walls()) {
        const auto node = static_cast<std::uint32_t>(n + static_cast<std::size_t>(box_.offset(w)));
        for (const std::uint32_t i : walls_[static_cast<std::size_t>(w)]) out.push_back({node, i});
    }
    return out;
}

WallCounts ContactFinder::wall_counts() const noexcept {
    WallCounts counts{};
    for (const Wall w : box_.walls()) counts[static_cast<std::size_t>(w)] = walls_[static_cast<std::size_t>(w)].size();
    return counts;
}

void ContactFinder::evict_before(std::size_t k, double floor) {
    for (Doubles* v : {&x_, &y_, &z_, &r_}) v->drop_before(k);
    degree_.drop_before(k);
    if (grids_->spheres) grids_->spheres->evict_before(static_cast<std::int32_t>(k), floor);
    else grids_->discs->evict_before(static_cast<std::int32_t>(k), floor);
}

ContactGraph ContactFinder::finish() {
    if (dropped_edges_ || kept_from()) throw std::logic_error("ContactFinder::finish after streaming");
    const std::size_t n = size();
    std::vector<Edge> all = std::move(edges_);
    const std::vector<Edge> walls = wall_edges();
    all.insert(all.end(), walls.begin(), walls.end());
    for (std::vector<std::uint32_t>& w : walls_) w.clear();
    edges_.clear();
    return ContactGraph(n, std::move(all), box_.dimension);
}

void ContactFinder::take_particles(Packing& out) {
    out.x = x_.take();
    out.y = y_.take();
    out.z = z_.take();
    out.r = r_.take();
}

}  // namespace pourpack::detail
