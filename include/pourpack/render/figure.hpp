// Figures: panels of bars, series with error bars and dashed guides, stacked
// top to bottom on linear or logarithmic x axes, drawn with cairo as PNG, SVG
// or PDF. The plots of the analysis (plots.hpp) are figures; the drawing
// knows nothing of packings.
#pragma once

#include <string>
#include <vector>

#include "pourpack/render/colour.hpp"
#include "pourpack/render/format.hpp"

namespace pourpack::render {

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
    /// A logarithmic x axis: decade ticks 1, 10, 100, ... (labelled) with
    /// minor ticks at 2..9 times each (1-2-5 labels when the range spans less
    /// than two decades); only x > 0 is drawn (bars, points and vertical
    /// guides at x <= 0 are left out, and a series' line breaks there).
    bool log_x = false;
};

struct Figure {
    std::string title;
    std::vector<PlotPanel> panels;  ///< stacked top to bottom
    bool share_x = false;           ///< every panel gets the x range of all of them
};

struct PlotRect {
    double x = 0.0, y = 0.0, w = 0.0, h = 0.0;  ///< pixels, y down
};

struct PanelGeometry {
    PlotRect area;                                          ///< the plotting area inside the axes
    double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;  ///< data range of the area
    std::vector<PlotRect> bars;                             ///< one per PlotPanel::bars, in order
    bool log_x = false;  ///< x maps as log10(x) between log10(x_lo) and log10(x_hi)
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
