// A performer's calibration: sitting upright and looking ahead, arms held out to the sides, the
// devices say where the performer's eyes are on their own stage, which way they face, how the
// chest tracker sits on the chest and how wide the arms reach. The body solver places the stage
// so that those eyes land on the avatar's, turns the torso by the tracker's rotation from its
// calibrated one, and scales the avatar by the arm span. Kept per performer in a TOML file, so a
// crash or a restart keeps it.
#pragma once

#include <filesystem>
#include <string>

#include "mesen/avatar/model.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/show/tracking_sample.hpp"

namespace mesen::show {

struct Calibration {
  glm::dvec3 eyes_stage_m{0.0, 1.2, 0.0};  // the eye point sitting upright
  double facing_yaw_deg = 0.0;             // the head's yaw then (0: facing the stage's −Z)
  // The chest tracker in the upright torso's frame (origin under the eyes at the tracker's
  // height, +Z the performer's forward, +Y up): where and how it is strapped on. The default: on
  // the sternum, its own axes the stage's (−Z forward), so half a turn about +Y from the torso's.
  gaze::Pose tracker_in_torso{{0.0, 0.0, 0.1}, {0.0, 0.0, 1.0, 0.0}};
  double arm_span_m = 0.0;  // between the two grips, arms out; 0: not measured (avatar unscaled)
};

// The calibration from an upright sample. Throws std::invalid_argument naming what is missing
// (the headset must be tracked; the chest tracker and both controllers are used when tracked).
Calibration calibrate(const TrackingSample& upright);

// The avatar's scale for this performer: arm span over the avatar's (hand to hand in its T-pose),
// within 0.8 … 1.25 (a calibration with the arms not quite out must not shrink the avatar to a
// child); 1 when the span was not measured.
double avatar_scale(const Calibration& calibration, const avatar::AvatarModel& model);

// Where a performer's calibration lives: config_home/mesen/performers/NAME.toml (the app gives
// $XDG_CONFIG_HOME, or ~/.config). Throws std::invalid_argument for a name that is empty, longer
// than 64 or not letters, digits, '-' and '_'.
std::filesystem::path calibration_path(const std::filesystem::path& config_home, const std::string& performer);
// Writes atomically (a temporary file renamed over the old one: a crash mid-write keeps the old
// calibration). Throws std::runtime_error naming the file when it cannot be written.
void write_calibration(const std::filesystem::path& file, const std::string& performer, const Calibration& calibration);
// Throws std::runtime_error naming the file, the key and the problem.
Calibration read_calibration(const std::filesystem::path& file);

}  // namespace mesen::show
