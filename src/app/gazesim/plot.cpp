// Cairo drawing of axes, ticks, series, bands and legends; no plotting library in Debian
// offers a C++ API this small, and cairo (a well-kept package) does text and PNG for us.
#include "gazesim/plot.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <cairo.h>
#include <fmt/format.h>

namespace mesen::app {
namespace {

constexpr double kLeft = 80, kRight = 220, kTop = 40, kBottom = 55;

double nice_step(double range, int wanted_ticks) {
  const double raw = range / std::max(wanted_ticks, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10.0 * magnitude;
}

void set_color(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align_x = 0.0,
          bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align_x * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

void draw_panel(cairo_t* cr, const Panel& p, double top, double width, double height) {
  const double x0 = kLeft, x1 = width - kRight, y0 = top + kTop, y1 = top + height - kBottom;
  auto px = [&](double x) { return x0 + (x - p.x_min) / (p.x_max - p.x_min) * (x1 - x0); };
  auto py = [&](double y) { return y1 - (y - p.y_min) / (p.y_max - p.y_min) * (y1 - y0); };

  for (const Band& b : p.bands) {
    const double a = std::clamp(b.x0, p.x_min, p.x_max), z = std::clamp(b.x1, p.x_min, p.x_max);
    if (z <= a) continue;
    set_color(cr, b.color, 0.35);
    cairo_rectangle(cr, px(a), y0, px(z) - px(a), y1 - y0);
    cairo_fill(cr);
  }

  // Grid and ticks.
  cairo_set_line_width(cr, 1.0);
  const double x_step = nice_step(p.x_max - p.x_min, 10), y_step = nice_step(p.y_max - p.y_min, 8);
  for (double x = std::ceil(p.x_min / x_step) * x_step; x <= p.x_max + 1e-9; x += x_step) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, px(x), y0);
    cairo_line_to(cr, px(x), y1);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, px(x), y1 + 18, fmt::format("{:g}", x), 12, 0.5);
  }
  for (double y = std::ceil(p.y_min / y_step) * y_step; y <= p.y_max + 1e-9; y += y_step) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, x0, py(y));
    cairo_line_to(cr, x1, py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text(cr, x0 - 8, py(y) + 4, fmt::format("{:g}", std::fabs(y) < 1e-12 ? 0.0 : y), 12, 1.0);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);
  text(cr, x0, top + 24, p.title, 16, 0.0, true);
  text(cr, (x0 + x1) / 2, y1 + 40, p.x_label, 13, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 22, (y0 + y1) / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  text(cr, 0, 0, p.y_label, 13, 0.5);
  cairo_restore(cr);

  // Series, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  for (const Series& s : p.series) {
    set_color(cr, s.color);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.points) {
      for (std::size_t i = 0; i < n; ++i) {
        cairo_arc(cr, px(s.x[i]), py(s.y[i]), 2.2, 0, 2 * std::numbers::pi);
        cairo_fill(cr);
      }
      continue;
    }
    cairo_set_line_width(cr, s.width);
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0) cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      else cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  // Legend on the right.
  double ly = y0 + 10;
  for (const Series& s : p.series) {
    set_color(cr, s.color);
    if (s.points) {
      cairo_arc(cr, x1 + 27, ly - 4, 3, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, x1 + 15, ly - 4);
      cairo_line_to(cr, x1 + 40, ly - 4);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, x1 + 48, ly, s.label, 12);
    ly += 20;
  }
  for (const auto& [label, color] : p.band_legend) {
    set_color(cr, color, 0.35);
    cairo_rectangle(cr, x1 + 15, ly - 12, 25, 14);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, x1 + 48, ly, label, 12);
    ly += 20;
  }
}

}  // namespace

void write_plot_png(const std::string& path, const std::vector<Panel>& panels, int width_px, int panel_height_px) {
  const int height_px = panel_height_px * std::max<int>(static_cast<int>(panels.size()), 1);
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px), &cairo_surface_destroy);
  {
    const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    for (std::size_t i = 0; i < panels.size(); ++i)
      draw_panel(cr.get(), panels[i], static_cast<double>(i) * panel_height_px, width_px, panel_height_px);
  }
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("plot '{}': cannot write it ({})", path, cairo_status_to_string(status)));
}

}  // namespace mesen::app
