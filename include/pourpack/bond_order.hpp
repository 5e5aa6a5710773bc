// Bond-orientational order over the contacts of a packing (freud style:
// BondOrder b; b.compute(packing, graph); then b.values(), b.mean()).
//
// Discs (2D): psi_l of disc i = | (1/N_i) sum_j exp(i l theta_ij) |, the sum
// over its N_i disc-disc contacts j, theta_ij the angle of the bond from i
// to j (the minimum image across periodic sides). l = 6 gives psi6: 1 for a
// disc in a hexagonal patch, 0 for one of a square lattice.
//
// Spheres (3D): Steinhardt's local q_l of sphere i =
// sqrt(4 pi / (2l + 1) sum_m |q_lm(i)|^2), q_lm(i) = (1/N_i) sum_j
// Y_lm(bond ij). l = 6 gives Q6: 0.5745 for fcc, 0.3536 for simple cubic.
//
// A particle without a particle contact has 0. Wall contacts are not bonds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

class BondOrder {
public:
    /// l: the symmetry (6: psi6 in 2D, Q6 in 3D); InputError unless 1..32.
    explicit BondOrder(int l = 6);
    /// psi_l (2D) or q_l (3D) of every particle, over the graph's contacts.
    void compute(const Packing& packing, const ContactGraph& graph);
    int l() const noexcept { return l_; }
    /// One value per particle, in [0, 1]; 0 for a particle without contacts.
    const std::vector<double>& values() const noexcept { return values_; }
    /// The particle-particle contacts of each particle.
    const std::vector<std::uint32_t>& neighbours() const noexcept { return neighbours_; }
    /// The mean over all particles (NaN for none).
    double mean() const noexcept;
    /// The mean over the particles with include[i] != 0 (NaN for none);
    /// include has one entry per particle.
    double mean(const std::vector<std::uint8_t>& include) const noexcept;

private:
    int l_;
    std::vector<double> values_;
    std::vector<std::uint32_t> neighbours_;
};

}  // namespace pourpack
