// Bond-orientational order (bond_order.hpp): psi_l of discs, Steinhardt q_l
// of spheres, over the particle-particle contacts of the graph.
#include "pourpack/bond_order.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>

#include "pourpack/error.hpp"

namespace pourpack {

BondOrder::BondOrder(int l) : l_(l) {
    if (l < 1 || l > 32) throw InputError("bond order: l = " + std::to_string(l) + " is not in 1..32");
}

void BondOrder::compute(const Packing& packing, const ContactGraph& graph) {
    const std::size_t n = packing.size();
    if (graph.discs() != n)
        throw InputError("bond order: the graph has " + std::to_string(graph.discs()) + " particles, the packing " +
                         std::to_string(n));
    const int dim = packing.dimension();
    const Container& box = packing.box;
    const auto bond = [&](std::size_t i, std::size_t j, double* d) {
        double a[3], b[3];
        packing.centre(i, a);
        packing.centre(j, b);
        for (int k = 0; k < dim; ++k) d[k] = box.min_image(k, b[k] - a[k]);
    };
    neighbours_.assign(n, 0);
    values_.assign(n, 0.0);
    if (dim == 2) {
        std::vector<std::complex<double>> sum(n);
        for (const Edge& e : graph.edges()) {
            if (e.row >= n) continue;  // a wall
            double d[3];
            bond(e.col, e.row, d);
            const double theta = std::atan2(d[1], d[0]);
            const std::complex<double> z = std::polar(1.0, l_ * theta);
            sum[e.col] += z;
            // From row to col the bond turns by pi: exp(i l (theta + pi)).
            sum[e.row] += (l_ % 2 == 0) ? z : -z;
            ++neighbours_[e.col], ++neighbours_[e.row];
        }
        for (std::size_t i = 0; i < n; ++i)
            if (neighbours_[i] > 0) values_[i] = std::abs(sum[i]) / neighbours_[i];
        return;
    }
    // 3D: q_lm for m = 0..l (q_{l,-m} = (-1)^m conj(q_lm), the same modulus).
    const std::size_t m_count = static_cast<std::size_t>(l_) + 1;
    std::vector<std::complex<double>> q(n * m_count);
    const unsigned l = static_cast<unsigned>(l_);
    for (const Edge& e : graph.edges()) {
        if (e.row >= n) continue;
        double d[3];
        bond(e.col, e.row, d);
        const double rho = std::hypot(d[0], d[1], d[2]);
        if (!(rho > 0.0)) continue;
        const double theta = std::acos(std::clamp(d[2] / rho, -1.0, 1.0)), phi = std::atan2(d[1], d[0]);
        ++neighbours_[e.col], ++neighbours_[e.row];
        for (unsigned m = 0; m <= l; ++m) {
            // Y_lm(theta, phi) = sph_legendre(l, m, theta) exp(i m phi); the
            // opposite bond (pi - theta, phi + pi) has (-1)^l times it.
            const std::complex<double> y = std::sph_legendre(l, m, theta) * std::polar(1.0, m * phi);
            q[e.col * m_count + m] += y;
            q[e.row * m_count + m] += (l % 2 == 0) ? y : -y;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (neighbours_[i] == 0) continue;
        double s = 0.0;
        for (std::size_t m = 0; m < m_count; ++m) s += (m == 0 ? 1.0 : 2.0) * std::norm(q[i * m_count + m]);
        values_[i] = std::sqrt(4.0 * std::numbers::pi / (2.0 * l_ + 1.0) * s) / neighbours_[i];
    }
}

double BondOrder::mean() const noexcept {
    if (values_.empty()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0.0;
    for (double v : values_) s += v;
    return s / static_cast<double>(values_.size());
}

double BondOrder::mean(const std::vector<std::uint8_t>& include) const noexcept {
    double s = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < values_.size() && i < include.size(); ++i)
        if (include[i] != 0) s += values_[i], ++count;
    return count == 0 ? std::numeric_limits<double>::quiet_NaN() : s / static_cast<double>(count);
}

}  // namespace pourpack
