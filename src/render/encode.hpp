// cairo surfaces and contexts owned by RAII handles, and encoded into bytes in
// memory (PNG, PDF, SVG), so that files are written whole, through a temporary
// name, by the io layer.
#pragma once

#include <cairo.h>

#include <memory>
#include <string>

#include "pourpack/render/colour.hpp"
#include "pourpack/render/format.hpp"

namespace pourpack::render::detail {

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

/// Throws std::runtime_error("cairo: <what>: <status>") unless status is success.
void check_cairo(cairo_status_t status, const char* what);

/// A surface of width x height (pixels for PNG, points for PDF and SVG) whose
/// bytes are collected in memory. finish() completes the document and returns
/// them.
class EncodedSurface {
public:
    EncodedSurface(ImageFormat format, int width, int height);
    EncodedSurface(const EncodedSurface&) = delete;
    EncodedSurface& operator=(const EncodedSurface&) = delete;

    cairo_surface_t* surface() const noexcept { return surface_.get(); }
    std::string finish();

private:
    ImageFormat format_;
    std::string bytes_;
    SurfacePtr surface_;
};

/// Sets the source colour from 0xRRGGBB (and an opacity).
void set_colour(cairo_t* cr, Colour c, double alpha = 1.0);

}  // namespace pourpack::render::detail
