#include "pourpack/packing.hpp"

#include <algorithm>
#include <numbers>

#include "memory/huge_pages.hpp"

namespace pourpack {

void Packing::reserve(std::size_t n) {
    for (std::vector<double>* v : {&x, &y, &z, &r}) {
        if (v == &z && box.dimension != 3) continue;
        const bool fresh = v->capacity() < n;
        v->reserve(n);
        if (fresh) detail::advise_huge_pages(v->data(), n * sizeof(double));
    }
}

double Packing::max_radius() const noexcept {
    return r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
}

double Packing::min_radius() const noexcept {
    return r.empty() ? 0.0 : *std::min_element(r.begin(), r.end());
}

double Packing::top() const noexcept {
    const std::vector<double>& h = height();
    double t = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) t = std::max(t, h[i] + r[i]);
    return t;
}

double Packing::packing_fraction() const noexcept {
    const double h = box.has_lid() ? box.height : top();
    if (h <= 0.0 || box.width <= 0.0) return 0.0;
    if (box.dimension == 3) {
        double volume = 0.0;
        for (double ri : r) volume += ri * ri * ri;
        if (box.depth <= 0.0) return 0.0;
        return 4.0 / 3.0 * std::numbers::pi * volume / (box.width * box.depth * h);
    }
    double area = 0.0;
    for (double ri : r) area += ri * ri;
    return std::numbers::pi * area / (box.width * h);
}

}  // namespace pourpack
