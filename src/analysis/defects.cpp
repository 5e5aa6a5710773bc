#include "pourpack/defects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pourpack/contacts.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

DefectReport find_defects(const Packing& p, const DefectOptions& options) {
    const int dim = p.dimension();
    if (dim != 2 && dim != 3) throw InputError("defects: dimension must be 2 or 3, got " + std::to_string(dim));
    DefectReport rep;
    rep.particles = p.size();
    rep.dimension = dim;
    if (p.size() == 0) return rep;
    const double tol = options.tolerance * p.max_radius();
    rep.tolerance = tol;
    const Container& box = p.box;

    // Every pair within rho_i + rho_j (no gap) is a contact of the graph: the
    // overlapping ones are among them (one neighbour search for the project).
    const ContactGraph touching = ContactGraph::build(p, 0.0, options.neck);
    const std::size_t n = p.size();
    for (const Edge& e : touching.edges()) {
        if (e.row >= n) continue;  // a wall
        double d2 = 0.0;
        for (int a = 0; a < dim; ++a) {
            const std::vector<double>& c = p.coord(a);
            const double d = box.min_image(a, c[e.row] - c[e.col]);
            d2 += d * d;
        }
        const double d = std::sqrt(d2);
        const double reach = contact_radius(p.r[e.row], options.neck) + contact_radius(p.r[e.col], options.neck);
        const double depth = reach - d;
        if (!(depth > tol)) continue;
        if (rep.overlapping_pairs == 0 || depth > rep.worst_overlap) {
            rep.worst_overlap = depth;
            rep.worst_pair[0] = e.col;
            rep.worst_pair[1] = e.row;
        }
        ++rep.overlapping_pairs;
        rep.overlapping.push_back({e.col, e.row});
        if (d2 == 0.0) {
            if (rep.coincident_pairs == 0) {
                rep.first_coincident[0] = e.col;
                rep.first_coincident[1] = e.row;
            }
            ++rep.coincident_pairs;
        }
    }

    double c[3];
    for (std::size_t i = 0; i < n; ++i) {
        p.centre(i, c);
        double worst = 0.0;
        std::string wall;
        for (int a = 0; a < dim; ++a) {
            if (!box.wraps(a)) continue;
            const double L = box.extent(a);
            if (c[a] >= 0.0 && c[a] < L) continue;
            const double past = c[a] < 0.0 ? -c[a] : c[a] - L;
            if (wall.empty() || past > worst) {
                worst = past;
                wall = std::string("periodic ") + "xyz"[a] + " boundary";
            }
        }
        for (Wall w : box.walls()) {
            if (box.wraps(wall_axis(w, dim))) continue;
            const double past = -box.gap(w, c, p.r[i]);  // the lid of an open box: -inf
            if (past > tol && past > worst) {
                worst = past;
                wall = std::string(wall_name(w)) + " wall";
            }
        }
        if (wall.empty()) continue;
        if (rep.outside == 0 || worst > rep.worst_outside) {
            rep.worst_outside = worst;
            rep.worst_outside_particle = i;
            rep.worst_outside_wall = wall;
        }
        ++rep.outside;
    }
    return rep;
}

std::string describe(const DefectReport& r, const std::vector<std::uint64_t>& ids) {
    auto id = [&](std::size_t i) { return std::to_string(i < ids.size() ? ids[i] : i + 1); };
    auto num = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v);
        return std::string(buf);
    };
    const char* noun = r.dimension == 3 ? "spheres" : "discs";
    std::string s;
    if (r.overlapping_pairs == 0) {
        s = "no overlapping pairs";
    } else {
        s = std::to_string(r.overlapping_pairs) + (r.overlapping_pairs == 1 ? " overlapping pair" : " overlapping pairs") +
            " (worst " + num(r.worst_overlap) + " between " + noun + " " + id(r.worst_pair[0]) + " and " +
            id(r.worst_pair[1]) + ")";
    }
    if (r.coincident_pairs == 0)
        s += ", no coincident centres";
    else
        s += ", " + std::to_string(r.coincident_pairs) + (r.coincident_pairs == 1 ? " pair" : " pairs") +
             " with coincident centres (first " + id(r.first_coincident[0]) + " and " + id(r.first_coincident[1]) + ")";
    if (r.outside == 0)
        s += std::string(", no ") + noun + " outside the box";
    else
        s += ", " + std::to_string(r.outside) + " " + (r.outside == 1 ? (r.dimension == 3 ? "sphere" : "disc") : noun) +
             " outside the box (worst " + id(r.worst_outside_particle) + ", " + num(r.worst_outside) + " past the " +
             r.worst_outside_wall + ")";
    return s;
}

}  // namespace pourpack
