// Pixels on the CPU: 8-bit RGBA (sRGB encoded, as the targets hold them), rows top to bottom.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mesen::render {

struct RgbaImage {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  std::vector<uint8_t> rgba;  // width_px × height_px × 4

  const uint8_t* pixel(uint32_t x_px, uint32_t y_px) const { return &rgba[(std::size_t(y_px) * width_px + x_px) * 4]; }
};

}  // namespace mesen::render
