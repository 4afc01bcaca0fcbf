// A performer's devices → their avatar's body (issue 12, "Body"): the stage placed so the
// calibrated eyes land on the seated avatar's eyes; the torso turned by the chest tracker (spine,
// chest and upper chest sharing the bend, at most 60° in all), hips kept on the seat; arms by
// two-bone IK to the controllers' grips with the elbows out and down, wrists from the grips'
// rotation, shoulders shrugging as the hands rise; fingers curled by trigger and squeeze; head and
// eyes by the seat's head mode. Lost devices go through TrackedPose (held, then eased to a
// fallback: the torso from the headset's yaw, the hands to the lap). Pure: no OpenXR, time given in.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/gaze/types.hpp"
#include "mesen/show/calibration.hpp"
#include "mesen/show/tracked_pose.hpp"
#include "mesen/show/tracking_sample.hpp"

namespace mesen::show {

// model: head and eyes from the gaze controller, relative to the torso (the paper);
// hmd: the head follows the headset, the eyes take the gaze controller's direction from the real head;
// blend: the headset's motion plus blend_weight × the model's head turn, eyes as hmd.
enum class HeadMode { model, hmd, blend };
const char* head_mode_name(HeadMode mode);
// nullopt for a name that is none of "model", "hmd", "blend".
std::optional<HeadMode> head_mode_from_name(std::string_view name);

struct BodySetup {
  glm::mat4 world_from_seat_hips{1.0f};  // the seat (StudioSet::world_from_seat_hips[k])
  Calibration calibration;
  HeadMode head_mode = HeadMode::hmd;
  double blend_weight = 0.5;
  LossEasing easing;
  // Another seat's avatar, drawn from what its own participant sends: the scale it has there
  // (over the calibration's).
  std::optional<double> avatar_scale;
};

// The devices a body is driven by, in TrackingSample's order.
enum class BodyDevice { head, chest, left_hand, right_hand };
inline constexpr int kBodyDeviceCount = 4;

class BodySolver {
 public:
  // Throws std::runtime_error naming the avatar when it lacks a bone the body needs (hips, spine,
  // head, the arms).
  BodySolver(const avatar::AvatarModel& model, const BodySetup& setup);

  // A new calibration (the performer calibrated or recentred): the stage placed and the avatar
  // scaled anew, the devices' losses and eases carried on as they were.
  void set_calibration(const Calibration& calibration);
  // How the head is posed from the next solve on (the show's operator may change it live).
  void set_head_mode(HeadMode mode, double blend_weight);
  HeadMode head_mode() const { return setup_.head_mode; }
  double blend_weight() const { return setup_.blend_weight; }

  // The performer's stage in the show's world (rigid, metres).
  const glm::dmat4& world_from_stage() const { return world_from_stage_; }
  double avatar_scale() const { return scale_; }

  // The body for this sample into pose (world_from_model and every bone it drives; expressions
  // and anything else in pose are kept). gaze: the gaze controller's output for this seat, used
  // by the head modes (nullptr: none yet, the eyes look ahead). Samples' times must not go back.
  void solve(const TrackingSample& sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose);
  // The same from a sample already in the world (to_world's): another seat's body as the studio
  // forwards it, drawn by whoever receives it.
  void solve_world(const TrackingSample& world_sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose);
  // A stage sample in the show's world: poses through world_from_stage, the chest as the torso's
  // rotation (the tracker's strap taken out); controls and measured eyes as they are.
  TrackingSample to_world(const TrackingSample& stage) const;

  // After solve: which devices drive the body now (a lost one being held counts as lost).
  bool tracked(BodyDevice device) const { return tracked_[static_cast<size_t>(device)]; }
  int tracked_count() const;
  // "tracked: 3/4 (chest lost)".
  std::string status() const;
  // After solve: where the avatar's wrists were aimed, in the world (for tests and the console).
  const glm::dvec3& wrist_target_world(BodyDevice hand) const { return wrist_target_[hand == BodyDevice::left_hand ? 0 : 1]; }

 private:
  void place();  // everything that follows from the seat and the calibration
  void solve_torso(const TrackingSample& world_sample, avatar::AvatarPose& pose);
  void solve_arm(int side, const std::optional<gaze::Pose>& grip_world, const HandControls& controls,
                 avatar::AvatarPose& pose);
  void solve_head(const TrackingSample& sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose);

  const avatar::AvatarModel& model_;
  BodySetup setup_;
  double scale_ = 1.0;
  glm::mat4 world_from_model_{1.0f};
  glm::dmat4 world_from_stage_{1.0};
  glm::dquat world_from_stage_rotation_{1.0, 0.0, 0.0, 0.0};
  glm::dquat seat_rotation_{1.0, 0.0, 0.0, 0.0};  // world_from_model's rotation
  std::array<glm::dvec3, 2> rest_grip_model_{};    // the hands in the lap, as grip positions (model frame)
  std::array<glm::dquat, 2> rest_grip_rotation_{};  // and their rotations (model frame)
  double now_s_ = 0.0;
  TrackedPose torso_, left_grip_, right_grip_;
  std::optional<gaze::Pose> last_head_world_;
  std::array<bool, kBodyDeviceCount> tracked_{};
  std::array<glm::dvec3, 2> wrist_target_{};
  avatar::EvaluatedPose evaluated_;  // kept between frames: posing allocates nothing once grown
  avatar::PoseScratch scratch_;
};

}  // namespace mesen::show
