#include "pourpack/packing.hpp"

#include <algorithm>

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
    double sum = 0.0;
    for (double ri : r) sum += fraction_term(ri, box.dimension);
    return packing_fraction_of(box, sum, box.has_lid() ? 0.0 : top());
}

}  // namespace pourpack
