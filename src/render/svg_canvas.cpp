#include "svg_canvas.hpp"

#include <charconv>
#include <cmath>

#include "cairo_canvas.hpp"

namespace pourpack::render::detail {

SvgCanvas::SvgCanvas(int width, int height) {
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + std::to_string(width) +
            "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
            std::to_string(height) + "\">\n";
}

std::string SvgCanvas::finish() {
    out_ += "</svg>\n";
    return std::move(out_);
}

void SvgCanvas::num(double v) {
    char buf[40];
    if (std::abs(v) < 5e-4) v = 0.0;  // no "-0"
    auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    char* end = res.ptr;
    while (end[-1] == '0') --end;  // "12.500" -> "12.5", "3.000" -> "3"
    if (end[-1] == '.') --end;
    out_.append(buf, end);
}

void SvgCanvas::attr(const char* name, double v) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    num(v);
    out_ += '"';
}

void SvgCanvas::colour(Colour c) {
    static constexpr char hex[] = "0123456789abcdef";
    out_ += '#';
    for (int shift = 20; shift >= 0; shift -= 4) out_ += hex[(c >> shift) & 0xF];
}

void SvgCanvas::fill_rect(double x, double y, double w, double h, Colour fill) {
    out_ += "<rect";
    attr("x", x);
    attr("y", y);
    attr("width", w);
    attr("height", h);
    out_ += " fill=\"";
    colour(fill);
    out_ += "\"/>\n";
}

void SvgCanvas::stroke_rect(double x, double y, double w, double h, double width, Colour c) {
    out_ += "<rect";
    attr("x", x);
    attr("y", y);
    attr("width", w);
    attr("height", h);
    out_ += " fill=\"none\" stroke=\"";
    colour(c);
    out_ += '"';
    attr("stroke-width", width);
    out_ += "/>\n";
}

void SvgCanvas::line(double x0, double y0, double x1, double y1, double width, Colour c) {
    out_ += "<line";
    attr("x1", x0);
    attr("y1", y0);
    attr("x2", x1);
    attr("y2", y1);
    out_ += " stroke=\"";
    colour(c);
    out_ += '"';
    attr("stroke-width", width);
    out_ += "/>\n";
}

void SvgCanvas::ring(double cx, double cy, double r, double width, Colour c) {
    out_ += "<circle class=\"overlap\"";
    attr("cx", cx);
    attr("cy", cy);
    attr("r", r);
    out_ += " fill=\"none\" stroke=\"";
    colour(c);
    out_ += '"';
    attr("stroke-width", width);
    out_ += "/>\n";
}

void SvgCanvas::wall(double x0, double y0, double x1, double y1, double width, const char* name) {
    out_ += "<line class=\"wall\" id=\"";
    out_ += name;
    out_ += '"';
    attr("x1", x0);
    attr("y1", y0);
    attr("x2", x1);
    attr("y2", y1);
    out_ += " stroke=\"";
    colour(kWallColour);
    out_ += '"';
    attr("stroke-width", width);
    out_ += "/>\n";
}

void SvgCanvas::wall_circle(double cx, double cy, double r, double width, const char* name) {
    out_ += "<circle class=\"wall\" id=\"";
    out_ += name;
    out_ += '"';
    attr("cx", cx);
    attr("cy", cy);
    attr("r", r);
    out_ += " fill=\"none\" stroke=\"";
    colour(kWallColour);
    out_ += '"';
    attr("stroke-width", width);
    out_ += "/>\n";
}

void SvgCanvas::colour_bar(double x, double y, double w, double h) {
    if (!have_gradient_) {
        out_ += "<defs><linearGradient id=\"colour-map\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">\n";
        for (int k = 0; k <= 16; ++k) {
            out_ += "<stop offset=\"";
            num(k / 16.0);
            out_ += "\" stop-color=\"";
            colour(colour_map(k / 16.0));
            out_ += "\"/>\n";
        }
        out_ += "</linearGradient></defs>\n";
        have_gradient_ = true;
    }
    out_ += "<rect";
    attr("x", x);
    attr("y", y);
    attr("width", w);
    attr("height", h);
    out_ += " fill=\"url(#colour-map)\"/>\n";
}

void SvgCanvas::text(double x, double y, std::string_view s, double size, Align align, Colour c) {
    out_ += "<text";
    attr("x", x);
    attr("y", y);
    attr("font-size", size);
    out_ += " font-family=\"sans-serif\"";
    if (align == Align::Centre) out_ += " text-anchor=\"middle\"";
    if (align == Align::Right) out_ += " text-anchor=\"end\"";
    out_ += " fill=\"";
    colour(c);
    out_ += "\">";
    for (char ch : s) {
        switch (ch) {
            case '<': out_ += "&lt;"; break;
            case '>': out_ += "&gt;"; break;
            case '&': out_ += "&amp;"; break;
            default: out_ += ch;
        }
    }
    out_ += "</text>\n";
}

double SvgCanvas::text_width(std::string_view s, double size) { return toy_text_width(s, size); }

void SvgCanvas::discs(const DiscLayer& d) {
    const Packing& p = d.packing;
    const ImageLayout& l = d.layout;
    out_.reserve(out_.size() + d.count * 64);
    out_ += "<g id=\"discs\"";
    if (d.outline_width > 0.0) {
        out_ += " stroke=\"#000000\" stroke-opacity=\"0.45\"";
        attr("stroke-width", d.outline_width);
    }
    out_ += ">\n";
    for (std::size_t i = 0; i < d.count; ++i) {
        out_ += "<circle";
        attr("cx", l.px(p.x[i]));
        attr("cy", l.py(p.y[i]));
        attr("r", p.r[i] * l.scale);
        out_ += " fill=\"";
        colour(d.colours[i]);
        out_ += "\"/>\n";
    }
    out_ += "</g>\n";
}

void SvgCanvas::contacts(const ContactLayer& c) {
    out_ += "<g id=\"contacts\" stroke=\"";
    colour(c.colour);
    out_ += '"';
    if (c.alpha < 1.0) attr("stroke-opacity", c.alpha);
    attr("stroke-width", c.width);
    out_ += " stroke-linecap=\"round\">\n";
    for_each_contact_segment(c, [&](double x0, double y0, double x1, double y1) {
        out_ += "<line";
        attr("x1", x0);
        attr("y1", y0);
        attr("x2", x1);
        attr("y2", y1);
        out_ += "/>\n";
    });
    out_ += "</g>\n";
}

}  // namespace pourpack::render::detail
