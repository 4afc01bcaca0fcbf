// A small CPU z-buffer rasteriser for the asset previews: orthographic views, toon-ish
// two-tone shading like MToon's ramp, written to PNG with cairo. No GPU, no renderer needed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace mesen::assets {

struct ShadedTriangle {
  glm::vec3 p_m[3];
  glm::vec3 n[3];
  glm::vec3 lit_srgb, shade_srgb;
  float emissive = 0.0F;
};

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // pixels
  glm::mat4 view_from_world{1.0F};          // camera looks down −z of view space, +y up
  float pixels_per_m = 100.0F;
  glm::vec2 center_m{0.0F};                 // view-space point at the viewport's centre
};

class Canvas {
 public:
  Canvas(int width, int height, glm::vec3 top_srgb, glm::vec3 bottom_srgb);
  void draw(const std::vector<ShadedTriangle>& triangles, const Viewport& vp, glm::vec3 light_dir_world);
  void label(int x, int y, const std::string& text, double size_px);
  void write_png(const std::string& path) const;  // throws on failure

 private:
  int width_, height_;
  std::vector<std::uint32_t> argb_;
  std::vector<std::string> labels_text_;
  std::vector<glm::ivec3> labels_at_;  // x, y, size
};

}  // namespace mesen::assets
