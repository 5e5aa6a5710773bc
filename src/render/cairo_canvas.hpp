// The canvas of PNG and PDF pictures: a cairo context (not owned).
#pragma once

#include <cairo.h>

#include "canvas.hpp"
#include "raster.hpp"

namespace pourpack::render::detail {

class CairoCanvas final : public Canvas {
public:
    explicit CairoCanvas(cairo_t* cr) : cr_(cr) {}
    void fill_rect(double x, double y, double w, double h, Colour fill) override;
    void stroke_rect(double x, double y, double w, double h, double width, Colour colour) override;
    void line(double x0, double y0, double x1, double y1, double width, Colour colour) override;
    void ring(double cx, double cy, double r, double width, Colour colour) override;
    void wall(double x0, double y0, double x1, double y1, double width, const char* name) override;
    void wall_circle(double cx, double cy, double r, double width, const char* name) override;
    void colour_bar(double x, double y, double w, double h) override;
    void text(double x, double y, std::string_view s, double size, Align align, Colour colour) override;
    double text_width(std::string_view s, double size) override;
    void discs(const DiscLayer& layer) override;
    void contacts(const ContactLayer& layer) override;

private:
    /// Whether discs and contacts are painted pixel by pixel (an image
    /// surface without rotation), and the map to its device pixels.
    bool raster_target(DeviceMap& map) const;

    cairo_t* cr_;
};

/// Width of `s` in cairo's toy sans-serif font at `size` (also used to lay
/// out the SVG, whose viewer draws the same font family).
double toy_text_width(cairo_t* cr, std::string_view s, double size);
/// The same on a private scratch surface.
double toy_text_width(std::string_view s, double size);

/// Selects the toy sans-serif font (bold or regular) at `size`.
void select_font(cairo_t* cr, double size, bool bold = false);

}  // namespace pourpack::render::detail
