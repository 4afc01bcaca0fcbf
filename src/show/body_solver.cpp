// The body from the devices. Rotations here are the avatar's normalised ones (pose.hpp): a bone's
// rotation in the model frame is the product of its own and its humanoid ancestors', so turning a
// bone by D in the model frame is G' = D·G, and its own rotation G_parent⁻¹·G'.
#include "mesen/show/body_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/two_bone_ik.hpp"
#include "mesen/show/face_from_show.hpp"
#include "mesen/show/seating.hpp"

namespace mesen::show {
namespace {

using avatar::HumanoidBone;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
const glm::dquat kIdentity{1.0, 0.0, 0.0, 0.0};

// The most the torso bends from upright in all (spine, chest and upper chest together).
constexpr double kMaxTorsoBendDeg = 60.0;
// The wrist from an OpenXR grip pose: behind the fist, along the grip's +Z.
const glm::dvec3 kWristInGrip{0.0, 0.0, 0.06};
// The neck's share of the head's turn (the rest on the head), as apply_gaze does it.
constexpr double kNeckShare = 0.4;

glm::dquat yaw_rotation(double deg) { return glm::angleAxis(deg * kRadPerDeg, glm::dvec3(0, 1, 0)); }

// The hand bone's T-pose frame onto the grip's: the fingers (T-pose: out along ∓X) along the
// grip's −Z, the palm (T-pose: −Y) facing the grip's −X for the right hand and +X for the left
// (OpenXR's grip: +X points out of the right palm's back, into the left palm's back).
glm::dquat grip_from_hand(int side) {
  const glm::dmat3 left(glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0));
  const glm::dmat3 right(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  return glm::quat_cast(side == 0 ? left : right);
}

double angle_of(const glm::dquat& q) { return 2.0 * std::acos(std::min(1.0, std::abs(q.w))); }

glm::dquat limit_angle(const glm::dquat& q, double max_deg) {
  const double angle = angle_of(q);
  const double max_rad = max_deg * kRadPerDeg;
  if (angle <= max_rad) return q;
  return glm::slerp(kIdentity, q.w < 0.0 ? -q : q, max_rad / angle);
}

glm::dquat rotation(const avatar::AvatarPose& pose, HumanoidBone bone) {
  return glm::dquat(pose.bone_rotations[static_cast<size_t>(bone)].value_or(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)));
}

// The bone's normalised rotation in the model frame: its own and its present ancestors'.
glm::dquat global_rotation(const avatar::AvatarModel& model, const avatar::AvatarPose& pose, HumanoidBone bone) {
  glm::dquat g = model.humanoid.has(bone) ? rotation(pose, bone) : kIdentity;
  for (auto b = avatar::humanoid_parent(bone); b; b = avatar::humanoid_parent(*b))
    if (model.humanoid.has(*b)) g = rotation(pose, *b) * g;
  return g;
}

// The present bone a bone hangs on.
std::optional<HumanoidBone> present_parent(const avatar::AvatarModel& model, HumanoidBone bone) {
  for (auto b = avatar::humanoid_parent(bone); b; b = avatar::humanoid_parent(*b))
    if (model.humanoid.has(*b)) return b;
  return std::nullopt;
}

void set_global(const avatar::AvatarModel& model, avatar::AvatarPose& pose, HumanoidBone bone, const glm::dquat& g) {
  const auto parent = present_parent(model, bone);
  const glm::dquat parent_g = parent ? global_rotation(model, pose, *parent) : kIdentity;
  pose.set_rotation(bone, glm::quat(glm::normalize(glm::inverse(parent_g) * g)));
}

glm::dvec3 position(const avatar::AvatarModel& model, const avatar::EvaluatedPose& e, HumanoidBone bone) {
  return glm::dvec3(e.model_from_node[static_cast<size_t>(model.humanoid.node(bone))][3]);
}

glm::dvec3 transform_point(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

struct ArmBones {
  HumanoidBone shoulder, upper, lower, hand;
  std::array<std::array<HumanoidBone, 3>, 5> fingers;  // thumb, index, middle, ring, little
};
const std::array<ArmBones, 2> kArms = {{
    {HumanoidBone::leftShoulder, HumanoidBone::leftUpperArm, HumanoidBone::leftLowerArm, HumanoidBone::leftHand,
     {{{HumanoidBone::leftThumbMetacarpal, HumanoidBone::leftThumbProximal, HumanoidBone::leftThumbDistal},
       {HumanoidBone::leftIndexProximal, HumanoidBone::leftIndexIntermediate, HumanoidBone::leftIndexDistal},
       {HumanoidBone::leftMiddleProximal, HumanoidBone::leftMiddleIntermediate, HumanoidBone::leftMiddleDistal},
       {HumanoidBone::leftRingProximal, HumanoidBone::leftRingIntermediate, HumanoidBone::leftRingDistal},
       {HumanoidBone::leftLittleProximal, HumanoidBone::leftLittleIntermediate, HumanoidBone::leftLittleDistal}}}},
    {HumanoidBone::rightShoulder, HumanoidBone::rightUpperArm, HumanoidBone::rightLowerArm, HumanoidBone::rightHand,
     {{{HumanoidBone::rightThumbMetacarpal, HumanoidBone::rightThumbProximal, HumanoidBone::rightThumbDistal},
       {HumanoidBone::rightIndexProximal, HumanoidBone::rightIndexIntermediate, HumanoidBone::rightIndexDistal},
       {HumanoidBone::rightMiddleProximal, HumanoidBone::rightMiddleIntermediate, HumanoidBone::rightMiddleDistal},
       {HumanoidBone::rightRingProximal, HumanoidBone::rightRingIntermediate, HumanoidBone::rightRingDistal},
       {HumanoidBone::rightLittleProximal, HumanoidBone::rightLittleIntermediate, HumanoidBone::rightLittleDistal}}}},
}};

// +1 for the left side (the avatar's left is the model's +X), −1 for the right.
double outward(int side) { return side == 0 ? 1.0 : -1.0; }

}  // namespace

const char* head_mode_name(HeadMode mode) {
  switch (mode) {
    case HeadMode::model: return "model";
    case HeadMode::hmd: return "hmd";
    case HeadMode::blend: return "blend";
  }
  return "?";
}

std::optional<HeadMode> head_mode_from_name(std::string_view name) {
  for (const HeadMode m : {HeadMode::model, HeadMode::hmd, HeadMode::blend})
    if (name == head_mode_name(m)) return m;
  return std::nullopt;
}

BodySolver::BodySolver(const avatar::AvatarModel& model, const BodySetup& setup)
    : model_(model), setup_(setup), torso_(setup.easing), left_grip_(setup.easing), right_grip_(setup.easing) {
  for (const HumanoidBone b : {HumanoidBone::hips, HumanoidBone::spine, HumanoidBone::head, HumanoidBone::leftUpperArm,
                               HumanoidBone::leftLowerArm, HumanoidBone::leftHand, HumanoidBone::rightUpperArm,
                               HumanoidBone::rightLowerArm, HumanoidBone::rightHand})
    if (!model.humanoid.has(b))
      throw std::runtime_error(fmt::format("avatar '{}': it has no {} bone, which a performer's body needs", model.source,
                                           avatar::bone_name(b)));
  place();
}

void BodySolver::set_head_mode(HeadMode mode, double blend_weight) {
  setup_.head_mode = mode;
  setup_.blend_weight = blend_weight;
}

void BodySolver::set_calibration(const Calibration& calibration) {
  setup_.calibration = calibration;
  place();
}

void BodySolver::place() {
  const avatar::AvatarModel& model = model_;
  const BodySetup& setup = setup_;
  scale_ = setup.avatar_scale.value_or(show::avatar_scale(setup.calibration, model));
  const glm::mat4 unscaled = world_from_model_at_seat(model, setup.world_from_seat_hips);
  const glm::vec3 hips_model = glm::vec3(avatar::rest_model_from_node(model)[size_t(model.humanoid.node(HumanoidBone::hips))][3]);
  // Scaled about the hips, which stay on the seat.
  world_from_model_ = glm::translate(unscaled, hips_model) * glm::scale(glm::mat4(1.0f), glm::vec3(float(scale_))) *
                      glm::translate(glm::mat4(1.0f), -hips_model);
  seat_rotation_ = glm::normalize(glm::quat_cast(glm::dmat3(glm::normalize(glm::dvec3(setup.world_from_seat_hips[0])),
                                                             glm::normalize(glm::dvec3(setup.world_from_seat_hips[1])),
                                                             glm::normalize(glm::dvec3(setup.world_from_seat_hips[2])))));

  // The seated avatar at rest: where its eyes are, and its hands in the lap.
  avatar::AvatarPose seated;
  add_seated_pose(seated);
  avatar::evaluate_pose(model, seated, evaluated_, scratch_);
  glm::dvec3 eyes_model;
  if (model.humanoid.has_eyes())
    eyes_model = 0.5 * (position(model, evaluated_, HumanoidBone::leftEye) + position(model, evaluated_, HumanoidBone::rightEye));
  else
    eyes_model = position(model, evaluated_, HumanoidBone::head) + glm::dvec3(0.0, 0.08, 0.08);
  const glm::dvec3 eyes_world = transform_point(glm::dmat4(world_from_model_), eyes_model);
  for (int side = 0; side < 2; ++side) {
    const glm::dquat hand_g = global_rotation(model, seated, kArms[size_t(side)].hand);
    rest_grip_rotation_[size_t(side)] = hand_g * glm::inverse(grip_from_hand(side));
    const glm::dvec3 wrist = position(model, evaluated_, kArms[size_t(side)].hand);
    rest_grip_model_[size_t(side)] = wrist - rest_grip_rotation_[size_t(side)] * (kWristInGrip / scale_);
  }

  // The stage turned so that the calibrated facing (−Z turned by facing_yaw_deg) is the seat's
  // forward (+Z), and moved so that the calibrated eyes are the avatar's.
  world_from_stage_rotation_ = seat_rotation_ * yaw_rotation(180.0) * yaw_rotation(-setup.calibration.facing_yaw_deg);
  world_from_stage_ = glm::translate(glm::dmat4(1.0), eyes_world) * glm::dmat4(glm::mat3_cast(world_from_stage_rotation_)) *
                      glm::translate(glm::dmat4(1.0), -setup.calibration.eyes_stage_m);
}

int BodySolver::tracked_count() const { return int(std::count(tracked_.begin(), tracked_.end(), true)); }

std::string BodySolver::status() const {
  static constexpr std::array<const char*, kBodyDeviceCount> names = {"headset", "chest", "left hand", "right hand"};
  std::string lost;
  for (size_t d = 0; d < names.size(); ++d)
    if (!tracked_[d]) lost += std::string(lost.empty() ? "" : ", ") + names[d];
  return fmt::format("tracked: {}/{}{}", tracked_count(), kBodyDeviceCount, lost.empty() ? "" : " (" + lost + " lost)");
}

TrackingSample BodySolver::to_world(const TrackingSample& stage) const {
  TrackingSample w = stage;
  const auto pose_to_world = [&](const gaze::Pose& p) {
    return gaze::Pose{transform_point(world_from_stage_, p.position_m), world_from_stage_rotation_ * p.orientation};
  };
  if (stage.head) w.head = pose_to_world(*stage.head);
  if (stage.chest)  // the torso's, the tracker's strap taken out
    w.chest = gaze::Pose{transform_point(world_from_stage_, stage.chest->position_m),
                         world_from_stage_rotation_ * stage.chest->orientation *
                             glm::inverse(setup_.calibration.tracker_in_torso.orientation)};
  if (stage.left_grip) w.left_grip = pose_to_world(*stage.left_grip);
  if (stage.right_grip) w.right_grip = pose_to_world(*stage.right_grip);
  return w;
}

void BodySolver::solve(const TrackingSample& sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose) {
  solve_world(to_world(sample), gaze, pose);
}

void BodySolver::solve_world(const TrackingSample& sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose) {
  now_s_ = sample.time_s;
  pose.world_from_model = world_from_model_;
  add_seated_pose(pose);  // legs, and the arms' start for the IK
  tracked_[size_t(BodyDevice::head)] = sample.head.has_value();
  if (sample.head) last_head_world_ = *sample.head;
  solve_torso(sample, pose);
  solve_arm(0, sample.left_grip, sample.left, pose);
  solve_arm(1, sample.right_grip, sample.right, pose);
  solve_head(sample, gaze, pose);
}

void BodySolver::solve_torso(const TrackingSample& sample, avatar::AvatarPose& pose) {
  // The fallback: the torso turned with the headset's yaw (at most 45° either way), upright.
  double head_yaw_deg = 0.0;
  if (last_head_world_) {
    const glm::dvec3 forward_model = glm::inverse(seat_rotation_) * (last_head_world_->orientation * glm::dvec3(0, 0, -1));
    head_yaw_deg = std::atan2(forward_model.x, forward_model.z) / kRadPerDeg;
  }
  const gaze::Pose fallback{glm::dvec3(world_from_model_[3]), seat_rotation_ * yaw_rotation(std::clamp(head_yaw_deg, -45.0, 45.0))};
  std::optional<gaze::Pose> measured;
  if (sample.chest) measured = *sample.chest;  // the torso in the world
  const gaze::Pose torso = torso_.update(now_s_, measured, fallback);
  tracked_[size_t(BodyDevice::chest)] = measured.has_value() && torso_.tracked();
  const glm::dquat bend = limit_angle(glm::inverse(seat_rotation_) * torso.orientation, kMaxTorsoBendDeg);

  std::vector<HumanoidBone> spine_bones;
  for (const HumanoidBone b : {HumanoidBone::spine, HumanoidBone::chest, HumanoidBone::upperChest})
    if (model_.humanoid.has(b)) spine_bones.push_back(b);
  const glm::dquat share = glm::slerp(kIdentity, bend.w < 0.0 ? -bend : bend, 1.0 / double(spine_bones.size()));
  for (const HumanoidBone b : spine_bones) pose.set_rotation(b, glm::quat(share));
  pose.set_rotation(HumanoidBone::hips, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
}

void BodySolver::solve_arm(int side, const std::optional<gaze::Pose>& grip_world, const HandControls& controls,
                           avatar::AvatarPose& pose) {
  const ArmBones& arm = kArms[size_t(side)];
  const glm::dmat4 world_from_model(world_from_model_);
  const glm::dmat4 model_from_world = glm::inverse(world_from_model);
  const glm::dquat model_from_world_rotation = glm::inverse(seat_rotation_);

  const gaze::Pose fallback{transform_point(world_from_model, rest_grip_model_[size_t(side)]),
                            seat_rotation_ * rest_grip_rotation_[size_t(side)]};
  const std::optional<gaze::Pose>& measured = grip_world;
  TrackedPose& tracked_grip = side == 0 ? left_grip_ : right_grip_;
  const gaze::Pose grip = tracked_grip.update(now_s_, measured, fallback);
  tracked_[size_t(side == 0 ? BodyDevice::left_hand : BodyDevice::right_hand)] = measured.has_value() && tracked_grip.tracked();

  const glm::dvec3 wrist_world = grip.position_m + grip.orientation * kWristInGrip;
  wrist_target_[size_t(side)] = wrist_world;
  const glm::dvec3 wrist_model = transform_point(model_from_world, wrist_world);
  const glm::dquat grip_model = model_from_world_rotation * grip.orientation;

  // Shoulders shrug a little (up to 12°) as the hand rises above them.
  avatar::evaluate_pose(model_, pose, evaluated_, scratch_);
  if (model_.humanoid.has(arm.shoulder)) {
    const double rise_m = wrist_model.y - position(model_, evaluated_, arm.upper).y;
    const double shrug_deg = 12.0 * std::clamp(rise_m / 0.3, 0.0, 1.0);
    pose.set_rotation(arm.shoulder, glm::quat(glm::angleAxis(outward(side) * shrug_deg * kRadPerDeg, glm::dvec3(0, 0, 1))));
    avatar::evaluate_pose(model_, pose, evaluated_, scratch_);
  }

  // Elbows out to the side, down and back.
  const glm::dvec3 shoulder_m = position(model_, evaluated_, arm.upper);
  const avatar::TwoBoneChain chain{glm::vec3(shoulder_m), glm::vec3(position(model_, evaluated_, arm.lower)),
                                   glm::vec3(position(model_, evaluated_, arm.hand))};
  const glm::dvec3 pole_m = shoulder_m + glm::dvec3(outward(side) * 0.3, -0.4, -0.3);
  const avatar::TwoBoneIkResult ik = avatar::solve_two_bone_ik(chain, glm::vec3(wrist_model), glm::vec3(pole_m));
  const glm::dquat root(ik.root_delta), mid(ik.mid_delta);
  const glm::dquat upper_g = root * global_rotation(model_, pose, arm.upper);
  const glm::dquat lower_g = mid * root * global_rotation(model_, pose, arm.lower);
  set_global(model_, pose, arm.upper, upper_g);
  set_global(model_, pose, arm.lower, lower_g);
  set_global(model_, pose, arm.hand, grip_model * grip_from_hand(side));

  // Fingers: the index with the trigger, the others with the squeeze, the thumb with either.
  static constexpr std::array<double, 3> curl_deg = {55.0, 80.0, 50.0}, thumb_deg = {15.0, 30.0, 30.0};
  for (size_t f = 0; f < arm.fingers.size(); ++f) {
    const double amount = f == 0 ? std::max(controls.trigger, controls.squeeze) : f == 1 ? controls.trigger : controls.squeeze;
    for (size_t j = 0; j < 3; ++j) {
      const double deg = std::clamp(amount, 0.0, 1.0) * (f == 0 ? thumb_deg[j] : curl_deg[j]);
      // Toward the palm: the left fingers (+X) turn about −Z, the right ones (−X) about +Z.
      const glm::dvec3 axis = f == 0 ? glm::dvec3(0, -outward(side), 0) : glm::dvec3(0, 0, -outward(side));
      if (model_.humanoid.has(arm.fingers[f][j]))
        pose.set_rotation(arm.fingers[f][j], glm::quat(glm::angleAxis(deg * kRadPerDeg, axis)));
    }
  }
}

void BodySolver::solve_head(const TrackingSample& sample, const gaze::GazeOutput* gaze, avatar::AvatarPose& pose) {
  const bool has_neck = model_.humanoid.has(HumanoidBone::neck);
  const auto neck_parent = present_parent(model_, has_neck ? HumanoidBone::neck : HumanoidBone::head);
  const glm::dquat torso_g = neck_parent ? global_rotation(model_, pose, *neck_parent) : kIdentity;
  pose.set_rotation(HumanoidBone::neck, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  pose.set_rotation(HumanoidBone::head, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));

  if (setup_.head_mode == HeadMode::model || !last_head_world_) {
    if (gaze != nullptr) apply_gaze(*gaze, model_, pose);
  } else {
    // The headset's rotation in the model frame (−Z ahead on the stage, +Z ahead in the model).
    const glm::dquat head_model = glm::inverse(seat_rotation_) * last_head_world_->orientation * yaw_rotation(180.0);
    glm::dquat relative = glm::inverse(torso_g) * head_model;
    if (setup_.head_mode == HeadMode::blend && gaze != nullptr) {
      const double w = setup_.blend_weight;
      relative = relative * glm::angleAxis(w * gaze->head_yaw_deg * kRadPerDeg, glm::dvec3(0, 1, 0)) *
                 glm::angleAxis(-w * gaze->head_pitch_deg * kRadPerDeg, glm::dvec3(1, 0, 0));
    }
    const glm::dquat neck = has_neck ? glm::slerp(kIdentity, relative.w < 0.0 ? -relative : relative, kNeckShare) : kIdentity;
    if (has_neck) pose.set_rotation(HumanoidBone::neck, glm::quat(neck));
    pose.set_rotation(HumanoidBone::head, glm::quat(glm::normalize(glm::inverse(neck) * relative)));
    if (gaze != nullptr) {
      // The gaze controller's direction (V_x, V_y: the target from the eyes, torso frame) seen
      // from the real head.
      const glm::dvec3 forward = relative * glm::dvec3(0, 0, 1);
      const double head_yaw_deg = std::atan2(forward.x, forward.z) / kRadPerDeg;
      const double head_pitch_deg = std::asin(std::clamp(forward.y, -1.0, 1.0)) / kRadPerDeg;
      pose.look = avatar::LookAngles{float(std::clamp(gaze->target_yaw_deg - head_yaw_deg, -35.0, 35.0)),
                                     float(std::clamp(gaze->target_pitch_deg - head_pitch_deg, -30.0, 30.0))};
      float& blink = pose.expression_weights["blink"];
      blink = std::max(blink, float(std::clamp(gaze->eyelid_closure, 0.0, 1.0)));
    }
  }
  // Measured eyes win where there are any: the stage head frame (−Z ahead) is the model head's
  // turned half a turn about +Y.
  if (sample.gaze_in_head) {
    const glm::dvec3 d{-sample.gaze_in_head->x, sample.gaze_in_head->y, -sample.gaze_in_head->z};
    pose.look = avatar::LookAngles{float(std::atan2(d.x, d.z) / kRadPerDeg),
                                   float(std::asin(std::clamp(d.y / std::max(glm::length(d), 1e-9), -1.0, 1.0)) / kRadPerDeg)};
  }
}

}  // namespace mesen::show
