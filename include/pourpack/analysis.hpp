// Analysis of one packing (issue: analysis and ensembles): packing fraction in
// the whole box and in the interior window, coordination statistics away from
// the boundaries, by radius class, and profiles against the distance from the
// walls that show how far the boundary effect reaches. A plain class in the
// freud style: set options, compute(), read the result.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct AnalysisOptions {
    double zone = 4.0;          ///< boundary zone, in units of Rmax
    double profile_bin = 0.5;   ///< profile bin width, in units of Rmax
    double radial_bin = 0.25;   ///< cylinder: radial profile bin width, in units of Rmax
    int radius_classes = 8;     ///< bins of [Rmin, Rmax] for by_radius (polydisperse only)
    /// The profiles against the distance to the floor and the walls. Off for
    /// statistics repeated many times (the per-tap figures of tapping.hpp):
    /// for spheres they are the costly part (exact volumes cut by each band).
    bool profiles = true;
    /// The bond-orientational order of the interior particles (bond_order.hpp):
    /// psi6 of discs, Steinhardt Q6 of spheres, over their contacts.
    bool bond_order = true;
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

/// One bin of the boundary profile: particles whose centre's distance to the
/// nearest of floor and side walls (none when periodic) lies in [d_lo, d_hi),
/// below the interior window's top.
struct ProfileBin {
    double d_lo, d_hi;
    double packing_fraction;  ///< exact particle area (volume) inside the band / band area (volume)
    std::size_t count;        ///< disc centres in the band
    double mean_coordination; ///< over those discs (0 when none)
};

struct AnalysisResult {
    std::size_t n = 0;
    double width = 0.0, height = 0.0;  ///< height: the lid, or the highest particle top for an open box
    double depth = 0.0;                ///< 3D only
    bool periodic = false;
    double rmin = 0.0, rmax = 0.0;
    bool polydisperse = false;
    double packing_fraction = 0.0;           ///< pi * sum r^2 / (L * H); 3D: (4/3) pi * sum r^3 / (L * W * H)
    /// Area (volume) of the union of the particles over the box's: overlapping
    /// pairs (a set neck) counted once; exact while no point lies in three.
    double packing_fraction_union = 0.0;
    double zone = 0.0;                       ///< in units of Rmax
    /// Interior window: x0, x1, y0, y1 in 2D (y up); x0, x1, y0, y1, z0, z1 in 3D.
    std::array<double, 6> window{};
    double packing_fraction_interior = 0.0;  ///< exact particle area (volume) in the window / window area (volume)
    std::size_t interior_n = 0;              ///< discs counted as interior
    CoordinationSummary coordination;        ///< interior discs
    CoordinationSummary coordination_all;    ///< all discs
    int dimension = 2;
    WallCounts wall_contacts{};  ///< discs touching each wall, indexed by the Wall's value
    std::vector<RadiusClass> by_radius;      ///< empty for monodisperse packings
    std::vector<ProfileBin> profiles;
    /// A cylindrical container (3D): its radius; the window is then the
    /// coaxial cylinder of radius window_radius = Rc - zone Rmax (window[0..3]
    /// its bounding square), from window[4] to window[5].
    bool cylinder = false;
    double cyl_radius = 0.0;
    double window_radius = 0.0;
    /// Cylinder: the profile against the distance from the curved wall
    /// (radial_profile), over the window's z range; empty in a box.
    std::vector<ProfileBin> radial_profile;
    /// Mean psi6 (2D) or Q6 (3D) over the interior particles, over their
    /// particle contacts (bond_order.hpp; 0 for a particle without any); NaN
    /// with no interior particle or AnalysisOptions::bond_order off.
    double bond_order_mean = std::numeric_limits<double>::quiet_NaN();
};

/// Cylinder (issue 16): one ProfileBin per annulus [d_lo, d_hi) of distance
/// from the curved wall, bins of width `bin` out to the axis, over the slab
/// z0 <= z <= z1: the exact sphere volume in the annulus and slab over its
/// volume, and the mean coordination f of the centres in it (centres in the
/// slab). Empty for a box.
std::vector<ProfileBin> radial_profile(const Packing& packing, const std::vector<std::uint32_t>& f, double bin,
                                       double z0, double z1);

/// radial_profile.csv (`pourpack analyze` in a cylinder): the header
/// d_lo,d_hi,packing_fraction,mean_coordination,count, one line per bin.
std::string radial_profile_csv(const std::vector<ProfileBin>& bins);

/// The summary of counts f (coordination numbers, cell neighbours) over the
/// particles whose mask entry is set (an empty mask: all of them).
CoordinationSummary summarize_counts(const std::vector<std::uint32_t>& f, const std::vector<std::uint8_t>& mask);

/// The mean of `value` over the masked particles of each radius class:
/// one class per distinct radius when there are at most `bins` of them (a
/// mixture), else `bins` equal classes of [Rmin, Rmax]. Each entry:
/// {r_lo, r_hi, count, mean}. What analyze's by_radius (mean coordination)
/// and the Voronoi statistics (mean local packing fraction) both report.
std::vector<RadiusClass> radius_class_means(const Packing& p, const std::vector<double>& value,
                                            const std::vector<std::uint8_t>& mask, int bins);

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

/// Volume of the lens common to two spheres of radii a and b whose centres
/// are d apart (0 when they do not overlap).
double lens_volume(double a, double b, double d) noexcept;

/// Volume of the intersection of the sphere (centre c, radius r) with the box
/// [lo, hi] (relative error about 1e-13: closed form without side cuts, else
/// exact cross-sections integrated by tanh-sinh quadrature).
double sphere_box_volume(const double c[3], double r, const double lo[3], const double hi[3]);

/// Volume of the intersection of the sphere (centre c, radius r) with the
/// vertical cylinder of the given radius about the axis (axis_x, axis_y) and
/// the slab z0 <= z <= z1 (closed form when the sphere is wholly inside the
/// cylinder, else lens-area sections integrated by tanh-sinh quadrature;
/// relative error about 1e-13).
double sphere_cylinder_volume(const double c[3], double r, double axis_x, double axis_y, double radius, double z0,
                              double z1);

}  // namespace pourpack
