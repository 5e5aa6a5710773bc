// What the picture of a packing is drawn on: cairo (PNG, PDF) or the
// hand-written SVG. The scene and the legend only talk to this interface, so
// both backends draw the same picture.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/image.hpp"

namespace pourpack::render::detail {

enum class Align { Left, Centre, Right };

/// The discs 0..count-1 of a packing, each filled with colours[i] and
/// outlined with black at 45 % opacity (no outline when outline_width is 0).
struct DiscLayer {
    const Packing& packing;
    std::size_t count;
    const std::vector<Colour>& colours;
    const ImageLayout& layout;
    double outline_width;
};

/// Segments between touching centres and from a centre to a wall.
struct ContactLayer {
    const Packing& packing;
    const ContactGraph& graph;  ///< over the packing's first graph.discs() discs
    const ImageLayout& layout;
    double width;
    Colour colour;
    double alpha;
};

class Canvas {
public:
    virtual ~Canvas() = default;
    virtual void fill_rect(double x, double y, double w, double h, Colour fill) = 0;
    virtual void stroke_rect(double x, double y, double w, double h, double width, Colour colour) = 0;
    virtual void line(double x0, double y0, double x1, double y1, double width, Colour colour) = 0;
    /// A circle's outline (centre, radius of the stroke's middle), in the SVG
    /// a <circle class="overlap">.
    virtual void ring(double cx, double cy, double r, double width, Colour colour) = 0;
    /// One wall of the box, named for the SVG (floor, left, right, lid).
    virtual void wall(double x0, double y0, double x1, double y1, double width, const char* name) = 0;
    /// A round wall (a slice of a cylinder), named for the SVG: the stroke's
    /// middle on the circle (cx, cy, r).
    virtual void wall_circle(double cx, double cy, double r, double width, const char* name) = 0;
    /// The continuous colour map, left (0) to right (1).
    virtual void colour_bar(double x, double y, double w, double h) = 0;
    /// Text with its baseline at y.
    virtual void text(double x, double y, std::string_view s, double size, Align align, Colour colour) = 0;
    virtual double text_width(std::string_view s, double size) = 0;
    virtual void discs(const DiscLayer& layer) = 0;
    virtual void contacts(const ContactLayer& layer) = 0;
};

/// The centre-to-centre segments of the contact layer, in pixels, passed one
/// at a time to `emit(x0, y0, x1, y1)`: shared by both backends. A pair
/// across the seam of a periodic box is two segments, each from a centre to
/// the other's image nearest it (they run out of the box; the scene masks
/// the margins).
template <class Emit>
void for_each_contact_segment(const ContactLayer& c, Emit&& emit) {
    const std::size_t n = c.graph.discs();
    const Packing& p = c.packing;
    const ImageLayout& l = c.layout;
    for (const Edge& e : c.graph.edges()) {
        const std::size_t j = e.col;
        const double x = p.x[j], y = p.y[j];
        double x1 = x, y1 = y;
        if (e.row < n) {
            x1 = p.x[e.row];
            y1 = p.y[e.row];
            const double dx = p.box.min_image(0, x1 - x);
            if (dx != x1 - x) {
                emit(l.px(x), l.py(y), l.px(x + dx), l.py(y1));
                emit(l.px(x1), l.py(y1), l.px(x1 - dx), l.py(y));
                continue;
            }
        } else {
            switch (c.graph.wall_of_node(e.row)) {
                case Wall::Floor: y1 = 0.0; break;
                case Wall::Left: x1 = 0.0; break;
                case Wall::Right: x1 = p.box.width; break;
                case Wall::Lid: y1 = p.box.has_lid() ? p.box.height : l.box_height; break;
                case Wall::Front:
                case Wall::Back: break;  // 3D only
            }
        }
        emit(l.px(x), l.py(y), l.px(x1), l.py(y1));
    }
}

}  // namespace pourpack::render::detail
