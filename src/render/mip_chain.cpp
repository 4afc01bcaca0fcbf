#include "mip_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mesen::render {
namespace {

// IEC 61966-2-1's transfer functions.
float linear_from_srgb(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float srgb_from_linear(float l) { return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f; }

const std::array<float, 256>& decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = linear_from_srgb(float(i) / 255.0f);
    return t;
  }();
  return table;
}

uint8_t code(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

MipLevel half_of(const uint8_t* rgba, uint32_t w, uint32_t h, bool srgb) {
  MipLevel out;
  out.width_px = std::max(1u, w / 2);
  out.height_px = std::max(1u, h / 2);
  out.rgba.resize(size_t(out.width_px) * out.height_px * 4);
  const std::array<float, 256>& decode = decode_table();
  for (uint32_t y = 0; y < out.height_px; ++y)
    for (uint32_t x = 0; x < out.width_px; ++x) {
      // The source texels: 2×2, or 3 wide/high for the last column/row of an odd side.
      const uint32_t x0 = 2 * x, y0 = 2 * y;
      const uint32_t x1 = (x == out.width_px - 1) ? w - 1 : std::min(x0 + 1, w - 1);
      const uint32_t y1 = (y == out.height_px - 1) ? h - 1 : std::min(y0 + 1, h - 1);
      float rgb[3] = {0.0f, 0.0f, 0.0f}, alpha = 0.0f, plain[3] = {0.0f, 0.0f, 0.0f};
      int n = 0;
      for (uint32_t sy = std::min(y0, h - 1); sy <= y1; ++sy)
        for (uint32_t sx = std::min(x0, w - 1); sx <= x1; ++sx, ++n) {
          const uint8_t* p = rgba + (size_t(sy) * w + sx) * 4;
          const float a = float(p[3]) / 255.0f;
          for (int c = 0; c < 3; ++c) {
            const float v = srgb ? decode[p[c]] : float(p[c]) / 255.0f;
            rgb[c] += v * a;
            plain[c] += v;
          }
          alpha += a;
        }
      uint8_t* o = out.rgba.data() + (size_t(y) * out.width_px + x) * 4;
      for (int c = 0; c < 3; ++c) {
        // Weighted by alpha; where every texel is transparent, their plain mean.
        const float v = alpha > 0.0f ? rgb[c] / alpha : plain[c] / float(n);
        o[c] = code(srgb ? srgb_from_linear(v) : v);
      }
      o[3] = code(alpha / float(n));
    }
  return out;
}

}  // namespace

uint32_t mip_level_count(uint32_t width_px, uint32_t height_px) {
  uint32_t levels = 1;
  for (uint32_t side = std::max(width_px, height_px); side > 1; side /= 2) ++levels;
  return levels;
}

std::vector<MipLevel> mip_chain(const uint8_t* rgba, uint32_t width_px, uint32_t height_px, bool srgb) {
  std::vector<MipLevel> levels;
  const uint32_t count = mip_level_count(width_px, height_px);
  levels.reserve(count - 1);
  const uint8_t* above = rgba;
  uint32_t w = width_px, h = height_px;
  for (uint32_t l = 1; l < count; ++l) {
    levels.push_back(half_of(above, w, h, srgb));
    above = levels.back().rgba.data();
    w = levels.back().width_px;
    h = levels.back().height_px;
  }
  return levels;
}

}  // namespace mesen::render
