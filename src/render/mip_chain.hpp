// The mip levels of an RGBA8 image, made on the CPU: each level a 2×2 box filter of the one
// above, in linear light for sRGB images (averaging sRGB codes would darken every edge), colour
// weighted by alpha (so a cut-out's transparent texels do not bleed their colour into its edge),
// alpha averaged. On the CPU so the levels are the same bytes on every driver (golden images).
// Pure CPU (unit tested).
#pragma once

#include <cstdint>
#include <vector>

namespace mesen::render {

struct MipLevel {
  uint32_t width_px = 0;
  uint32_t height_px = 0;
  std::vector<uint8_t> rgba;
};

// floor(log2(max(width, height))) + 1: down to 1×1.
uint32_t mip_level_count(uint32_t width_px, uint32_t height_px);

// Levels 1 … mip_level_count − 1 (level 0 is the image itself); each side halves (rounding
// down, never below 1). An odd side's last texel joins the pair before it.
std::vector<MipLevel> mip_chain(const uint8_t* rgba, uint32_t width_px, uint32_t height_px, bool srgb);

}  // namespace mesen::render
