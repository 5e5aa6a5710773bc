// The size rule of render.hpp: scale, margins, legend band, image size.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/render/image.hpp"
#include "io/number_text.hpp"

namespace pourpack::render {

namespace {

constexpr double kReference = 1024.0;  // default size of the box's longer side, px
constexpr double kMargin = 16.0;       // px at u = 1
constexpr double kLegend = 64.0;       // px at u = 1
constexpr int kMaxSide = 32767;        // cairo's image surfaces stop here

std::string lower_extension(std::string_view path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return "";
    std::string ext(path.substr(dot + 1));
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

ImageFormat image_format(std::string_view path) {
    const std::string ext = lower_extension(path);
    if (ext == "png") return ImageFormat::Png;
    if (ext == "svg") return ImageFormat::Svg;
    if (ext == "pdf") return ImageFormat::Pdf;
    throw InputError("--out: '" + std::string(path) + "' does not end in .png, .svg or .pdf");
}

ImageLayout image_layout(const Packing& packing, const RenderOptions& o) {
    if (o.scale != 0.0 && o.width_px != 0) throw InputError("--scale and --width-px exclude each other: give one");
    if (o.scale != 0.0 && !(o.scale > 0.0 && std::isfinite(o.scale)))
        throw InputError("--scale: '" + pourpack::detail::text_g(o.scale) + "' is not a positive number");
    if (o.width_px != 0 && o.width_px < 64)
        throw InputError("--width-px: '" + std::to_string(o.width_px) + "' is below 64");
    ImageLayout l;
    const double width = packing.box.width;
    double height = packing.box.has_lid() ? packing.box.height : packing.top();
    if (!(height > 0.0)) height = width;  // an empty open box: draw it square
    if (!(width > 0.0 && std::isfinite(width) && std::isfinite(height)))
        throw InputError("render: the box " + pourpack::detail::text_g(width) + " x " + pourpack::detail::text_g(height) + " cannot be drawn");
    l.box_width = width;
    l.box_height = height;
    const double longer = std::max(width, height);
    if (o.scale > 0.0) {
        l.scale = o.scale;
    } else if (o.width_px > 0) {
        const double w = o.width_px;
        l.scale = (w - 2.0 * kMargin) / width;
        // Margins grow with u = s * M / 1024 beyond 1024 px; solve
        // L s + 2 * 16 * s M / 1024 = W for s.
        if (l.scale * longer > kReference) l.scale = w / (width + 2.0 * kMargin * longer / kReference);
    } else {
        l.scale = kReference / longer;
    }
    l.ui = std::max(1.0, l.scale * longer / kReference);
    l.margin = kMargin * l.ui;
    const bool legend = o.legend && o.coloring != Coloring::None;
    l.legend_height = legend ? static_cast<int>(std::lround(kLegend * l.ui)) : 0;
    const double w = std::round(width * l.scale + 2.0 * l.margin);
    const double h = std::round(height * l.scale + 2.0 * l.margin) + l.legend_height;
    if (!(w >= 1.0 && h >= 1.0 && w <= kMaxSide && h <= kMaxSide))
        throw InputError("render: the picture would be " + pourpack::detail::text_g(w) + " x " + pourpack::detail::text_g(h) +
                         " px; each side must be 1.." + std::to_string(kMaxSide) + " (lower --scale or --width-px)");
    l.width = static_cast<int>(w);
    l.height = static_cast<int>(h);
    return l;
}

}  // namespace pourpack::render
