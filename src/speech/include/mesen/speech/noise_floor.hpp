// Adaptive noise floor of one channel: the minimum of the frame power over the last few
// seconds (minimum statistics, Martin 2001, much simplified). Speech has pauses every few
// seconds; the floor touches down in them and does not creep up during a long turn.
#pragma once

#include <vector>

namespace mesen::speech {

class NoiseFloor {
 public:
  // window_s: how far back the minimum looks; blocks of 100 ms.
  explicit NoiseFloor(double window_s = 3.0);

  // One 10 ms frame's power (mean square); returns the floor's power.
  double push(double power);
  double power() const { return floor_; }

 private:
  std::vector<double> block_minima_;
  int block_ = 0;
  int frames_in_block_ = 0;
  double current_block_min_;
  double floor_;
  bool filled_ = false;
};

}  // namespace mesen::speech
