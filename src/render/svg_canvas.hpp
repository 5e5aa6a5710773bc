// The canvas of SVG pictures, written by hand so that every disc is one
// <circle> and every wall one <line class="wall"> (cairo's SVG surface would
// turn them into anonymous paths). Coordinates have 3 decimals (1/1000 px).
#pragma once

#include <string>

#include "canvas.hpp"

namespace pourpack::render::detail {

class SvgCanvas final : public Canvas {
public:
    SvgCanvas(int width, int height);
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

    /// Closes the document and hands it over.
    std::string finish();

private:
    void num(double v);
    void attr(const char* name, double v);
    void colour(Colour c);

    std::string out_;
    bool have_gradient_ = false;
};

}  // namespace pourpack::render::detail
