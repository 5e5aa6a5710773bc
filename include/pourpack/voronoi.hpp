// Laguerre (radical, power) tessellation of a packing (issue 13): each
// particle's cell is the set of points of the box whose power |v - c_i|^2 -
// r_i^2 with respect to it is the least. Tangent particles share a face
// through their tangency point (the plain Voronoi diagram's bisector misses
// it when the radii differ); equal radii give the plain Voronoi diagram.
// Cells are clipped to the box (the side walls, the floor and the lid, or the
// highest particle top when the box is open); along a periodic axis they are
// those of the infinite periodic packing (docs/voronoi.md).
//
// 2D: CGAL's regular triangulation (exact predicates) gives the neighbours,
// each cell is the box clipped by their power half-planes. 3D: voro++'s
// radical tessellation (container_poly). A class in the freud style: set the
// options, compute(), read the result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"

namespace pourpack {

struct VoronoiOptions {
    double zone = 4.0;        ///< boundary zone of the interior (as analyze), in units of Rmax
    int fraction_bins = 50;   ///< bins of [0, 1] of the local packing fraction histogram
    int radius_classes = 8;   ///< bins of [Rmin, Rmax] for by_radius (a mixture: one class per radius)
    bool keep_cells = true;   ///< keep the cells' geometry (VoronoiCells); off: measures and neighbours only
};

/// The cells' faces (2D: edges) and vertices, for every particle in turn.
/// Cell i's faces are [cell_faces[i], cell_faces[i+1]); face f's neighbour
/// (face_neighbour[f]) is a particle index >= 0 or a wall -1 - Wall value;
/// its extent (length in 2D, area in 3D) face_extent[f]. Its vertices are
/// [face_vertices[f], face_vertices[f+1]) of `vertices` (dimension
/// coordinates each). 3D: a face's vertices in order around it. 2D: one
/// vertex per edge, the start: edge f runs from its vertex to the next edge's
/// (cyclic), counterclockwise. Along a periodic axis a cell may reach past
/// [0, L): the vertices are those of the cell around its particle's centre.
struct VoronoiCells {
    std::vector<std::size_t> cell_faces;
    std::vector<std::int64_t> face_neighbour;
    std::vector<double> face_extent;
    std::vector<std::size_t> face_vertices;
    std::vector<double> vertices;
};

/// A contact pair (from the contact graph) whose cells share no face.
struct VoronoiContactException {
    std::uint32_t i, j;  ///< 0-based particles
    double gap;          ///< centre distance minus the radii sum (<= eps)
    std::string reason;
};

struct FractionHistogram {
    std::size_t count = 0;
    double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
    std::vector<double> edges;        ///< bins + 1 edges over [0, 1]
    std::vector<std::size_t> counts;  ///< values in [edges[k], edges[k+1]); the last bin holds 1 (and anything above)
};

struct FractionByClass {
    double lo = 0.0, hi = 0.0;  ///< coordination number (lo == hi), or radius class bounds
    std::size_t count = 0;
    double mean = 0.0;          ///< mean local packing fraction of the interior particles in the class
};

struct VoronoiResult {
    int dimension = 2;
    std::size_t n = 0;
    bool periodic = false;
    double width = 0.0, depth = 0.0, height = 0.0;  ///< the box tessellated (height: lid or highest top)
    double box_measure = 0.0;   ///< its area (volume); a cylinder's: pi Rc^2 H
    /// A cylindrical container (3D): voro++ cuts each cell by one tangent
    /// plane of the wall, so the cells cover a little more than the cylinder
    /// and tiling_error is that excess, not rounding.
    bool cylinder = false;
    double cyl_radius = 0.0;
    double measure_sum = 0.0;   ///< sum of the cells' measures
    double tiling_error = 0.0;  ///< |measure_sum - box_measure| / box_measure
    double periodic_band = 0.0; ///< 2D periodic: width of the band of seam images used (0 otherwise)

    // One entry per particle.
    std::vector<double> measure;                  ///< cell area (volume); 0 for an empty cell
    std::vector<double> local_packing_fraction;   ///< particle area (volume) / cell measure
    std::vector<std::uint32_t> neighbours;        ///< distinct particles sharing a face (walls not counted)
    std::vector<std::uint32_t> contacts;          ///< particle-particle contacts (the graph's f_i)
    std::vector<std::uint32_t> contacts_shared;   ///< of those, the ones that are cell neighbours
    std::vector<std::uint8_t> interior;           ///< interior_mask (coordination.hpp), as analyze
    /// Sorted neighbour lists: particle i's are [neighbour_offsets[i], neighbour_offsets[i+1]) of neighbour_ids.
    std::vector<std::size_t> neighbour_offsets;
    std::vector<std::uint32_t> neighbour_ids;
    VoronoiCells cells;  ///< empty unless options.keep_cells

    // Statistics over the interior particles.
    double zone = 0.0;
    std::size_t interior_n = 0;
    CoordinationSummary neighbour_stats;           ///< neighbour counts (mean 6 in a 2D bulk of 3-cell vertices)
    FractionHistogram fraction;                    ///< local packing fraction
    std::vector<FractionByClass> by_coordination;  ///< mean local packing fraction per contact count f
    std::vector<FractionByClass> by_radius;        ///< per radius class (polydisperse only)

    // Invariants over the whole packing.
    std::size_t contact_pairs = 0;         ///< particle-particle contacts of the graph
    std::size_t contact_pairs_shared = 0;  ///< of those, the pairs whose cells share a face
    double contacts_shared_fraction = 1.0; ///< their ratio (1 when there are no contacts)
    std::vector<VoronoiContactException> exceptions;  ///< the first 100 contacts that share no face
    std::size_t empty_cells = 0;       ///< cells of zero measure (a particle inside another's power cell)
    std::size_t centres_outside = 0;   ///< cells that do not hold their particle's centre
};

class VoronoiTessellation {
public:
    explicit VoronoiTessellation(VoronoiOptions options = {});
    /// Tessellates the packing; `graph` gives the contacts (same particles).
    /// Throws InputError for an empty packing, a dimension other than 2 or
    /// 3, or a graph of other particles.
    void compute(const Packing& packing, const ContactGraph& graph);
    const VoronoiResult& result() const noexcept { return result_; }

private:
    VoronoiOptions options_;
    VoronoiResult result_;
};

/// Writes DIR/voronoi.csv (`id,measure,local_packing_fraction,neighbours,
/// contacts,contacts_shared,interior`), the cells (cells.csv: 2D
/// `id,edge,neighbour,x,y`, a row per edge from its start vertex; 3D
/// `id,face,neighbour,x,y,z`, a row per vertex of each face in order; the
/// neighbour a 1-based particle id or a wall name) when the result kept
/// them, each to a temporary renamed into place. `ids`: the particles' ids
/// (empty: 1..n). Returns the JSON document of the statistics (voronoi.json's
/// text); the caller writes it.
void write_voronoi_csv(const std::string& path, const VoronoiResult& result, const std::vector<std::uint64_t>& ids);
void write_cells_csv(const std::string& path, const VoronoiResult& result, const std::vector<std::uint64_t>& ids);
std::string voronoi_json(const VoronoiResult& result);

/// The independent check of a folder's voronoi.csv (and cells.csv, when
/// there) against its packing and contacts, for validate: one row per
/// particle with a positive measure, the measures summing to the box's
/// within 1e-9 relative; from cells.csv, each cell's measure recomputed from
/// its vertices (shoelace in 2D, the divergence theorem over the faces in 3D)
/// equal to the row's, each cell convex and holding its centre, and every
/// contact pair sharing a face. Reads the files with its own parser; never
/// runs the tessellation. Without cells.csv the contacts are checked against
/// the rows' own counts (contacts = f_i, contacts_shared = contacts). `ids`:
/// the particles' ids as in the files (empty: 1..n). Returns the failures
/// (none: all hold), at most `max_examples` of them described.
struct VoronoiCheck {
    std::size_t failures = 0;
    std::vector<std::string> examples;
    bool cells_checked = false;  ///< cells.csv was there
};
VoronoiCheck check_voronoi_files(const std::string& voronoi_csv, const std::string& cells_csv,
                                 const Packing& packing, const ContactGraph& graph,
                                 const std::vector<std::uint64_t>& ids = {}, std::size_t max_examples = 5);

}  // namespace pourpack
