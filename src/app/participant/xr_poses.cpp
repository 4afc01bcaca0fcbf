#include "participant/xr_poses.hpp"

namespace mesen::app {

gaze::Pose to_pose(const XrPosef& p) {
  return {{p.position.x, p.position.y, p.position.z},
          glm::normalize(glm::dquat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z))};
}

show::TrackingSample tracking_sample(double time_s, const std::optional<XrPosef>& head, const xr::ControlsState& controls) {
  show::TrackingSample s;
  s.time_s = time_s;
  if (head) s.head = to_pose(*head);
  if (controls.chest) s.chest = to_pose(*controls.chest);
  if (controls.hands[0].grip) s.left_grip = to_pose(*controls.hands[0].grip);
  if (controls.hands[1].grip) s.right_grip = to_pose(*controls.hands[1].grip);
  s.left = {controls.hands[0].trigger, controls.hands[0].squeeze};
  s.right = {controls.hands[1].trigger, controls.hands[1].squeeze};
  if (head && controls.gaze) {
    // The gaze's −Z in the head's frame.
    const gaze::Pose h = to_pose(*head), g = to_pose(*controls.gaze);
    s.gaze_in_head = glm::normalize(glm::inverse(h.orientation) * (g.orientation * glm::dvec3(0, 0, -1)));
  }
  return s;
}

render::View eye_view(const XrView& eye, const glm::dmat4& world_from_stage, uint32_t layer) {
  const gaze::Pose p = to_pose(eye.pose);
  const glm::dquat rotation = glm::quat_cast(glm::dmat3(world_from_stage));
  render::View v;
  v.world_from_view.position_m = glm::vec3(world_from_stage * glm::dvec4(p.position_m, 1.0));
  v.world_from_view.orientation = glm::quat(glm::normalize(rotation * p.orientation));
  v.fov = {eye.fov.angleLeft, eye.fov.angleRight, eye.fov.angleUp, eye.fov.angleDown};
  v.near_m = 0.05f;
  v.far_m = 100.0f;
  v.target_layer = layer;
  return v;
}

}  // namespace mesen::app
