// The paper's head-eye coordination (§3.1, after Masuko & Hoshino 2007): how much of a gaze
// shift the eyes take and how much the head takes, exactly as printed (GAZE_MODEL.md §1).
#pragma once

namespace mesen::gaze {

struct SplitRatios {
  double eye_x = 0.0;   // D_Ex
  double head_x = 0.0;  // D_Hx
  double eye_y = 0.0;   // D_Ey
  double head_y = 0.0;  // D_Hy
};

struct HeadEyeSplit {
  double eye_yaw_deg = 0.0;     // E_x, relative to the head
  double head_yaw_deg = 0.0;    // H_x, relative to the torso
  double eye_pitch_deg = 0.0;   // E_y
  double head_pitch_deg = 0.0;  // H_y
};

// alpha: eye share, beta: head gain, both in [0, 1].
double eye_ratio_yaw(double abs_yaw_deg, double alpha);
double head_ratio_yaw(double abs_yaw_deg, double alpha, double beta);
double eye_ratio_pitch(double abs_pitch_deg, double alpha);
double head_ratio_pitch(double abs_pitch_deg, double alpha, double beta);

SplitRatios split_ratios(double yaw_deg, double pitch_deg, double alpha, double beta);
HeadEyeSplit split_gaze(double yaw_deg, double pitch_deg, double alpha, double beta);

}  // namespace mesen::gaze
