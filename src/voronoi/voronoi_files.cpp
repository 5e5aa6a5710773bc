// The files of `pourpack voronoi`: voronoi.csv, cells.csv (each written to a
// temporary and renamed into place) and the text of voronoi.json.
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "pourpack/voronoi.hpp"
#include "voronoi/backends.hpp"

namespace pourpack {

namespace {

std::uint64_t id_of(const std::vector<std::uint64_t>& ids, std::size_t i) { return ids.empty() ? i + 1 : ids[i]; }

// A wall by its name in the container: a cylinder's curved wall is "cylinder".
void put_neighbour(io::detail::AtomicFile& f, std::int64_t j, const std::vector<std::uint64_t>& ids, bool cylinder) {
    if (j >= 0)
        f.put_uint(id_of(ids, static_cast<std::size_t>(j)));
    else if (cylinder && static_cast<Wall>(-1 - j) == Wall::Left)
        f.append("cylinder");
    else
        f.append(wall_name(static_cast<Wall>(-1 - j)));
}

}  // namespace

void write_voronoi_csv(const std::string& path, const VoronoiResult& r, const std::vector<std::uint64_t>& ids) {
    io::detail::AtomicFile f(path);
    f.append("id,measure,local_packing_fraction,neighbours,contacts,contacts_shared,interior\n");
    for (std::size_t i = 0; i < r.n; ++i) {
        f.put_uint(id_of(ids, i));
        f.put(',');
        f.put_double(r.measure[i]);
        f.put(',');
        f.put_double(r.local_packing_fraction[i]);
        f.put(',');
        f.put_uint(r.neighbours[i]);
        f.put(',');
        f.put_uint(r.contacts[i]);
        f.put(',');
        f.put_uint(r.contacts_shared[i]);
        f.put(',');
        f.put(r.interior[i] ? '1' : '0');
        f.put('\n');
    }
    f.commit();
}

void write_cells_csv(const std::string& path, const VoronoiResult& r, const std::vector<std::uint64_t>& ids) {
    const VoronoiCells& c = r.cells;
    const int dim = r.dimension;
    io::detail::AtomicFile f(path);
    f.append(dim == 2 ? "id,edge,neighbour,x,y\n" : "id,face,neighbour,x,y,z\n");
    if (c.cell_faces.size() != r.n + 1 || c.face_vertices.empty()) {
        f.commit();
        return;
    }
    for (std::size_t i = 0; i < r.n; ++i)
        for (std::size_t face = c.cell_faces[i]; face < c.cell_faces[i + 1]; ++face)
            for (std::size_t v = c.face_vertices[face]; v < c.face_vertices[face + 1]; ++v) {
                f.put_uint(id_of(ids, i));
                f.put(',');
                f.put_uint(face - c.cell_faces[i] + 1);
                f.put(',');
                put_neighbour(f, c.face_neighbour[face], ids, r.cylinder);
                for (int a = 0; a < dim; ++a) {
                    f.put(',');
                    f.put_double(c.vertices[static_cast<std::size_t>(dim) * v + static_cast<std::size_t>(a)]);
                }
                f.put('\n');
            }
    f.commit();
}

std::string voronoi_json(const VoronoiResult& r) {
    using nlohmann::json;
    json j;
    j["dimension"] = r.dimension;
    j["n"] = r.n;
    j["periodic"] = r.periodic;
    j["box"] = r.dimension == 3 ? json{{"width", r.width}, {"depth", r.depth}, {"height", r.height}}
                                : json{{"width", r.width}, {"height", r.height}};
    if (r.cylinder) {
        j["container"] = "cylinder";
        j["cyl_radius"] = r.cyl_radius;
    }
    j["tessellation"] = r.dimension == 2 ? "Laguerre (power) diagram, CGAL regular triangulation"
                                         : "radical (Laguerre) tessellation, voro++ container_poly";
    if (r.dimension == 2 && r.periodic) j["periodic_band"] = r.periodic_band;
    j["tiling"] = {{"box_measure", r.box_measure},
                   {"measure_sum", r.measure_sum},
                   {"relative_error", r.tiling_error},
                   {"empty_cells", r.empty_cells},
                   {"centres_outside", r.centres_outside}};
    if (r.cylinder) {
        // voro++'s wall_cylinder: one tangent plane per cell, the cells overshoot the wall.
        j["tiling"]["approximate"] = true;
        j["tiling"]["container"] = "cylinder pi Rc^2 H";
    }
    j["zone"] = r.zone;
    j["interior_n"] = r.interior_n;
    json hist = json::object();
    for (const auto& [k, c] : r.neighbour_stats.histogram) hist[std::to_string(k)] = c;
    j["neighbours"] = {{"count", r.neighbour_stats.count}, {"mean", r.neighbour_stats.mean},
                       {"std", r.neighbour_stats.std},     {"min", r.neighbour_stats.min},
                       {"max", r.neighbour_stats.max},     {"histogram", hist}};
    j["local_packing_fraction"] = {{"count", r.fraction.count}, {"mean", r.fraction.mean},
                                   {"std", r.fraction.std},     {"min", r.fraction.min},
                                   {"max", r.fraction.max},     {"edges", r.fraction.edges},
                                   {"counts", r.fraction.counts}};
    json byf = json::array();
    for (const auto& c : r.by_coordination)
        byf.push_back({{"coordination", static_cast<std::uint32_t>(c.lo)}, {"count", c.count},
                       {"mean_local_packing_fraction", c.mean}});
    j["by_coordination"] = byf;
    json byr = json::array();
    for (const auto& c : r.by_radius)
        byr.push_back({{"r_lo", c.lo}, {"r_hi", c.hi}, {"count", c.count}, {"mean_local_packing_fraction", c.mean}});
    j["by_radius"] = byr;
    json ex = json::array();
    for (const auto& e : r.exceptions)
        ex.push_back({{"i", e.i + 1}, {"j", e.j + 1}, {"gap", e.gap}, {"reason", e.reason}});
    j["contacts"] = {{"pairs", r.contact_pairs},
                     {"shared", r.contact_pairs_shared},
                     {"fraction_shared", r.contacts_shared_fraction},
                     {"exceptions", ex}};
    return j.dump(2) + "\n";
}

}  // namespace pourpack
