// Writes 8-bit RGBA or 16-bit grey pixels to a PNG file (libpng), through a temporary file renamed into place so
// that a reader never sees half a frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::simxr {

// rgba holds width × height pixels, rows top to bottom. False with a message on failure.
bool write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                    std::string& error);
// grey holds width × height 16-bit values, rows top to bottom.
bool write_png_grey16(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint16_t>& grey,
                      std::string& error);

}  // namespace mesen::simxr
