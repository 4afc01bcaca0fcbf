// The broadcast's cameras for a show of N seats: the group shots from the set's camera nodes
// (wide, twoshot; the audience's view from the set's, or made from the wide one at a seated
// spectator's height), and per seat a close-up (the set's closeup-<x> where it has one) and an
// over-the-shoulder shot from behind the performer facing it; last, the free camera the operator
// flies (it starts beside the wide camera, looking at the performers). Every camera but the free
// one stands on the audience's side of the line between the performers (the 180° rule), as the
// set's wide camera; the free one starts there.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "mesen/broadcast/camera_presets.hpp"
#include "mesen/broadcast/shot.hpp"
#include "mesen/render/view.hpp"

namespace mesen::broadcast {

struct CameraRig {
  Shot shot;
  glm::vec3 position_m{0.0f};
  std::optional<glm::quat> fixed_orientation;  // the group shots; the others follow a head
  float yfov_rad = 0.5f;
  int follows_seat = -1;  // closeup and over-the-shoulder: the head they frame
};

// seated_heads_m: each seat's head in the world as its avatar sits at rest. Throws
// std::runtime_error when the set has no camera named wide (the audience side comes from it) or
// fewer than 2 seats are given.
std::vector<CameraRig> camera_rigs(const std::vector<CameraPreset>& presets, std::span<const glm::vec3> seated_heads_m);

// The rig of a shot; throws std::runtime_error naming a shot the rigs lack.
const CameraRig& rig_of(const std::vector<CameraRig>& rigs, const Shot& shot);

// Looking from position so that head sits on the picture's upper third line, centred across
// (the framing of a seated talk-show close-up), +Y up.
glm::quat aim_at_upper_third(const glm::vec3& position_m, const glm::vec3& head_m, float yfov_rad);

// The operator's flying, for the free camera: metres a second along the camera's own forward,
// right and the world's up, and degrees a second of yaw (about the world's up) and pitch.
struct Fly {
  float forward_m_s = 0.0f, right_m_s = 0.0f, up_m_s = 0.0f;
  float yaw_deg_s = 0.0f, pitch_deg_s = 0.0f;
  bool any() const { return forward_m_s != 0 || right_m_s != 0 || up_m_s != 0 || yaw_deg_s != 0 || pitch_deg_s != 0; }
};
// The free rig moved by fly over dt_s; its pitch is kept within ±80° so it never rolls over.
void fly(CameraRig& rig, const Fly& fly, double dt_s);

// A head followed softly: a critically damped spring (no overshoot) that lets tracking noise and
// a performer's small motions through only slowly, and keeps the camera steady.
class HeadFollow {
 public:
  explicit HeadFollow(double settle_s = 0.8) : omega_(4.0 / settle_s) {}
  // Jumps to the head (a cut: the new shot starts framed).
  void reset(const glm::vec3& head_m);
  // Moves toward head over dt_s and returns where the camera aims.
  glm::vec3 follow(const glm::vec3& head_m, double dt_s);
  bool started() const { return started_; }

 private:
  double omega_;
  bool started_ = false;
  glm::dvec3 aim_{0.0}, velocity_{0.0};
};

}  // namespace mesen::broadcast
