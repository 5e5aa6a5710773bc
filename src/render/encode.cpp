#include "encode.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <stdexcept>

namespace pourpack::render::detail {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void check_cairo(cairo_status_t status, const char* what) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

EncodedSurface::EncodedSurface(ImageFormat format, int width, int height) : format_(format) {
    switch (format) {
        case ImageFormat::Png:
            // RGB24: no alpha channel, the background is painted.
            surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
            break;
        case ImageFormat::Pdf:
            surface_.reset(cairo_pdf_surface_create_for_stream(append, &bytes_, width, height));
            break;
        case ImageFormat::Svg:
            surface_.reset(cairo_svg_surface_create_for_stream(append, &bytes_, width, height));
            break;
    }
    check_cairo(cairo_surface_status(surface_.get()), "creating the surface");
}

std::string EncodedSurface::finish() {
    if (format_ == ImageFormat::Png) {
        cairo_surface_flush(surface_.get());
        check_cairo(cairo_surface_write_to_png_stream(surface_.get(), append, &bytes_), "encoding the PNG");
    } else {
        cairo_surface_finish(surface_.get());
        check_cairo(cairo_surface_status(surface_.get()), "finishing the document");
    }
    return std::move(bytes_);
}

void set_colour(cairo_t* cr, Colour c, double alpha) {
    const double r = ((c >> 16) & 0xFF) / 255.0, g = ((c >> 8) & 0xFF) / 255.0, b = (c & 0xFF) / 255.0;
    if (alpha >= 1.0)
        cairo_set_source_rgb(cr, r, g, b);
    else
        cairo_set_source_rgba(cr, r, g, b, alpha);
}

}  // namespace pourpack::render::detail
