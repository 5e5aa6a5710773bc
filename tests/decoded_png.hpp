// A PNG file decoded with cairo, for the tests of pictures and plots: its
// size and the colour of any pixel.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace pourpack::testing {

/// A decoded PNG, with the colour of pixel (x, y) as 0xRRGGBB.
class DecodedPng {
public:
    explicit DecodedPng(const std::string& bytes) : bytes_(bytes) {
        surface_ = cairo_image_surface_create_from_png_stream(read, this);
    }
    ~DecodedPng() { cairo_surface_destroy(surface_); }
    DecodedPng(const DecodedPng&) = delete;
    DecodedPng& operator=(const DecodedPng&) = delete;

    bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
    int width() const { return cairo_image_surface_get_width(surface_); }
    int height() const { return cairo_image_surface_get_height(surface_); }
    std::uint32_t at(double x, double y) const {
        const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
        const unsigned char* data = cairo_image_surface_get_data(surface_);
        const auto* row = reinterpret_cast<const std::uint32_t*>(data + yi * cairo_image_surface_get_stride(surface_));
        return row[xi] & 0xFFFFFF;
    }

private:
    static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
        auto* self = static_cast<DecodedPng*>(closure);
        if (self->pos_ + length > self->bytes_.size()) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(data, self->bytes_.data() + self->pos_, length);
        self->pos_ += length;
        return CAIRO_STATUS_SUCCESS;
    }
    std::string bytes_;
    std::size_t pos_ = 0;
    cairo_surface_t* surface_ = nullptr;
};

}  // namespace pourpack::testing
