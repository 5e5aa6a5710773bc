// The picture of a packing (issue 4): the box, its discs and their contact
// network, as PNG, SVG or PDF.
//
// Backends. PNG and PDF are drawn with cairo; in a PNG the discs and contacts
// are painted straight into cairo's image buffer (src/render/raster.hpp), since
// cairo's own fills cost microseconds per disc. SVG is written by hand: cairo's
// SVG surface turns every disc into a path, while pourpack's SVG holds exactly
// one <circle> per disc (in placement order, inside <g id="discs">), one <line
// class="wall"> per wall (floor, left, right, and the lid when the box has
// one), one <line> per contact inside <g id="contacts">, and the legend made of
// <rect>, <line> and <text> only, so it stays vector, exact and countable.
//
// Image size (PNG in pixels, PDF in points, SVG in user units). Let L be the
// box width, H_eff its height (the lid, or for an open box the highest disc top;
// L when the open box is empty) and M = max(L, H_eff). The scale s (pixels per
// length unit) is
//   --scale S:      s = S;
//   --width-px W:   s = (W - 32) / L  when that gives s * M <= 1024,
//                   s = W / (L + M / 32)  otherwise;
//   neither:        s = 1024 / M  (a 512 x 512 packing: 1056 x 1056 plus the legend).
// Margins, lines and text grow with big pictures: u = max(1, s * M / 1024);
// the margin around the box is m = 16 u and the legend band below it
// b = round(64 u) (0 without a legend, i.e. with Coloring::None or
// legend = false). Then
//   width  = round(L * s + 2 m)          (= W exactly with --width-px W),
//   height = round(H_eff * s + 2 m) + b.
// Each side must stay within 1..32767 (cairo's limit), else InputError.
//
// Drawing. Discs are filled with their colour and outlined thinly (black at
// 45 % opacity, max(0.4, 0.06 * smallest radius) px wide, at most u px; no
// outline below 1.5 px radius, where it would swallow the fill). Walls are
// dark grey bands of 3 u px just outside the box, so that they never cover a
// disc. With contacts, a segment joins the centres of every touching pair, and
// a disc touching a wall gets a segment from its centre to the foot of the
// perpendicular on the wall. The pixel at the centre of a disc of radius
// >= 2 px (without contacts) has exactly the disc's colour.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/render/colour.hpp"
#include "pourpack/render/format.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::render {

struct RenderOptions {
    Coloring coloring = Coloring::None;
    bool contacts = false;  ///< draw the contact network
    double scale = 0.0;     ///< pixels per length unit; 0: see the size rule
    int width_px = 0;       ///< image width; 0: from the scale. Not with scale.
    bool legend = true;     ///< legend or colour bar below the box
    /// The colour scale of Coloring::Radius: [radius_lo, radius_hi] (the
    /// requested Rmin, Rmax); when not both > 0, the packing's own range.
    double radius_lo = 0.0, radius_hi = 0.0;
    /// Paths drawn over the discs (falls as vertical lines from the top of
    /// the picture, rolls as arcs around their pivots), in kTraceColour.
    std::vector<DiscTrace> traces;
    /// Pairs of discs marked as overlapping (0-based; a packing from
    /// elsewhere, DefectReport::overlapping): each disc ringed and the pair's
    /// centres joined in kOverlapColour, over everything.
    std::vector<std::array<std::size_t, 2>> overlaps;
};

inline constexpr Colour kTraceColour = 0xD62728;
inline constexpr Colour kOverlapColour = 0xFF0000;

/// Where everything goes (the size rule above).
struct ImageLayout {
    double scale = 1.0;       ///< pixels per length unit
    double ui = 1.0;          ///< u: scale of margins, lines and text
    double margin = 16.0;     ///< m, pixels
    double box_width = 0.0;   ///< L
    double box_height = 0.0;  ///< H_eff
    int legend_height = 0;    ///< b, pixels
    int width = 0, height = 0;
    /// A slice of a cylindrical container (spheres.hpp): the wall where the
    /// plane cuts it, drawn in place of the box's walls: a circle (a
    /// horizontal slice: radius cut_radius about (cut_a, cut_b), no floor or
    /// lid), or the vertical walls x = cut_a and x = cut_b (a vertical slice,
    /// with its floor and lid; no side wall when the plane misses the
    /// cylinder: Missed).
    enum class CylinderCut { None, Circle, Lines, Missed };
    CylinderCut cylinder_cut = CylinderCut::None;
    double cut_a = 0.0, cut_b = 0.0, cut_radius = 0.0;

    double px(double x) const noexcept { return margin + x * scale; }
    double py(double y) const noexcept { return margin + (box_height - y) * scale; }
};

/// The layout of a picture of `packing` (InputError on a bad scale or width,
/// or a picture too big).
ImageLayout image_layout(const Packing& packing, const RenderOptions& options);

/// The picture, encoded in `format`. `graph` is needed for contacts and for
/// the coordination and cluster colourings (it may be empty otherwise).
std::string render_image(const Packing& packing, const ContactGraph& graph, const RenderOptions& options,
                         ImageFormat format);
/// render_image to a file (format from the extension), written under a
/// temporary name and renamed.
void write_image(const Packing& packing, const ContactGraph& graph, const RenderOptions& options,
                 const std::string& path);

}  // namespace pourpack::render
