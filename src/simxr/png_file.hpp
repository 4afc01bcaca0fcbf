// Writes 8-bit RGBA pixels to a PNG file (libpng), through a temporary file renamed into place so
// that a reader never sees half a frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::simxr {

// rgba holds width × height pixels, rows top to bottom. False with a message on failure.
bool write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                    std::string& error);

}  // namespace mesen::simxr
