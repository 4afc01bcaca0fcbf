// Small line and scatter plots to PNG with cairo, for gaze-sim's figures.
#pragma once

#include <string>
#include <vector>

namespace mesen::app {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

struct Series {
  std::string label;
  Rgb color;
  std::vector<double> x;
  std::vector<double> y;
  bool points = false;  // scatter instead of a line
  double width = 1.6;
};

struct Band {  // a shaded stretch of x (e.g. a speech state)
  double x0 = 0.0, x1 = 0.0;
  Rgb color;
};

struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<std::pair<std::string, Rgb>> band_legend;
};

// Panels stacked top to bottom. Throws std::runtime_error naming the file on failure.
void write_plot_png(const std::string& path, const std::vector<Panel>& panels, int width_px = 1400,
                    int panel_height_px = 420);

}  // namespace mesen::app
