#include "mesen/broadcast/camera_rigs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace mesen::broadcast {
namespace {

constexpr glm::vec3 kUp{0.0f, 1.0f, 0.0f};
constexpr float kRadPerDeg = 0.017453293f;
// A made close-up: 1.5 m from the head, between the performer's facing and the audience.
constexpr float kCloseupDistanceM = 1.5f, kCloseupFovDeg = 24.0f;
// Over the shoulder: behind and beside the partner's head, toward the audience, a little high.
constexpr float kBehindM = 0.55f, kBesideM = 0.45f, kAboveM = 0.12f, kShoulderFovDeg = 32.0f;
// The audience's view when the set has none: a front-row spectator's, at 60% of the wide camera's
// distance from the performers, at seated eye height (further back, the set's audience seats
// stand in the way).
constexpr float kAudienceDistanceShare = 0.6f, kAudienceEyeM = 1.15f, kAudienceFovDeg = 50.0f;
constexpr float kFreeAsideM = 1.5f;
constexpr float kMaxPitchRad = 80.0f * kRadPerDeg;

glm::vec3 flat(glm::vec3 v) {
  v.y = 0.0f;
  const float length = glm::length(v);
  return length > 1e-6f ? v / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

const CameraPreset* preset_named(const std::vector<CameraPreset>& presets, const std::string& name) {
  for (const CameraPreset& p : presets)
    if (p.name == name) return &p;
  return nullptr;
}

int nearest_other(std::span<const glm::vec3> heads, int seat) {
  int best = -1;
  for (int k = 0; k < int(heads.size()); ++k) {
    if (k == seat) continue;
    if (best < 0 || glm::distance(heads[size_t(k)], heads[size_t(seat)]) < glm::distance(heads[size_t(best)], heads[size_t(seat)]))
      best = k;
  }
  return best;
}

glm::quat look_along(const glm::vec3& direction) { return glm::quatLookAtRH(glm::normalize(direction), kUp); }

}  // namespace

glm::quat aim_at_upper_third(const glm::vec3& position_m, const glm::vec3& head_m, float yfov_rad) {
  // The camera pitched down below the head by the angle that puts it at +1/3 of the half-height.
  const float down_rad = std::atan(std::tan(yfov_rad * 0.5f) / 3.0f);
  return look_along(head_m - position_m) * glm::angleAxis(-down_rad, glm::vec3(1.0f, 0.0f, 0.0f));
}

std::vector<CameraRig> camera_rigs(const std::vector<CameraPreset>& presets, std::span<const glm::vec3> heads) {
  if (heads.size() < 2) throw std::runtime_error("camera rigs: a show has at least 2 seats");
  const CameraPreset* wide = preset_named(presets, "wide");
  if (!wide) throw std::runtime_error("camera rigs: the set has no camera named wide (camera_wide)");
  glm::vec3 centre(0.0f);
  for (const glm::vec3& h : heads) centre += h / float(heads.size());
  // Toward the audience: from the performers to the wide camera, across the line between them.
  const glm::vec3 line = flat(heads[1] - heads[0]);
  glm::vec3 audience = flat(wide->world_from_camera.position_m - centre);
  audience = flat(audience - glm::dot(audience, line) * line);

  std::vector<CameraRig> rigs;
  const auto group = [&](ShotKind kind, const CameraPreset& p) {
    rigs.push_back(CameraRig{Shot{kind}, p.world_from_camera.position_m, p.world_from_camera.orientation, p.yfov_rad});
  };
  group(ShotKind::wide, *wide);
  if (const CameraPreset* two = preset_named(presets, "twoshot")) group(ShotKind::twoshot, *two);
  if (const CameraPreset* seen = preset_named(presets, "audience")) {
    group(ShotKind::audience, *seen);
  } else {
    glm::vec3 from_centre = wide->world_from_camera.position_m - centre;
    from_centre.y = 0.0f;
    glm::vec3 at = centre + kAudienceDistanceShare * from_centre;
    at.y = kAudienceEyeM;
    rigs.push_back(CameraRig{Shot{ShotKind::audience}, at, look_along(centre - at), kAudienceFovDeg * kRadPerDeg});
  }
  for (int s = 0; s < int(heads.size()); ++s) {
    const glm::vec3& head = heads[size_t(s)];
    const int partner = nearest_other(heads, s);
    const std::string letter(1, char('a' + s));
    if (const CameraPreset* close = preset_named(presets, "closeup-" + letter)) {
      rigs.push_back(CameraRig{Shot{ShotKind::closeup, s}, close->world_from_camera.position_m, std::nullopt, close->yfov_rad, s});
    } else {
      const glm::vec3 facing = flat(heads[size_t(partner)] - head);
      rigs.push_back(CameraRig{Shot{ShotKind::closeup, s}, head + kCloseupDistanceM * flat(facing + audience), std::nullopt,
                               kCloseupFovDeg * kRadPerDeg, s});
    }
    const glm::vec3& shoulder = heads[size_t(partner)];
    const glm::vec3 at = shoulder + kBehindM * flat(shoulder - head) + kBesideM * audience + kAboveM * kUp;
    rigs.push_back(CameraRig{Shot{ShotKind::over_shoulder, s}, at, std::nullopt, kShoulderFovDeg * kRadPerDeg, s});
  }
  // The free camera: 1.5 m to the wide camera's right, at its height, looking at the performers.
  const glm::vec3 right = wide->world_from_camera.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 free_at = wide->world_from_camera.position_m + kFreeAsideM * flat(right);
  rigs.push_back(CameraRig{Shot{ShotKind::free}, free_at, look_along(centre - free_at), wide->yfov_rad});
  return rigs;
}

void fly(CameraRig& rig, const Fly& f, double dt_s) {
  if (!rig.fixed_orientation || !f.any()) return;
  const float dt = float(dt_s);
  const glm::quat& q = *rig.fixed_orientation;
  glm::vec3 forward = q * glm::vec3(0.0f, 0.0f, -1.0f);
  rig.position_m += dt * (f.forward_m_s * forward + f.right_m_s * (q * glm::vec3(1.0f, 0.0f, 0.0f)) + f.up_m_s * kUp);
  // Yaw about the world's up, pitch about the camera's right, the pitch kept off the poles.
  const float pitch_now = std::asin(std::clamp(forward.y, -1.0f, 1.0f));
  const float pitch = std::clamp(pitch_now + f.pitch_deg_s * dt * kRadPerDeg, -kMaxPitchRad, kMaxPitchRad);
  const float yaw = std::atan2(-forward.x, -forward.z) + f.yaw_deg_s * dt * kRadPerDeg;
  forward = glm::vec3(-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch));
  rig.fixed_orientation = look_along(forward);
}

const CameraRig& rig_of(const std::vector<CameraRig>& rigs, const Shot& shot) {
  for (const CameraRig& rig : rigs)
    if (rig.shot == shot) return rig;
  throw std::runtime_error("camera rigs: no camera for the shot " + shot_name(shot));
}

void HeadFollow::reset(const glm::vec3& head_m) {
  aim_ = glm::dvec3(head_m);
  velocity_ = glm::dvec3(0.0);
  started_ = true;
}

glm::vec3 HeadFollow::follow(const glm::vec3& head_m, double dt_s) {
  if (!started_) reset(head_m);
  // The critically damped spring's exact step (no overshoot whatever dt): with e = aim − head,
  // e(t) = (e0 + (v0 + ω e0) t) e^(−ωt).
  const glm::dvec3 target(head_m);
  const glm::dvec3 e0 = aim_ - target;
  const glm::dvec3 k = velocity_ + omega_ * e0;
  const double decay = std::exp(-omega_ * dt_s);
  aim_ = target + (e0 + k * dt_s) * decay;
  velocity_ = (velocity_ - omega_ * k * dt_s) * decay;
  return glm::vec3(aim_);
}

}  // namespace mesen::broadcast
