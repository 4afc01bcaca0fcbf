// The figures gaze-sim draws: yaw over time per preset (target, head, eyes, gaze, with the
// speech state shaded behind) and the head-eye split against |V| (the paper's curves, with the
// simulation's settled frames on top).
#pragma once

#include <string>
#include <vector>

#include "gazesim/plot.hpp"
#include "gazesim/simulation.hpp"
#include "mesen/gaze/preset.hpp"

namespace mesen::app {

class FigureRecorder {
 public:
  FigureRecorder(double window_s, gaze::Personality personality);

  void begin_preset(const std::string& preset);
  void add(const FrameRecord& frame);  // any seat; seat 0 is drawn over time

  std::vector<Panel> panels() const;

 private:
  struct Timeline {
    std::string preset;
    std::vector<double> t, target, head, eye, gaze;
    std::vector<Band> bands;
    double last_shift_s = -1e9;
  };
  double window_s_;
  gaze::Personality personality_;
  std::vector<Timeline> timelines_;
  std::vector<double> settled_abs_yaw_, settled_head_yaw_, settled_eye_yaw_;
  std::vector<double> settled_abs_pitch_, settled_head_pitch_, settled_eye_pitch_;
  long frames_seen_ = 0;
};

}  // namespace mesen::app
