// The radial distribution function g(r) of a packing (freud style:
// RadialDistribution rdf(options); rdf.compute(packing); then rdf.r(),
// rdf.g()). One code for discs and spheres: the dimension is the packing's.
//
// Centres: the particles whose centre lies in the centre window, the box
// less a band of w = max(zone, r_max / Rmax) Rmax from the floor and each
// side wall (a periodic axis is kept whole), up to w below the lowest point
// of the top surface (lowest_surface of coordination.hpp: the lid, if
// lower). The band is at least r_max wide, so the shell of every centre lies
// inside the packed region and needs no edge correction. (For a loose gas,
// e.g. RSA, the top surface is the lowest of the column tops: the box must be
// tall enough for no column of 2 Rmax to be empty.) Neighbours: every
// particle of the packing, at the minimum image across periodic sides.
//
// Bins of width `bin` from 0 to r_max; n_k is the number of (centre,
// neighbour) pairs at a distance in [k bin, (k + 1) bin), and
//   g_k = n_k / (N_c rho V_k),
// N_c the number of centres, rho = N_c / (measure of the centre window) the
// number density, V_k the area (2D: pi (r_k+1^2 - r_k^2)) or volume (3D:
// 4/3 pi (r_k+1^3 - r_k^3)) of the shell: an ideal gas has g = 1. O(N): a
// cell grid of side >= r_max.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pourpack/packing.hpp"

namespace pourpack {

struct RdfOptions {
    double r_max = 0.0;  ///< the largest distance, in length units; 0: 5 Rmax
    /// The bin width, in length units; 0: 6 Rmin / 121 (about Rmin / 20),
    /// which puts 2 Rmin and 4 Rmin (the contact shells of equal particles)
    /// a third of a bin from an edge instead of on one.
    double bin = 0.0;
    double zone = 4.0;   ///< boundary zone of the centres, in Rmax (as analyze's); the band is at least r_max
};

class RadialDistribution {
public:
    /// InputError naming the value unless r_max and bin are finite and >= 0
    /// and zone finite and >= 0.
    explicit RadialDistribution(RdfOptions options = {});
    /// InputError for an empty packing, a bin count above 10^7 or, in a
    /// periodic box, r_max above half a periodic side.
    void compute(const Packing& packing);

    /// Bin centres, in length units.
    const std::vector<double>& r() const noexcept { return r_; }
    /// g at each bin (0 everywhere when there is no centre).
    const std::vector<double>& g() const noexcept { return g_; }
    /// n_k: (centre, neighbour) pairs per bin; n_k / centres() is the mean
    /// number of neighbours of a centre at that distance.
    const std::vector<std::uint64_t>& counts() const noexcept { return counts_; }
    std::size_t centres() const noexcept { return centres_; }
    double density() const noexcept { return density_; }  ///< rho, particles per area (volume)
    double r_max() const noexcept { return r_max_; }
    double bin() const noexcept { return bin_; }
    double band() const noexcept { return band_; }  ///< the width of the excluded band, in length units

private:
    RdfOptions options_;
    std::vector<double> r_, g_;
    std::vector<std::uint64_t> counts_;
    std::size_t centres_ = 0;
    double density_ = 0.0, r_max_ = 0.0, bin_ = 0.0, band_ = 0.0;
};

/// rdf.csv: the header `r,g` and one line per bin, numbers as printf("%.17g").
std::string rdf_csv_text(const RadialDistribution& rdf);
/// Writes rdf_csv_text through a temporary file and a rename.
void write_rdf_csv(const std::string& path, const RadialDistribution& rdf);
/// Reads rdf.csv back (r, g): the exact header, 2 numbers per line, r
/// increasing; InputError naming the file and the line otherwise.
void read_rdf_csv(const std::string& path, std::vector<double>& r, std::vector<double>& g);

}  // namespace pourpack
