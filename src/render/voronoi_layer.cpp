// The picture of a Laguerre tessellation (render/voronoi.hpp), drawn with
// cairo on the surface of encode.hpp: cells filled by colour and outlined,
// particles outlined over them, a legend below. Spheres: the polygons a plane
// cuts from the cells (each face's edges crossing the plane give the
// polygon's vertices, sorted by angle around their centroid: the cut of a
// convex cell is convex) and the circles it cuts from the spheres.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "encode.hpp"
#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/render/colour.hpp"
#include "pourpack/render/voronoi.hpp"
#include "io/number_text.hpp"

namespace pourpack::render {

namespace {

using Polygon = std::vector<std::array<double, 2>>;

// The plane's two in-plane axes (the picture's x and y).
std::array<int, 2> plane_axes(int dim, int slice_axis) {
    if (dim == 2) return {0, 1};
    if (slice_axis == 2) return {0, 1};
    if (slice_axis == 1) return {0, 2};
    return {1, 2};
}

Polygon cell_polygon_2d(const VoronoiCells& c, std::size_t i) {
    Polygon poly;
    for (std::size_t f = c.cell_faces[i]; f < c.cell_faces[i + 1]; ++f) {
        const std::size_t v = c.face_vertices[f];
        poly.push_back({c.vertices[2 * v], c.vertices[2 * v + 1]});
    }
    return poly;
}

Polygon cell_slice_3d(const VoronoiCells& c, std::size_t i, int axis, double at, std::array<int, 2> uv) {
    Polygon pts;
    for (std::size_t f = c.cell_faces[i]; f < c.cell_faces[i + 1]; ++f) {
        const std::size_t b = c.face_vertices[f], e = c.face_vertices[f + 1];
        for (std::size_t k = b; k < e; ++k) {
            const double* p = &c.vertices[3 * k];
            const double* q = &c.vertices[3 * (k + 1 < e ? k + 1 : b)];
            const double dp = p[axis] - at, dq = q[axis] - at;
            if ((dp < 0.0) == (dq < 0.0)) continue;
            const double t = dp / (dp - dq);
            pts.push_back({p[uv[0]] + t * (q[uv[0]] - p[uv[0]]), p[uv[1]] + t * (q[uv[1]] - p[uv[1]])});
        }
    }
    if (pts.size() < 3) return {};
    double cx = 0.0, cy = 0.0;
    for (const auto& p : pts) {
        cx += p[0];
        cy += p[1];
    }
    cx /= static_cast<double>(pts.size());
    cy /= static_cast<double>(pts.size());
    std::sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) {
        return std::atan2(a[1] - cy, a[0] - cx) < std::atan2(b[1] - cy, b[0] - cx);
    });
    return pts;
}

using pourpack::detail::printf_text;

}  // namespace

std::string render_voronoi_image(const Packing& p, const VoronoiResult& r, const VoronoiImageOptions& o,
                                 ImageFormat format) {
    const int dim = p.dimension();
    const VoronoiCells& cells = r.cells;
    if (cells.cell_faces.size() != r.n + 1 || cells.face_vertices.empty())
        throw InputError("render --voronoi: the tessellation kept no cells");
    if (o.width_px < 200 || o.width_px > 32767)
        throw InputError("--width-px: '" + std::to_string(o.width_px) + "' is not in 200..32767");
    const std::array<int, 2> uv = plane_axes(dim, o.slice_axis);
    auto extent = [&](int axis) { return axis == dim - 1 ? r.height : axis == 0 ? r.width : r.depth; };
    if (dim == 3 && !(o.slice_at >= 0.0 && o.slice_at <= extent(o.slice_axis)))
        throw InputError("--slice: " + printf_text("%g", o.slice_at) + " is outside the box [0, " +
                         printf_text("%g", extent(o.slice_axis)) + "]");
    const double W = extent(uv[0]), H = extent(uv[1]);
    const double margin = 16.0, s = (o.width_px - 2 * margin) / W;
    const int band = o.legend ? 64 : 0;
    const int width = o.width_px, height = static_cast<int>(std::lround(H * s + 2 * margin)) + band;
    if (height < 1 || height > 32767) throw InputError("render --voronoi: the picture would be " + std::to_string(height) + " px tall");
    auto X = [&](double x) { return margin + x * s; };
    auto Y = [&](double y) { return margin + (H - y) * s; };

    // The value of each cell and its colour.
    std::vector<double> value(r.n);
    for (std::size_t i = 0; i < r.n; ++i)
        value[i] = o.by_neighbours ? static_cast<double>(r.neighbours[i]) : r.local_packing_fraction[i];
    double lo = *std::min_element(value.begin(), value.end()), hi = *std::max_element(value.begin(), value.end());
    if (!(hi > lo)) hi = lo + 1.0;
    auto colour_of = [&](double v) { return colour_map((v - lo) / (hi - lo)); };

    detail::EncodedSurface surface(format, width, height);
    detail::ContextPtr ctx(cairo_create(surface.surface()));
    cairo_t* cr = ctx.get();
    detail::set_colour(cr, kBackground);
    cairo_paint(cr);
    cairo_save(cr);
    cairo_rectangle(cr, X(0), Y(H), W * s, H * s);
    cairo_clip(cr);
    // Periodic axes in the picture: cells (and circles) near a seam are drawn
    // again one period over, the clip keeps the box.
    const bool wrap_u = p.box.wraps(uv[0]), wrap_v = p.box.wraps(uv[1]);
    auto each_shift = [&](auto&& f) {
        for (int a = wrap_u ? -1 : 0; a <= (wrap_u ? 1 : 0); ++a)
            for (int b = wrap_v ? -1 : 0; b <= (wrap_v ? 1 : 0); ++b) f(a * W, b * H);
    };
    const double line = std::max(0.5, std::min(1.5, 0.04 * p.min_radius() * s));
    for (std::size_t i = 0; i < r.n; ++i) {
        const Polygon poly = dim == 2 ? cell_polygon_2d(cells, i) : cell_slice_3d(cells, i, o.slice_axis, o.slice_at, uv);
        if (poly.size() < 3) continue;
        each_shift([&](double du, double dv) {
            cairo_new_path(cr);
            for (const auto& v : poly) cairo_line_to(cr, X(v[0] + du), Y(v[1] + dv));
            cairo_close_path(cr);
            detail::set_colour(cr, colour_of(value[i]));
            cairo_fill_preserve(cr);
            detail::set_colour(cr, 0x202020, 0.85);
            cairo_set_line_width(cr, line);
            cairo_stroke(cr);
        });
    }
    // The particles: circles (spheres: the circles the plane cuts).
    detail::set_colour(cr, 0xFFFFFF, 0.9);
    cairo_set_line_width(cr, line);
    for (std::size_t i = 0; i < p.size(); ++i) {
        double c[3];
        p.centre(i, c);
        double rad = p.r[i];
        if (dim == 3) {
            const double d = c[o.slice_axis] - o.slice_at;
            if (std::abs(d) >= rad) continue;
            rad = std::sqrt(rad * rad - d * d);
        }
        each_shift([&](double du, double dv) {
            cairo_new_path(cr);
            cairo_arc(cr, X(c[uv[0]] + du), Y(c[uv[1]] + dv), rad * s, 0.0, 2 * M_PI);
            cairo_stroke(cr);
        });
    }
    cairo_restore(cr);
    // The box: walls dark, periodic sides dashed.
    cairo_set_line_width(cr, 2.0);
    const double dash[] = {6.0, 4.0};
    auto side = [&](double x0, double y0, double x1, double y1, bool periodic) {
        detail::set_colour(cr, kWallColour);
        cairo_set_dash(cr, dash, periodic ? 2 : 0, 0.0);
        cairo_move_to(cr, x0, y0);
        cairo_line_to(cr, x1, y1);
        cairo_stroke(cr);
    };
    side(X(0), Y(0), X(W), Y(0), wrap_v);
    side(X(0), Y(H), X(W), Y(H), wrap_v);
    side(X(0), Y(0), X(0), Y(H), wrap_u);
    side(X(W), Y(0), X(W), Y(H), wrap_u);
    cairo_set_dash(cr, dash, 0, 0.0);

    if (o.legend) {
        const double y0 = H * s + 2 * margin + 8, bar_h = 16, x0 = margin + 170, bar_w = width - x0 - margin - 10;
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, 12);
        detail::set_colour(cr, 0x000000);
        cairo_move_to(cr, margin, y0 + 13);
        const std::string title = o.by_neighbours ? "cell neighbours" : "local packing fraction";
        cairo_show_text(cr, title.c_str());
        if (o.by_neighbours) {
            const int k0 = static_cast<int>(lo), k1 = static_cast<int>(std::lround(hi));
            const double w = bar_w / std::max(1, k1 - k0 + 1);
            for (int k = k0; k <= k1; ++k) {
                const double x = x0 + (k - k0) * w;
                detail::set_colour(cr, colour_of(k));
                cairo_rectangle(cr, x, y0, w - 2, bar_h);
                cairo_fill(cr);
                detail::set_colour(cr, 0x000000);
                cairo_move_to(cr, x + w / 2 - 4, y0 + bar_h + 14);
                cairo_show_text(cr, std::to_string(k).c_str());
            }
        } else {
            // One gradient (no seams between strips), stops along the map.
            cairo_pattern_t* g = cairo_pattern_create_linear(x0, 0.0, x0 + bar_w, 0.0);
            for (int k = 0; k <= 32; ++k) {
                const Colour c = colour_map(k / 32.0);
                cairo_pattern_add_color_stop_rgb(g, k / 32.0, ((c >> 16) & 0xFF) / 255.0, ((c >> 8) & 0xFF) / 255.0,
                                                 (c & 0xFF) / 255.0);
            }
            cairo_set_source(cr, g);
            cairo_rectangle(cr, x0, y0, bar_w, bar_h);
            cairo_fill(cr);
            cairo_pattern_destroy(g);
            detail::set_colour(cr, 0x000000);
            for (int k = 0; k <= 4; ++k) {
                const double t = k / 4.0;
                const std::string label = printf_text("%.3f", lo + t * (hi - lo));
                cairo_move_to(cr, x0 + t * bar_w - (k == 4 ? 30 : k == 0 ? 0 : 15), y0 + bar_h + 14);
                cairo_show_text(cr, label.c_str());
            }
        }
        if (dim == 3) {
            const char axes[] = {'x', 'y', 'z'};
            const std::string label = std::string("slice ") + axes[o.slice_axis] + " = " + printf_text("%g", o.slice_at);
            detail::set_colour(cr, 0x000000);
            cairo_move_to(cr, margin, y0 + bar_h + 14);
            cairo_show_text(cr, label.c_str());
        }
    }
    ctx.reset();
    return surface.finish();
}

void write_voronoi_image(const Packing& packing, const VoronoiResult& result, const VoronoiImageOptions& options,
                         const std::string& path) {
    const ImageFormat format = image_format(path);
    io::write_text_file(path, render_voronoi_image(packing, result, options, format));
}

VoronoiHistograms voronoi_histograms(const VoronoiResult& r) {
    VoronoiHistograms h;
    h.dimension = r.dimension;
    h.neighbours = r.neighbour_stats.histogram;
    h.neighbours_mean = r.neighbour_stats.mean;
    h.edges = r.fraction.edges;
    h.counts = r.fraction.counts;
    h.fraction_mean = r.fraction.mean;
    return h;
}

Figure voronoi_figure(const VoronoiHistograms& h) {
    std::size_t total = 0;
    for (const auto& [k, c] : h.neighbours) total += c;
    if (total == 0) throw InputError("plot --what voronoi: no interior particles (a smaller --zone?)");
    Figure fig;
    fig.title = std::string("Laguerre cells of the interior ") + (h.dimension == 3 ? "spheres" : "discs") + " (" +
                std::to_string(total) + ")";
    PlotPanel nb;
    nb.title = "neighbour count";
    nb.x_label = std::string("neighbours (cells sharing ") + (h.dimension == 3 ? "a face" : "an edge") + ")";
    nb.y_label = "fraction";
    nb.integer_x = true;
    for (const auto& [k, c] : h.neighbours)
        nb.bars.push_back({k - 0.4, k + 0.4, static_cast<double>(c) / static_cast<double>(total), 0.0});
    nb.guides.push_back({true, h.neighbours_mean, "mean " + printf_text("%.3f", h.neighbours_mean)});
    if (h.dimension == 2) nb.guides.push_back({true, 6.0, "6 (Euler)"});
    PlotPanel phi;
    phi.title = "local packing fraction";
    phi.x_label = "particle " + std::string(h.dimension == 3 ? "volume" : "area") + " / cell " +
                  (h.dimension == 3 ? "volume" : "area");
    phi.y_label = "fraction";
    // Only the occupied range of the bins.
    std::size_t first = h.counts.size(), last = 0;
    for (std::size_t k = 0; k < h.counts.size(); ++k)
        if (h.counts[k]) {
            first = std::min(first, k);
            last = k;
        }
    for (std::size_t k = first; k <= last && k < h.counts.size(); ++k)
        phi.bars.push_back({h.edges[k], h.edges[k + 1], static_cast<double>(h.counts[k]) / static_cast<double>(total), 0.0});
    phi.guides.push_back({true, h.fraction_mean, "mean " + printf_text("%.4f", h.fraction_mean)});
    fig.panels = {nb, phi};
    return fig;
}

}  // namespace pourpack::render
