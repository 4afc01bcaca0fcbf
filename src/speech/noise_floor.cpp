// Minimum-statistics noise floor in blocks (see noise_floor.hpp).
#include "mesen/speech/noise_floor.hpp"

#include <algorithm>
#include <limits>

namespace mesen::speech {

namespace {
constexpr int kFramesPerBlock = 10;  // 100 ms
}

NoiseFloor::NoiseFloor(double window_s)
    : block_minima_(std::max(2, static_cast<int>(window_s * 10.0)), std::numeric_limits<double>::infinity()),
      current_block_min_(std::numeric_limits<double>::infinity()),
      floor_(std::numeric_limits<double>::infinity()) {}

double NoiseFloor::push(double power) {
  current_block_min_ = std::min(current_block_min_, power);
  if (++frames_in_block_ == kFramesPerBlock) {
    block_minima_[block_] = current_block_min_;
    block_ = (block_ + 1) % static_cast<int>(block_minima_.size());
    filled_ = filled_ || block_ == 0;
    frames_in_block_ = 0;
    current_block_min_ = std::numeric_limits<double>::infinity();
  }
  double floor = current_block_min_;
  for (double m : block_minima_) floor = std::min(floor, m);
  floor_ = floor;
  return floor_;
}

}  // namespace mesen::speech
