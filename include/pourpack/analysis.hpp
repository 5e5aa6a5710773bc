// Analysis of one packing (issue: analysis and ensembles): packing fraction in
// the whole box and in the interior window, coordination statistics away from
// the boundaries, by radius class, and profiles against the distance from the
// walls that show how far the boundary effect reaches. A plain class in the
// freud style: set options, compute(), read the result.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct AnalysisOptions {
    double zone = 4.0;          ///< boundary zone, in units of Rmax
    double profile_bin = 0.5;   ///< profile bin width, in units of Rmax
    int radius_classes = 8;     ///< bins of [Rmin, Rmax] for by_radius (polydisperse only)
};

/// Mean, extremes, spread and histogram of a set of coordination numbers.
struct CoordinationSummary {
    std::size_t count = 0;
    double mean = 0.0;
    double std = 0.0;  ///< population standard deviation
    std::uint32_t min = 0;
    std::uint32_t max = 0;
    std::map<std::uint32_t, std::size_t> histogram;  ///< f -> number of discs
};

struct RadiusClass {
    double r_lo, r_hi;    ///< class bounds (equal for a single radius)
    std::size_t count;    ///< interior discs in the class
    double mean_coordination;
};

/// One bin of the boundary profile: discs whose centre's distance to the
/// nearest of floor, left and right wall lies in [d_lo, d_hi), below the
/// interior window's top.
struct ProfileBin {
    double d_lo, d_hi;
    double packing_fraction;  ///< exact disc area inside the band / band area
    std::size_t count;        ///< disc centres in the band
    double mean_coordination; ///< over those discs (0 when none)
};

struct AnalysisResult {
    std::size_t n = 0;
    double width = 0.0, height = 0.0;  ///< height: the lid, or the highest disc top for an open box
    double rmin = 0.0, rmax = 0.0;
    bool polydisperse = false;
    double packing_fraction = 0.0;           ///< pi * sum r^2 / (L * H)
    /// Area of the union of the discs over L * H: overlapping pairs (a set
    /// neck) counted once; exact while no point lies in three discs.
    double packing_fraction_union = 0.0;
    double zone = 0.0;                       ///< in units of Rmax
    std::array<double, 4> window{};          ///< interior window x0, x1, y0, y1
    double packing_fraction_interior = 0.0;  ///< exact disc area in the window / window area
    std::size_t interior_n = 0;              ///< discs counted as interior
    CoordinationSummary coordination;        ///< interior discs
    CoordinationSummary coordination_all;    ///< all discs
    int dimension = 2;
    WallCounts wall_contacts{};  ///< discs touching each wall, indexed by the Wall's value
    std::vector<RadiusClass> by_radius;      ///< empty for monodisperse packings
    std::vector<ProfileBin> profiles;
};

class PackingAnalysis {
public:
    explicit PackingAnalysis(AnalysisOptions options = {});
    /// Analyses a packing and its contact graph (from the files or built).
    void compute(const Packing& packing, const ContactGraph& graph);
    const AnalysisResult& result() const noexcept { return result_; }

private:
    AnalysisOptions options_;
    AnalysisResult result_;
};

/// Area of the lens common to two discs of radii a and b whose centres are d
/// apart (0 when they do not overlap).
double lens_area(double a, double b, double d) noexcept;

/// Area of the intersection of the disc (cx, cy, r) with the rectangle
/// [x0, x1] x [y0, y1], in closed form.
double disc_rectangle_area(double cx, double cy, double r, double x0, double x1, double y0, double y1) noexcept;

}  // namespace pourpack
