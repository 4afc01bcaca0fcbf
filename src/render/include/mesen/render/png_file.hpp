// RGBA PNG files (libpng's simplified API) for readback output and golden images.
#pragma once

#include "mesen/render/rgba_image.hpp"

#include <string>

namespace mesen::render {

// Writes through a temporary file renamed into place, so a reader never sees half an image.
// Throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const RgbaImage& image);
// Any PNG, converted to 8-bit RGBA. Throws std::runtime_error naming the file on failure.
RgbaImage read_png(const std::string& path);

}  // namespace mesen::render
