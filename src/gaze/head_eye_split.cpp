// GAZE_MODEL.md §1, step 2 and 3, as printed in the paper, including D_Hx's jump from 0.5β to 0
// at |V_x| = 130° (there the body, not the head, must turn).
#include "mesen/gaze/head_eye_split.hpp"

#include <cmath>

namespace mesen::gaze {

double eye_ratio_yaw(double abs_yaw_deg, double alpha) {
  if (abs_yaw_deg <= 15.0) return alpha;
  if (abs_yaw_deg <= 30.0) return alpha * (30.0 - abs_yaw_deg) / 15.0;
  return 0.0;
}

double head_ratio_yaw(double abs_yaw_deg, double alpha, double beta) {
  if (abs_yaw_deg <= 50.0) return beta * (1.0 - eye_ratio_yaw(abs_yaw_deg, alpha));
  if (abs_yaw_deg <= 130.0) return beta * (1.0 - ((abs_yaw_deg - 50.0) / 2.0) / 80.0);
  return 0.0;
}

double eye_ratio_pitch(double abs_pitch_deg, double alpha) {
  if (abs_pitch_deg <= 10.0) return alpha;
  if (abs_pitch_deg <= 20.0) return alpha * (20.0 - abs_pitch_deg) / 10.0;
  return 0.0;
}

double head_ratio_pitch(double abs_pitch_deg, double alpha, double beta) {
  return beta * (1.0 - eye_ratio_pitch(abs_pitch_deg, alpha));
}

SplitRatios split_ratios(double yaw_deg, double pitch_deg, double alpha, double beta) {
  const double abs_yaw = std::fabs(yaw_deg);
  const double abs_pitch = std::fabs(pitch_deg);
  return {eye_ratio_yaw(abs_yaw, alpha), head_ratio_yaw(abs_yaw, alpha, beta),
          eye_ratio_pitch(abs_pitch, alpha), head_ratio_pitch(abs_pitch, alpha, beta)};
}

HeadEyeSplit split_gaze(double yaw_deg, double pitch_deg, double alpha, double beta) {
  const SplitRatios d = split_ratios(yaw_deg, pitch_deg, alpha, beta);
  return {d.eye_x * yaw_deg, d.head_x * yaw_deg, d.eye_y * pitch_deg, d.head_y * pitch_deg};
}

}  // namespace mesen::gaze
