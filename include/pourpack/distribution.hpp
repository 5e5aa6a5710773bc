// Size distributions g(R) on [Rmin, Rmax]. Radii are drawn by inverse
// transform sampling from a uniform u in [0, 1) that the caller builds from
// raw 64-bit draws (see random.hpp), so a seed gives the same radii with every
// standard library.
#pragma once

#include <string>
#include <vector>

namespace pourpack {

/// How the fractions of a mixture or a sieve curve are meant.
enum class FractionBasis {
    Number,  ///< fraction of the number of discs
    Area,    ///< fraction of the total disc area (2D analogue of a mass fraction)
};

class RadiusDistribution {
public:
    enum class Kind { Mono, Uniform, Mixture, Normal, LogNormal, Tabulated };

    /// All discs of radius r.
    static RadiusDistribution mono(double r);
    /// R uniform on [rmin, rmax] (number density constant).
    static RadiusDistribution uniform(double rmin, double rmax);
    /// A discrete mixture: radius radii[k] with fraction fractions[k] (of
    /// number or of area; fractions are normalised, they need not sum to 1).
    static RadiusDistribution mixture(std::vector<double> radii, std::vector<double> fractions,
                                      FractionBasis basis = FractionBasis::Number);
    /// Normal with the given mean and standard deviation, truncated to
    /// [rmin, rmax].
    static RadiusDistribution normal(double mean, double sd, double rmin, double rmax);
    /// Log-normal: ln R normal with median exp(mu) = median and sd sigma,
    /// truncated to [rmin, rmax].
    static RadiusDistribution lognormal(double median, double sigma, double rmin, double rmax);
    /// A tabulated cumulative curve (a sieve analysis): cumulative[k] is the
    /// fraction (of number or of area) of discs with radius <= radii[k];
    /// radii strictly increasing, cumulative non-decreasing; it is normalised
    /// so that it runs from 0 to 1 and interpolated linearly in between.
    static RadiusDistribution tabulated(std::vector<double> radii, std::vector<double> cumulative,
                                        FractionBasis basis = FractionBasis::Number);
    /// Reads a tabulated curve from a CSV file with two columns (radius,
    /// cumulative fraction or percent), an optional header line, '#' comments.
    static RadiusDistribution from_sieve_file(const std::string& path,
                                              FractionBasis basis = FractionBasis::Number);

    /// The radius for a uniform u in [0, 1): inverse of the number CDF.
    double sample(double u) const;

    Kind kind() const noexcept { return kind_; }
    double rmin() const noexcept { return rmin_; }
    double rmax() const noexcept { return rmax_; }
    bool is_monodisperse() const noexcept { return rmin_ == rmax_; }

    /// Number-weighted CDF at r (for checks against drawn radii).
    double cdf(double r) const;
    /// Number-weighted mean radius and mean squared radius.
    double mean() const;
    double mean_square() const;

    /// A short machine-readable description, e.g. "uniform:3:7" (for
    /// summary.json), and the parameters by name.
    std::string describe() const;

private:
    double moment(int k) const;

    Kind kind_ = Kind::Mono;
    double rmin_ = 1.0;
    double rmax_ = 1.0;
    // Parameters: meaning depends on kind_ (mean/sd, median/sigma).
    double p1_ = 0.0;
    double p2_ = 0.0;
    // Mixture and tabulated: radii and the number CDF at them.
    std::vector<double> radii_;
    std::vector<double> cum_;
    // Tabulated by area: per-bin flag that the number density is ~ 1/R^2.
    bool area_bins_ = false;
    FractionBasis basis_ = FractionBasis::Number;
    std::vector<double> input_fractions_;
};

}  // namespace pourpack
