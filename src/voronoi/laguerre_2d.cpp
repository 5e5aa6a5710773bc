// The 2D Laguerre cells: CGAL's regular triangulation of the centres weighted
// by r^2 (exact predicates: the four cocircular centres of a square lattice
// are decided exactly) gives each particle's neighbours; its cell is the box
// clipped by their power half-planes, in coordinates relative to its centre.
// The only translation unit that includes CGAL (it compiles slowly).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "voronoi/backends.hpp"

namespace pourpack::voronoi_detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb0 = CGAL::Regular_triangulation_vertex_base_2<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K, Vb0>;
using Fb = CGAL::Regular_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Rt = CGAL::Regular_triangulation_2<K, Tds>;
using WPoint = K::Weighted_point_2;

// A site: an original particle, or its image across the periodic seam.
struct Site {
    double x, y, w;
    std::uint32_t particle;
};

struct Vertex {
    double x, y;        // relative to the cell's centre
    std::int64_t label; // neighbour across the edge from this vertex to the next
};

// Clips the convex polygon `poly` (counterclockwise) by 2 u.d <= c, the edge
// on the line labelled `label`. Sutherland-Hodgman keeping edge labels.
void clip(std::vector<Vertex>& poly, std::vector<Vertex>& scratch, double dx, double dy, double c, std::int64_t label) {
    const std::size_t m = poly.size();
    if (m == 0) return;
    bool any_out = false;
    for (const Vertex& v : poly)
        if (2.0 * (v.x * dx + v.y * dy) - c > 0.0) {
            any_out = true;
            break;
        }
    if (!any_out) return;
    scratch.clear();
    for (std::size_t k = 0; k < m; ++k) {
        const Vertex& a = poly[k];
        const Vertex& b = poly[(k + 1) % m];
        const double sa = 2.0 * (a.x * dx + a.y * dy) - c;
        const double sb = 2.0 * (b.x * dx + b.y * dy) - c;
        const bool ina = sa <= 0.0, inb = sb <= 0.0;
        if (ina) scratch.push_back(a);
        if (ina != inb) {
            const double t = sa / (sa - sb);
            const Vertex p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), ina ? label : a.label};
            scratch.push_back(p);
        }
    }
    poly.swap(scratch);
}

// The neighbours of every original site (CSR over sites), from the regular
// triangulation of all sites; `present`: the original is a vertex (not hidden).
void neighbour_sites(const std::vector<Site>& sites, std::size_t n, std::vector<std::size_t>& offsets,
                     std::vector<std::uint32_t>& ids, std::vector<std::uint8_t>& present) {
    std::vector<std::pair<WPoint, std::uint32_t>> points;
    points.reserve(sites.size());
    for (std::size_t s = 0; s < sites.size(); ++s)
        points.emplace_back(WPoint(K::Point_2(sites[s].x, sites[s].y), sites[s].w), static_cast<std::uint32_t>(s));
    Rt rt;
    rt.insert(points.begin(), points.end());  // spatially sorted
    present.assign(n, 0);
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
        if (v->info() < n) present[v->info()] = 1;
    offsets.assign(n + 1, 0);
    auto each_edge = [&](auto&& f) {
        for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
            const auto face = e->first;
            const int k = e->second;
            f(face->vertex(face->ccw(k))->info(), face->vertex(face->cw(k))->info());
        }
    };
    if (rt.dimension() >= 1) {
        each_edge([&](std::uint32_t a, std::uint32_t b) {
            if (a < n) ++offsets[a + 1];
            if (b < n) ++offsets[b + 1];
        });
    }
    for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
    ids.assign(offsets[n], 0);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    if (rt.dimension() >= 1) {
        each_edge([&](std::uint32_t a, std::uint32_t b) {
            if (a < n) ids[fill[a]++] = b;
            if (b < n) ids[fill[b]++] = a;
        });
    }
    // Each cell is clipped by its neighbours in this order, and the last bits
    // of its vertices depend on it. CGAL's edge order can follow the heap's
    // addresses (handles compared by address), which differ between
    // processes (the program and the Python module did): sorted by site,
    // the cells are the same in every process.
    for (std::size_t i = 0; i < n; ++i)
        std::sort(ids.begin() + static_cast<std::ptrdiff_t>(offsets[i]), ids.begin() + static_cast<std::ptrdiff_t>(offsets[i + 1]));
}

}  // namespace

void laguerre_2d(const Packing& p, double height, bool keep_vertices, CellOutput& out) {
    const std::size_t n = p.size();
    const double L = p.box.width, rmax = p.max_radius();
    const bool periodic = p.box.wraps(0);
    const double tiny = 1e-9 * rmax;  // shorter edges are degenerate (four cells at a point)
    double band = periodic ? std::min(L, 6.0 * rmax) : 0.0;
    std::vector<Site> sites;
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> ids;
    std::vector<std::uint8_t> present;
    std::vector<Vertex> poly, scratch;
    for (;;) {
        sites.clear();
        for (std::size_t i = 0; i < n; ++i) sites.push_back({p.x[i], p.y[i], p.r[i] * p.r[i], static_cast<std::uint32_t>(i)});
        if (periodic)
            for (std::size_t i = 0; i < n; ++i) {
                if (p.x[i] < band) sites.push_back({p.x[i] + L, p.y[i], p.r[i] * p.r[i], static_cast<std::uint32_t>(i)});
                if (p.x[i] > L - band) sites.push_back({p.x[i] - L, p.y[i], p.r[i] * p.r[i], static_cast<std::uint32_t>(i)});
            }
        neighbour_sites(sites, n, offsets, ids, present);

        VoronoiCells& cells = out.cells;
        cells = VoronoiCells{};
        cells.cell_faces.reserve(n + 1);
        cells.face_neighbour.reserve(7 * n);
        cells.face_extent.reserve(7 * n);
        if (keep_vertices) {
            cells.face_vertices.reserve(7 * n + 1);
            cells.vertices.reserve(14 * n);
        }
        cells.cell_faces.push_back(0);
        if (keep_vertices) cells.face_vertices.push_back(0);
        out.measure.assign(n, 0.0);
        out.holds_centre.assign(n, 0);
        bool band_too_narrow = false;
        for (std::size_t i = 0; i < n && !band_too_narrow; ++i) {
            if (present[i]) {
                const double xi = p.x[i], yi = p.y[i], wi = p.r[i] * p.r[i];
                // The box around the centre: the floor, the top, and the side
                // walls, or (periodic) the bisectors with the particle's own
                // images at x +- L, which bound every cell.
                const double x0 = periodic ? -0.5 * L : -xi, x1 = periodic ? 0.5 * L : L - xi;
                const double y0 = -yi, y1 = height - yi;
                const std::int64_t left = periodic ? static_cast<std::int64_t>(i) : wall_neighbour(Wall::Left);
                const std::int64_t right = periodic ? static_cast<std::int64_t>(i) : wall_neighbour(Wall::Right);
                poly = {{x0, y0, wall_neighbour(Wall::Floor)},
                        {x1, y0, right},
                        {x1, y1, wall_neighbour(Wall::Lid)},
                        {x0, y1, left}};
                for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                    const Site& s = sites[ids[k]];
                    const double dx = s.x - xi, dy = s.y - yi;
                    clip(poly, scratch, dx, dy, dx * dx + dy * dy + wi - s.w, s.particle);
                }
                // Drop degenerate edges (a vertex shared by four or more cells).
                if (poly.size() > 2) {
                    scratch.clear();
                    for (std::size_t k = 0; k < poly.size(); ++k) {
                        const Vertex& a = poly[k];
                        const Vertex& b = poly[(k + 1) % poly.size()];
                        if (std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)) > tiny) scratch.push_back(a);
                    }
                    poly.swap(scratch);
                }
                if (poly.size() >= 3) {
                    double area = 0.0;
                    bool inside = true;
                    for (std::size_t k = 0; k < poly.size(); ++k) {
                        const Vertex& a = poly[k];
                        const Vertex& b = poly[(k + 1) % poly.size()];
                        const double cross = a.x * b.y - a.y * b.x;
                        area += cross;
                        if (!(cross > 0.0)) inside = false;
                        cells.face_neighbour.push_back(a.label);
                        cells.face_extent.push_back(std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)));
                        if (keep_vertices) {
                            cells.vertices.push_back(xi + a.x);
                            cells.vertices.push_back(yi + a.y);
                            cells.face_vertices.push_back(cells.vertices.size() / 2);
                        }
                        if (periodic) {
                            // No site beyond the band may cut this vertex: its power
                            // for them is at least (distance to the band's edge)^2
                            // - Rmax^2, which must not be below its power here.
                            const double vx = xi + a.x;
                            const double d = std::min(vx + band, L + band - vx);
                            if (d < 0.0 || d * d - rmax * rmax < a.x * a.x + a.y * a.y - wi) band_too_narrow = true;
                        }
                    }
                    out.measure[i] = 0.5 * area;
                    out.holds_centre[i] = inside ? 1 : 0;
                }
            }
            cells.cell_faces.push_back(cells.face_neighbour.size());
        }
        if (!band_too_narrow) break;
        if (band >= L) throw std::runtime_error("voronoi: a cell of the periodic packing is wider than the box");
        band = std::min(L, 2.0 * band);
    }
    out.periodic_band = band;
}

}  // namespace pourpack::voronoi_detail
