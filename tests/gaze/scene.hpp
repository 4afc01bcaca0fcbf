// Test scenes for the gaze controller: seats placed in the world, the GazeInputs they give, and
// a recorder that runs a controller over virtual time. Shared by the controller tests only.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "mesen/gaze/gaze_controller.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::gaze::testing {

inline constexpr double kPi = std::numbers::pi;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg_) { return deg_ * kPi / 180.0; }

// Everything a controller sees; inputs() points into this object, so keep it alive.
struct Scene {
  std::vector<SeatPoints> seats;
  Pose world_from_torso;
  glm::dvec3 torso_eyes_m{0.0, 0.6, 0.05};
  int self = 0;
  std::optional<glm::dvec3> camera_world_m;
  std::optional<EyeAngles> measured_eyes;

  GazeInputs inputs() const {
    GazeInputs in;
    in.world_from_torso = world_from_torso;
    in.torso_eyes_m = torso_eyes_m;
    in.self_seat = self;
    in.seats = seats;
    in.camera_world_m = camera_world_m;
    in.measured_eyes = measured_eyes;
    return in;
  }
};

// Self (seat 0) sits at the origin facing +Z with its eyes at (0, 1.6, 0.05); the partner's
// face is straight ahead at `distance_m` from those eyes and its chest `chest_drop_m` below.
inline Scene two_facing(double distance_m = 2.0, double chest_drop_m = 0.25) {
  Scene s;
  s.world_from_torso.position_m = {0.0, 1.0, 0.0};
  SeatPoints self;
  self.face_world_m = {0.0, 1.6, 0.05};
  self.chest_world_m = {0.0, 1.3, 0.0};
  SeatPoints partner;
  partner.face_world_m = {0.0, 1.6, 0.05 + distance_m};
  partner.chest_world_m = {0.0, 1.6 - chest_drop_m, 0.05 + distance_m};
  s.seats = {self, partner};
  return s;
}

// Three seats: self at the origin facing +Z, the others 2 m from its eyes at ±side_deg of yaw.
inline Scene three_around(double side_deg = 20.0) {
  Scene s = two_facing();
  SeatPoints left = s.seats[1];
  SeatPoints right = s.seats[1];
  const glm::dvec3 eyes{0.0, 1.6, 0.05};
  const double a = rad(side_deg);
  left.face_world_m = eyes + glm::dvec3{2.0 * std::sin(a), 0.0, 2.0 * std::cos(a)};
  right.face_world_m = eyes + glm::dvec3{-2.0 * std::sin(a), 0.0, 2.0 * std::cos(a)};
  left.chest_world_m = left.face_world_m - glm::dvec3{0.0, 0.25, 0.0};
  right.chest_world_m = right.face_world_m - glm::dvec3{0.0, 0.25, 0.0};
  s.seats = {s.seats[0], left, right};
  return s;
}

inline void set_states(Scene& s, std::initializer_list<SpeechState> states) {
  int k = 0;
  for (SpeechState st : states) s.seats[k++].state = st;
}

struct Frame {
  double t_s = 0.0;
  GazeOutput out;
};

// Runs `c` for `frames` updates of `dt_s`; `before(k, scene)` may change the scene first.
inline std::vector<Frame> record(GazeController& c, Scene& scene, int frames, double dt_s,
                                 const std::function<void(int, Scene&)>& before = {}) {
  std::vector<Frame> out;
  out.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    if (before) before(k, scene);
    const GazeInputs in = scene.inputs();
    out.push_back({(k + 1) * dt_s, c.update(dt_s, in)});
  }
  return out;
}

inline double gaze_yaw(const GazeOutput& o) { return o.head_yaw_deg + o.left_eye.yaw_deg; }
inline double gaze_pitch(const GazeOutput& o) { return o.head_pitch_deg + o.left_eye.pitch_deg; }

}  // namespace mesen::gaze::testing
