// Size distributions g(R) on [Rmin, Rmax]. Radii are drawn by inverse
// transform sampling from a uniform u in [0, 1) that the caller builds from
// raw 64-bit draws (see random.hpp), so a seed gives the same radii with every
// standard library.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pourpack {

/// How the fractions of a mixture or a sieve curve are meant.
enum class FractionBasis {
    Number,  ///< fraction of the number of discs
    Area,    ///< fraction of the total disc area (2D analogue of a mass fraction)
    Volume,  ///< fraction of the total sphere volume (a mass fraction, 3D)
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
    // Tabulated: by area the number density in a bin is ~ 1/R^2, by volume ~ 1/R^3.
    FractionBasis basis_ = FractionBasis::Number;
    std::vector<double> input_fractions_;
};

// ---- The size-distribution options as text ------------------------------------

/// The size-distribution options as the command line takes them (the text of
/// --radius, --mixture, --by, --normal, --lognormal and --sieve), as
/// summary.json keeps them so that the same distribution can be rebuilt.
struct DistributionSpec {
    std::string radius;         ///< "R" or "A:B"; with normal/lognormal the truncation range
    std::string mixture;        ///< "R:F,R:F,..."
    std::string by = "number";  ///< "number", "area" or "volume": the basis of mixture and sieve fractions
    std::string normal;         ///< "MEAN:SD"
    std::string lognormal;      ///< "MEDIAN:SIGMA"
    std::string sieve;          ///< path of a sieve CSV (RadiusDistribution::from_sieve_file)
};

/// The distribution the options describe: radius 7 when none is given. At
/// most one of mixture, sieve, normal and lognormal; radius goes with none
/// of mixture and sieve, and with normal or lognormal it is the truncation
/// range A:B (default mean +- 3 sd, median * exp(+-3 sigma)). Throws
/// InputError naming the option and the bad value.
RadiusDistribution make_distribution(const DistributionSpec& spec);

/// `text` cut at each `sep` (an empty text gives one empty part).
std::vector<std::string_view> split_list(std::string_view text, char sep);

/// The whole of `text` as one finite number (a leading '+' allowed), else
/// InputError "OPTION: 'TEXT' is not a number" (or "not a finite number").
double parse_option_number(std::string_view text, std::string_view option);

/// The basis of fractions: "number", "area" or "volume" (InputError naming the text).
FractionBasis parse_fraction_basis(std::string_view text);

/// A --mixture list "R:F,R:F,...": radii and fractions in the order given
/// (not yet checked as a distribution: RadiusDistribution::mixture does that).
/// InputError naming the bad entry.
struct MixtureSpec {
    std::vector<double> radii;
    std::vector<double> fractions;
};
MixtureSpec parse_mixture_spec(std::string_view text);

}  // namespace pourpack
