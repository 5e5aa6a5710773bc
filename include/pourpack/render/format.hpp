// The file formats of pictures and plots.
#pragma once

#include <string_view>

namespace pourpack::render {

enum class ImageFormat { Png, Svg, Pdf };
/// From the extension of `path` (.png, .svg, .pdf, any case), else
/// InputError naming the path.
ImageFormat image_format(std::string_view path);

}  // namespace pourpack::render
