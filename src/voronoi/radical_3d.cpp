// The 3D radical (Laguerre) cells: voro++'s container_poly, whose bounds are
// the box's walls (cells clipped to them) or, along x and y of a periodic
// box, periodic. voro++ decides "on a plane" with an absolute tolerance
// (1e-11), so the packing is tessellated in units of Rmax and the results
// scaled back. In a cylinder the container is its bounding box with voro++'s
// wall_cylinder added: that wall cuts each cell by one plane, the tangent
// plane of the cylinder at the point nearest the cell's particle, so the
// cells cover a polyhedral shell around the cylinder and the tiling is
// approximate (VoronoiResult::tiling_error reports by how much).
#include <voro++/voro++.hh>

#include <algorithm>
#include <cmath>
#include <vector>

#include "voronoi/backends.hpp"

namespace pourpack::voronoi_detail {

namespace {

// voro++'s wall ids: -1 x = ax, -2 x = bx, -3 y = ay, -4 y = by, -5 z = az, -6 z = bz,
// and the id we give the wall_cylinder.
constexpr int kCylinderId = -7;

std::int64_t wall_of_voro(int id) {
    switch (id) {
        case kCylinderId: return wall_neighbour(Wall::Left);  // the curved wall is node n+2
        case -1: return wall_neighbour(Wall::Left);
        case -2: return wall_neighbour(Wall::Right);
        case -3: return wall_neighbour(Wall::Front);
        case -4: return wall_neighbour(Wall::Back);
        case -5: return wall_neighbour(Wall::Floor);
        default: return wall_neighbour(Wall::Lid);
    }
}

}  // namespace

void radical_3d(const Packing& p, double height, bool keep_vertices, CellOutput& out) {
    const std::size_t n = p.size();
    const double s = 1.0 / p.max_radius();  // lengths in units of Rmax
    const double L = p.box.width * s, W = p.box.depth * s, H = height * s;
    const bool periodic = p.box.periodic;
    // About five particles per block, as voro++ recommends.
    const double side = std::cbrt(L * W * H * 5.0 / static_cast<double>(n));
    auto blocks = [&](double extent) { return static_cast<int>(std::clamp(std::floor(extent / side), 1.0, 1000.0)); };
    voro::container_poly con(0.0, L, 0.0, W, 0.0, H, blocks(L), blocks(W), blocks(H), periodic, periodic, false, 8);
    // Vertical, through (Rc, Rc); voro++ keeps a pointer: it lives as long as con.
    const double rc = p.box.cyl_radius * s;
    voro::wall_cylinder cylinder(rc, rc, 0.0, 0.0, 0.0, 1.0, rc, kCylinderId);
    if (p.box.cylinder) con.add_wall(cylinder);
    for (std::size_t i = 0; i < n; ++i)
        con.put(static_cast<int>(i), p.x[i] * s, p.y[i] * s, p.z[i] * s, p.r[i] * s);

    // Cells come in block order: gather them per particle, then lay them out in order.
    struct Cell {
        std::vector<int> neighbours;
        std::vector<double> areas;
        std::vector<int> face_vertices;
        std::vector<double> vertices;
    };
    out.measure.assign(n, 0.0);
    out.holds_centre.assign(n, 0);
    std::vector<std::vector<std::int64_t>> nb(n);
    std::vector<std::vector<double>> area(n);
    std::vector<std::vector<double>> verts(keep_vertices ? n : 0);
    std::vector<std::vector<std::uint32_t>> fsizes(keep_vertices ? n : 0);
    voro::voronoicell_neighbor c;
    voro::c_loop_all loop(con);
    Cell cell;
    const double s2 = 1.0 / (s * s), s3 = s2 / s;
    if (loop.start()) do {
            if (!con.compute_cell(c, loop)) continue;
            const auto i = static_cast<std::size_t>(loop.pid());
            double px, py, pz;
            loop.pos(px, py, pz);
            out.measure[i] = c.volume() * s3;
            c.neighbors(cell.neighbours);
            c.face_areas(cell.areas);
            c.face_vertices(cell.face_vertices);
            c.vertices(cell.vertices);  // relative to the centre
            std::vector<double> normals;
            c.normals(normals);
            // Holds its centre: the centre (the origin here) on the inner side of every face.
            bool inside = true;
            std::size_t at = 0;
            for (std::size_t f = 0; f < cell.neighbours.size(); ++f) {
                const int k = cell.face_vertices[at];
                const auto v0 = static_cast<std::size_t>(cell.face_vertices[at + 1]);
                const double dot = normals[3 * f] * cell.vertices[3 * v0] + normals[3 * f + 1] * cell.vertices[3 * v0 + 1] +
                                   normals[3 * f + 2] * cell.vertices[3 * v0 + 2];
                if (!(dot > 0.0)) inside = false;
                at += static_cast<std::size_t>(k) + 1;
            }
            out.holds_centre[i] = inside ? 1 : 0;
            nb[i].resize(cell.neighbours.size());
            area[i].resize(cell.neighbours.size());
            for (std::size_t f = 0; f < cell.neighbours.size(); ++f) {
                const int id = cell.neighbours[f];
                nb[i][f] = id >= 0 ? id : wall_of_voro(id);
                area[i][f] = cell.areas[f] * s2;
            }
            if (keep_vertices) {
                at = 0;
                for (std::size_t f = 0; f < cell.neighbours.size(); ++f) {
                    const int k = cell.face_vertices[at];
                    fsizes[i].push_back(static_cast<std::uint32_t>(k));
                    for (int m = 1; m <= k; ++m) {
                        const auto v = static_cast<std::size_t>(cell.face_vertices[at + static_cast<std::size_t>(m)]);
                        verts[i].push_back((px + cell.vertices[3 * v]) / s);
                        verts[i].push_back((py + cell.vertices[3 * v + 1]) / s);
                        verts[i].push_back((pz + cell.vertices[3 * v + 2]) / s);
                    }
                    at += static_cast<std::size_t>(k) + 1;
                }
            }
        } while (loop.inc());

    VoronoiCells& cells = out.cells;
    cells = VoronoiCells{};
    cells.cell_faces.assign(1, 0);
    if (keep_vertices) cells.face_vertices.assign(1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t f = 0; f < nb[i].size(); ++f) {
            cells.face_neighbour.push_back(nb[i][f]);
            cells.face_extent.push_back(area[i][f]);
            if (keep_vertices) cells.face_vertices.push_back(cells.face_vertices.back() + fsizes[i][f]);
        }
        if (keep_vertices) cells.vertices.insert(cells.vertices.end(), verts[i].begin(), verts[i].end());
        cells.cell_faces.push_back(cells.face_neighbour.size());
        std::vector<std::int64_t>().swap(nb[i]);
        std::vector<double>().swap(area[i]);
        if (keep_vertices) {
            std::vector<double>().swap(verts[i]);
            std::vector<std::uint32_t>().swap(fsizes[i]);
        }
    }
}

}  // namespace pourpack::voronoi_detail
