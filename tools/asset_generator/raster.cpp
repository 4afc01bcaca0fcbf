// Edge-function rasterisation with a per-viewport z-buffer; shading per pixel from the
// interpolated normal: lit colour where n·l passes a soft step, shade colour elsewhere, and a
// thin dark rim where the surface turns away from the camera (an outline's stand-in).
#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <cairo.h>

namespace mesen::assets {
namespace {

std::uint32_t pack(glm::vec3 srgb) {
  const glm::vec3 c = glm::clamp(srgb, 0.0F, 1.0F) * 255.0F + 0.5F;
  return 0xFF000000U | (static_cast<std::uint32_t>(c.r) << 16) | (static_cast<std::uint32_t>(c.g) << 8) |
         static_cast<std::uint32_t>(c.b);
}

}  // namespace

Canvas::Canvas(int width, int height, glm::vec3 top_srgb, glm::vec3 bottom_srgb)
    : width_(width), height_(height), argb_(static_cast<std::size_t>(width) * height) {
  for (int y = 0; y < height; ++y) {
    const std::uint32_t c = pack(glm::mix(top_srgb, bottom_srgb, static_cast<float>(y) / static_cast<float>(height)));
    std::fill_n(argb_.begin() + static_cast<std::ptrdiff_t>(y) * width, width, c);
  }
}

void Canvas::draw(const std::vector<ShadedTriangle>& triangles, const Viewport& vp, glm::vec3 light_dir_world) {
  std::vector<float> depth(static_cast<std::size_t>(vp.width) * vp.height, std::numeric_limits<float>::lowest());
  const glm::vec3 light = glm::normalize(glm::vec3(vp.view_from_world * glm::vec4(light_dir_world, 0.0F)));
  for (const ShadedTriangle& t : triangles) {
    glm::vec3 s[3], n[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 v = glm::vec3(vp.view_from_world * glm::vec4(t.p_m[k], 1.0F));
      s[k] = {(v.x - vp.center_m.x) * vp.pixels_per_m + 0.5F * static_cast<float>(vp.width),
              (vp.center_m.y - v.y) * vp.pixels_per_m + 0.5F * static_cast<float>(vp.height), v.z};
      n[k] = glm::normalize(glm::vec3(vp.view_from_world * glm::vec4(t.n[k], 0.0F)));
    }
    const float area = (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[1].y - s[0].y) * (s[2].x - s[0].x);
    if (area >= 0.0F) continue;  // back face (screen y points down, so front faces are negative)
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].x, s[1].x, s[2].x}))));
    const int x1 = std::min(vp.width - 1, static_cast<int>(std::ceil(std::max({s[0].x, s[1].x, s[2].x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].y, s[1].y, s[2].y}))));
    const int y1 = std::min(vp.height - 1, static_cast<int>(std::ceil(std::max({s[0].y, s[1].y, s[2].y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p{static_cast<float>(x) + 0.5F, static_cast<float>(y) + 0.5F};
        auto edge = [&](int a, int b) { return (s[b].x - s[a].x) * (p.y - s[a].y) - (s[b].y - s[a].y) * (p.x - s[a].x); };
        const float w0 = edge(1, 2) / area, w1 = edge(2, 0) / area, w2 = edge(0, 1) / area;
        if (w0 < 0.0F || w1 < 0.0F || w2 < 0.0F) continue;
        const float z = w0 * s[0].z + w1 * s[1].z + w2 * s[2].z;
        float& zb = depth[static_cast<std::size_t>(y) * vp.width + x];
        if (z <= zb) continue;
        zb = z;
        const glm::vec3 normal = glm::normalize(w0 * n[0] + w1 * n[1] + w2 * n[2]);
        const float ndl = glm::dot(normal, light);
        const float lit = std::clamp((ndl + 0.1F) / 0.2F, 0.0F, 1.0F);  // MToon-like narrow ramp
        glm::vec3 c = glm::mix(t.shade_srgb, t.lit_srgb, lit);
        const float facing = std::max(0.0F, normal.z);
        if (facing < 0.25F && t.emissive == 0.0F) c *= 0.55F + 1.8F * facing;  // rim darkening
        c = glm::mix(c, t.lit_srgb, t.emissive);
        argb_[static_cast<std::size_t>(vp.y + y) * width_ + vp.x + x] = pack(c);
      }
  }
}

void Canvas::label(int x, int y, const std::string& text, double size_px) {
  labels_text_.push_back(text);
  labels_at_.push_back({x, y, static_cast<int>(size_px)});
}

void Canvas::write_png(const std::string& path) const {
  std::vector<std::uint32_t> pixels = argb_;
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width_);
  if (stride != width_ * 4) throw std::runtime_error("unexpected cairo stride");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(pixels.data()), CAIRO_FORMAT_ARGB32, width_, height_, stride),
      cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr.get(), 0.15, 0.15, 0.18);
  for (std::size_t k = 0; k < labels_text_.size(); ++k) {
    cairo_set_font_size(cr.get(), labels_at_[k].z);
    cairo_move_to(cr.get(), labels_at_[k].x, labels_at_[k].y);
    cairo_show_text(cr.get(), labels_text_[k].c_str());
  }
  cairo_surface_flush(surface.get());
  if (cairo_surface_write_to_png(surface.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("could not write preview '" + path + "' (does its folder exist?)");
}

}  // namespace mesen::assets
