// validate's check of voronoi.csv and cells.csv: reads the files with its own
// parser and checks the geometry they state (never the tessellation code):
// the measures tile the box, each cell's vertices give back its measure, each
// cell is convex and holds its centre, every contact pair shares a face.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/voronoi.hpp"
#include "io/number_text.hpp"

namespace pourpack {

namespace {

struct Failures {
    VoronoiCheck& out;
    std::size_t max;
    void add(const std::string& what) {
        ++out.failures;
        if (out.examples.size() < max) out.examples.push_back(what);
    }
};

using detail::text_10g;

struct Face {
    long long neighbour;  // index >= 0, or -1 for a wall
    std::vector<std::array<double, 3>> vertices;
};

// Checks one cell (its faces in file order) around centre c; returns its measure.
double check_cell(std::size_t i, const std::vector<Face>& faces, int dim, const double* c, double rmax,
                  std::vector<std::vector<std::uint32_t>>& neighbours, Failures& fail) {
    const std::string who = "cell " + std::to_string(i + 1);
    std::vector<std::array<double, 3>> all;  // every vertex, relative to the centre
    for (const Face& f : faces)
        for (const auto& v : f.vertices) all.push_back({v[0] - c[0], v[1] - c[1], dim == 3 ? v[2] - c[2] : 0.0});
    const double tol_len = 1e-7 * rmax;
    double measure = 0.0;
    auto side_check = [&](const std::array<double, 3>& nrm, const std::array<double, 3>& p0, std::size_t face) {
        const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if (!(len > 0.0)) return;
        const double sc = -(nrm[0] * p0[0] + nrm[1] * p0[1] + nrm[2] * p0[2]) / len;  // centre's side
        if (!(sc < 0.0)) {
            fail.add(who + ": does not hold its centre (face " + std::to_string(face + 1) + ")");
            return;
        }
        for (const auto& v : all) {
            const double s = (nrm[0] * (v[0] - p0[0]) + nrm[1] * (v[1] - p0[1]) + nrm[2] * (v[2] - p0[2])) / len;
            if (s > tol_len) {
                fail.add(who + ": not convex (a vertex " + text_10g(s) + " beyond face " + std::to_string(face + 1) + ")");
                return;
            }
        }
    };
    if (dim == 2) {
        const std::size_t m = all.size();
        if (m < 3) {
            fail.add(who + ": fewer than 3 vertices");
            return 0.0;
        }
        for (std::size_t k = 0; k < m; ++k) {
            const auto& a = all[k];
            const auto& b = all[(k + 1) % m];
            measure += 0.5 * (a[0] * b[1] - a[1] * b[0]);
            // Outward normal of edge a -> b (counterclockwise): (dy, -dx).
            side_check({b[1] - a[1], -(b[0] - a[0]), 0.0}, a, k);
            const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
            if (faces[k].neighbour >= 0 && len > 1e-9 * rmax) neighbours[i].push_back(static_cast<std::uint32_t>(faces[k].neighbour));
        }
        return measure;
    }
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const auto& vs = faces[k].vertices;
        if (vs.size() < 3) {
            fail.add(who + ": face " + std::to_string(k + 1) + " has fewer than 3 vertices");
            continue;
        }
        // Newell's normal (twice the vector area), relative coordinates.
        std::array<double, 3> nrm{0.0, 0.0, 0.0}, p0{vs[0][0] - c[0], vs[0][1] - c[1], vs[0][2] - c[2]};
        for (std::size_t m = 0; m < vs.size(); ++m) {
            const auto& a = vs[m];
            const auto& b = vs[(m + 1) % vs.size()];
            nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
            nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
            nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
        // Orient outward (away from the centre) before the checks: the file's
        // vertex order is not relied on.
        const double sc = nrm[0] * p0[0] + nrm[1] * p0[1] + nrm[2] * p0[2];
        if (sc < 0.0)
            for (double& x : nrm) x = -x;
        const double area = 0.5 * std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        side_check(nrm, p0, k);
        measure += std::abs(sc) / 6.0;  // the cone from the centre over the face: (1/3) area * height
        if (faces[k].neighbour >= 0 && area > 1e-14 * rmax * rmax)
            neighbours[i].push_back(static_cast<std::uint32_t>(faces[k].neighbour));
    }
    return measure;
}

}  // namespace

VoronoiCheck check_voronoi_files(const std::string& voronoi_csv, const std::string& cells_csv, const Packing& p,
                                 const ContactGraph& g, const std::vector<std::uint64_t>& ids,
                                 std::size_t max_examples) {
    VoronoiCheck result;
    Failures fail{result, max_examples};
    const std::size_t n = p.size();
    const int dim = p.dimension();
    const double rmax = p.max_radius();
    std::unordered_map<std::uint64_t, std::size_t> index;
    for (std::size_t i = 0; i < n; ++i) index.emplace(ids.empty() ? i + 1 : ids[i], i);
    auto particle = [&](std::string_view text, std::size_t& out) {
        std::uint64_t id = 0;
        if (!io::detail::parse_uint(text, id)) return false;
        const auto it = index.find(id);
        if (it == index.end()) return false;
        out = it->second;
        return true;
    };

    // voronoi.csv
    std::vector<double> measure(n, -1.0);
    std::vector<std::uint64_t> contacts(n, 0), shared(n, 0);
    {
        io::detail::LineReader in(voronoi_csv);
        std::string_view line, fields[8];
        if (!in.next(line) || line != "id,measure,local_packing_fraction,neighbours,contacts,contacts_shared,interior") {
            fail.add(voronoi_csv + ": not a voronoi.csv header");
            return result;
        }
        std::size_t rows = 0;
        while (in.next(line)) {
            ++rows;
            std::size_t i = 0;
            double m = 0.0;
            if (io::detail::split_fields(line, fields, 7) != 7 || !particle(fields[0], i) ||
                !io::detail::parse_double(fields[1], m) || !io::detail::parse_uint(fields[4], contacts[i]) ||
                !io::detail::parse_uint(fields[5], shared[i])) {
                fail.add(voronoi_csv + " line " + std::to_string(in.line_number()) + ": malformed row");
                continue;
            }
            if (measure[i] >= 0.0) fail.add(voronoi_csv + ": particle " + std::string(fields[0]) + " twice");
            measure[i] = m;
            if (!(m > 0.0 && std::isfinite(m))) fail.add("particle " + std::string(fields[0]) + ": cell measure " + text_10g(m) + " not positive");
        }
        if (rows != n) fail.add(voronoi_csv + ": " + std::to_string(rows) + " rows for " + std::to_string(n) + " particles");
    }
    const double height = p.box.has_lid() ? p.box.height : p.top();
    const double box = p.box.width * height * (dim == 3 ? p.box.depth : 1.0);
    double sum = 0.0;
    for (double m : measure) sum += std::max(0.0, m);
    if (dim == 3 && p.box.cylinder) {
        // Each cell is cut by a tangent plane of the wall, a half-space that
        // holds the whole cylinder: the cells cover the cylinder and stay in
        // the bounding box, so pi Rc^2 H <= sum <= the box's volume.
        const double rc = p.box.cyl_radius, cylinder = std::numbers::pi * rc * rc * height;
        if (!(sum >= cylinder * (1.0 - 1e-9) && sum <= box * (1.0 + 1e-9)))
            fail.add("the cells' volumes sum to " + text_10g(sum) + ", outside [" + text_10g(cylinder) + ", " +
                     text_10g(box) + "] (the cylinder pi Rc^2 H and its bounding box)");
    } else if (!(std::abs(sum - box) <= 1e-9 * box))
        fail.add("the cells' measures sum to " + text_10g(sum) + ", the box's is " + text_10g(box) + " (relative " +
                 text_10g(std::abs(sum - box) / box) + ")");
    const std::vector<std::uint32_t> f = g.coordination();
    for (std::size_t i = 0; i < n; ++i)
        if (contacts[i] != f[i])
            fail.add("particle " + std::to_string(i + 1) + ": " + std::to_string(contacts[i]) + " contacts in voronoi.csv, " +
                     std::to_string(f[i]) + " in the contact graph");

    std::FILE* probe = std::fopen(cells_csv.c_str(), "rb");
    if (!probe) {
        for (std::size_t i = 0; i < n; ++i)
            if (shared[i] != contacts[i])
                fail.add("particle " + std::to_string(i + 1) + ": " + std::to_string(contacts[i] - shared[i]) +
                         " contacts that are not cell neighbours");
        return result;
    }
    std::fclose(probe);
    result.cells_checked = true;

    // cells.csv: rows grouped by cell, then by face (edge).
    std::vector<std::vector<std::uint32_t>> neighbours(n);
    std::vector<std::uint8_t> seen(n, 0);
    {
        io::detail::LineReader in(cells_csv);
        std::string_view line, fields[8];
        const char* header = dim == 2 ? "id,edge,neighbour,x,y" : "id,face,neighbour,x,y,z";
        if (!in.next(line) || line != header) {
            fail.add(cells_csv + ": header is not '" + std::string(header) + "'");
            return result;
        }
        const std::size_t width = dim == 2 ? 5 : 6;
        std::vector<Face> faces;
        std::size_t cell = n;  // none yet
        std::uint64_t face_no = 0;
        auto finish = [&] {
            if (cell >= n) return;
            double c[3] = {0.0, 0.0, 0.0};
            p.centre(cell, c);
            const double m = check_cell(cell, faces, dim, c, rmax, neighbours, fail);
            if (!(std::abs(m - measure[cell]) <= 1e-9 * std::max(measure[cell], rmax * rmax)))
                fail.add("cell " + std::to_string(cell + 1) + ": its vertices give " + text_10g(m) + ", voronoi.csv " +
                         text_10g(measure[cell]));
            faces.clear();
        };
        while (in.next(line)) {
            std::size_t i = 0, j = 0;
            std::uint64_t k = 0;
            std::array<double, 3> v{0.0, 0.0, 0.0};
            bool ok = io::detail::split_fields(line, fields, width) == width && particle(fields[0], i) &&
                      io::detail::parse_uint(fields[1], k);
            for (std::size_t a = 0; ok && a < static_cast<std::size_t>(dim); ++a) ok = io::detail::parse_double(fields[3 + a], v[a]);
            long long neighbour = -1;
            if (ok && particle(fields[2], j)) neighbour = static_cast<long long>(j);
            if (!ok) {
                fail.add(cells_csv + " line " + std::to_string(in.line_number()) + ": malformed row");
                continue;
            }
            if (i != cell) {
                finish();
                if (seen[i]) fail.add(cells_csv + ": the rows of cell " + std::string(fields[0]) + " are not together");
                seen[i] = 1;
                cell = i;
                face_no = 0;
            }
            // A new face at a new face number, and at the first row of a cell
            // whatever its number (a file may start a cell at face 0).
            if (dim == 2 || faces.empty() || k != face_no) faces.push_back({neighbour, {}});
            face_no = k;
            faces.back().vertices.push_back(v);
        }
        finish();
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!seen[i]) fail.add("cell " + std::to_string(i + 1) + ": not in cells.csv");
        std::sort(neighbours[i].begin(), neighbours[i].end());
    }
    auto has = [&](std::uint32_t a, std::uint32_t b) {
        return std::binary_search(neighbours[a].begin(), neighbours[a].end(), b);
    };
    for (const Edge& e : g.edges()) {
        if (e.row >= n) continue;
        if (!has(e.row, e.col) || !has(e.col, e.row))
            fail.add("contact " + std::to_string(e.col + 1) + "-" + std::to_string(e.row + 1) +
                     ": the cells share no face");
    }
    return result;
}

}  // namespace pourpack
