// Pictures of a Laguerre tessellation (voronoi.hpp): the cells over the
// particles, each cell filled by its local packing fraction or its neighbour
// count, with a legend; for spheres the cells cut by a plane (a slice). And
// the figure of the two histograms (`plot --what voronoi`).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pourpack/packing.hpp"
#include "pourpack/render/figure.hpp"
#include "pourpack/render/format.hpp"
#include "pourpack/voronoi.hpp"

namespace pourpack::render {

struct VoronoiImageOptions {
    bool by_neighbours = false;  ///< fill by neighbour count (else by local packing fraction)
    int width_px = 1024;         ///< picture width (the height follows the box)
    bool legend = true;
    /// Spheres: the plane cut, axis 0 (x), 1 (y) or 2 (z) at slice_at.
    int slice_axis = 2;
    double slice_at = 0.0;
};

/// The picture (PNG, SVG or PDF bytes): the box, the cells (their polygons,
/// or for spheres the polygons the plane cuts from them) filled by colour and
/// outlined, the particles (their circles in the plane) outlined over them,
/// and a legend below. The result must have kept its cells. InputError for
/// a slice plane outside the box or a width outside 200..32767.
std::string render_voronoi_image(const Packing& packing, const VoronoiResult& result,
                                 const VoronoiImageOptions& options, ImageFormat format);
/// The same, to a file (format from its extension), through a temporary name.
void write_voronoi_image(const Packing& packing, const VoronoiResult& result, const VoronoiImageOptions& options,
                         const std::string& path);

/// The statistics the histogram figure needs (from a VoronoiResult, or read
/// back from voronoi.json).
struct VoronoiHistograms {
    int dimension = 2;
    std::map<std::uint32_t, std::size_t> neighbours;  ///< count -> interior particles
    double neighbours_mean = 0.0;
    std::vector<double> edges;        ///< local packing fraction bin edges
    std::vector<std::size_t> counts;  ///< interior particles per bin
    double fraction_mean = 0.0;
};
VoronoiHistograms voronoi_histograms(const VoronoiResult& result);

/// Two panels: the neighbour count histogram (fractions of the interior
/// particles; a dashed guide at the mean, and at 6 in 2D) and the local
/// packing fraction histogram (a guide at its mean). InputError when there
/// are no interior particles.
Figure voronoi_figure(const VoronoiHistograms& h);

}  // namespace pourpack::render
