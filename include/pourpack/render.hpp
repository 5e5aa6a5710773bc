// Pictures of a packing (issue 4): the box, its discs, their contact network
// and the filling process, as PNG, SVG or PDF; and plots of the analysis
// (coordination histogram, wall profiles, radius histogram).
//
// Backends. PNG and PDF are drawn with cairo; in a PNG the discs and contacts
// are painted straight into cairo's image buffer (src/render/raster.hpp), since
// cairo's own fills cost microseconds per disc. SVG is written by hand: cairo's
// SVG surface turns every disc into a path, while pourpack's SVG holds exactly
// one <circle> per disc (in placement order, inside <g id="discs">), one <line
// class="wall"> per wall (floor, left, right, and the lid when the box has
// one), one <line> per contact inside <g id="contacts">, and the legend made of
// <rect>, <line> and <text> only, so it stays vector, exact and countable.
// Plots are drawn with cairo for every format.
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

#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "pourpack/contacts.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/packing.hpp"
#include "pourpack/trace.hpp"

namespace pourpack::render {

/// A colour as 0xRRGGBB.
using Colour = std::uint32_t;

inline constexpr Colour kBackground = 0xFFFFFF;
inline constexpr Colour kWallColour = 0x3A3A3A;
inline constexpr Colour kPlainDisc = 0xA6C8E0;  ///< Coloring::None

// ------------------------------------------------------------------ colouring

enum class Coloring {
    None,          ///< one colour for every disc
    Radius,        ///< continuous map over [Rmin, Rmax], with a colour bar
    Coordination,  ///< disc-disc contacts: blue below 4, yellow at 4, red above
    Order,         ///< placement index 1..n (the filling history), colour bar
    Cluster,       ///< connected component of the disc-disc contact graph
};

/// "none", "radius", "coordination", "order", "cluster"; otherwise
/// InputError("--color: 'X' is not one of none|radius|coordination|order|cluster").
Coloring parse_coloring(std::string_view name);
const char* coloring_name(Coloring c) noexcept;

/// The continuous map (viridis-like, 9 stops interpolated linearly), t in
/// [0, 1], quantised to 256 levels.
Colour colour_map(double t) noexcept;
/// The coordination palette (f >= 8 share the last colour).
Colour coordination_colour(std::uint32_t f) noexcept;
/// The cluster palette: rank 0 is the largest cluster; isolated discs are grey.
Colour cluster_colour(std::uint32_t rank, std::size_t size) noexcept;

/// Connected components of the disc-disc contacts (wall contacts ignored):
/// per disc, the rank of its component by size, largest first (ties: the
/// component holding the smaller disc index first).
std::vector<std::uint32_t> contact_clusters(const ContactGraph& graph);

/// The colour of every disc, as drawn.
std::vector<Colour> disc_colours(const Packing& packing, const ContactGraph& graph, Coloring coloring);

// ------------------------------------------------------------------ pictures

enum class ImageFormat { Png, Svg, Pdf };
/// From the extension of `path` (.png, .svg, .pdf, any case), else
/// InputError naming the path.
ImageFormat image_format(std::string_view path);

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
};

inline constexpr Colour kTraceColour = 0xD62728;

/// Where everything goes (the size rule above).
struct ImageLayout {
    double scale = 1.0;       ///< pixels per length unit
    double ui = 1.0;          ///< u: scale of margins, lines and text
    double margin = 16.0;     ///< m, pixels
    double box_width = 0.0;   ///< L
    double box_height = 0.0;  ///< H_eff
    int legend_height = 0;    ///< b, pixels
    int width = 0, height = 0;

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

// ------------------------------------------------------------------ filling process

/// Discs shown in frame k of K (1-based): ceil(k * n / K).
std::size_t frame_discs(std::size_t n, int frames, int k) noexcept;

/// Receives one encoded file: its name inside the output folder and its bytes.
using FileSink = std::function<void(const std::string& name, const std::string& bytes)>;

/// The filling process: `frames` PNG snapshots "frame_01.png" ... (digits as
/// many as K needs) of the first frame_discs(n, K, k) discs, every one with the
/// full picture's layout and colour scales (order and radius keep their
/// colours from frame to frame; coordination and clusters are those of the
/// partial packing), then "contact_sheet.png": the K frames tiled in
/// ceil(sqrt K) columns, each captioned with its disc count, one legend below.
void render_frames(const Packing& packing, const ContactGraph& graph, const RenderOptions& options, int frames,
                   const FileSink& sink);

// ------------------------------------------------------------------ plots

enum class PlotKind { Coordination, Profile, Radius };
/// "coordination", "profile", "radius"; else InputError naming the value.
PlotKind parse_plot_kind(std::string_view name);

/// A histogram bar in data units; err > 0 draws an error bar of +-err.
struct PlotBar {
    double x0 = 0.0, x1 = 0.0, y = 0.0, err = 0.0;
};

/// Points (x, y) with optional +-err, joined by a line and/or marked.
struct PlotSeries {
    std::string label;
    std::vector<double> x, y, err;  ///< err empty or as long as y
    bool line = true;
    bool markers = true;
    Colour colour = 0xD1495B;
};

/// A dashed reference line: vertical at x = value, or horizontal at y = value.
struct PlotGuide {
    bool vertical = true;
    double value = 0.0;
    std::string label;
};

struct PlotPanel {
    std::string title, x_label, y_label;
    std::vector<PlotBar> bars;
    std::string bars_label;  ///< legend entry of the bars ("" for none)
    Colour bar_colour = 0x31688E;
    std::vector<PlotSeries> series;
    std::vector<PlotGuide> guides;
    bool integer_x = false;           ///< one tick per integer under the bars
    double x_min = 0.0, x_max = 0.0;  ///< fixed x range when x_max > x_min, else from the data
};

struct Figure {
    std::string title;
    std::vector<PlotPanel> panels;  ///< stacked top to bottom
    bool share_x = false;           ///< every panel gets the x range of all of them
};

/// The interior coordination histogram, as fractions of the discs counted:
/// one bar per entry of the histogram. `doc` is analysis.json (key
/// "coordination") or ensemble.json (key "coordination_histogram": pooled over
/// the runs, error bars of 1.96 binomial standard errors of each fraction).
Figure coordination_figure(const nlohmann::json& doc);
/// Packing fraction and mean coordination against the distance from the
/// nearest wall (two panels, one point per profile bin at its middle; the
/// coordination panel skips empty bins), with the interior values and the
/// boundary zone (zone * Rmax, from the top level or "parameters") as dashed
/// guides. Ensemble: means with their 95 % confidence intervals as error bars.
Figure profile_figure(const nlohmann::json& doc);
/// Histogram of the placed radii, with the counts the requested distribution
/// expects (n * (cdf(b) - cdf(a)) per bin, or n * fraction per radius of a
/// mono/mixture distribution). `requested` may be null (histogram only);
/// `description` is summary.json's distribution_description (for the title,
/// and for the radii of a mixture). `bins` 0: clamp(round(sqrt n), 5, 30).
/// `runs` > 1: the radii are pooled over that many packings, and each bar gets
/// a Poisson error bar of +-1.96 sqrt(count).
Figure radius_figure(const std::vector<double>& radii, const RadiusDistribution* requested,
                     const std::string& description, int bins = 0, std::size_t runs = 1);

struct PlotRect {
    double x = 0.0, y = 0.0, w = 0.0, h = 0.0;  ///< pixels, y down
};

struct PanelGeometry {
    PlotRect area;                                          ///< the plotting area inside the axes
    double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;  ///< data range of the area
    std::vector<PlotRect> bars;                             ///< one per PlotPanel::bars, in order
};

/// Default plot size: 900 px wide; each panel 0.55 of the width tall, plus a
/// 36 px title band when the figure has a title.
int figure_height(const Figure& figure, int width_px) noexcept;
/// Where draw_figure puts each panel and bar (the same code draws them).
std::vector<PanelGeometry> figure_geometry(const Figure& figure, int width_px, int height_px);
/// The figure encoded as PNG, SVG or PDF (InputError on a size outside
/// 200..32767 px); height 0: figure_height.
std::string render_figure(const Figure& figure, ImageFormat format, int width_px = 900, int height_px = 0);
void write_figure(const Figure& figure, const std::string& path, int width_px = 900, int height_px = 0);

}  // namespace pourpack::render
