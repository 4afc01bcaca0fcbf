// Camera presets from the set's camera nodes.
#include "mesen/broadcast/camera_presets.hpp"

#include <algorithm>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

namespace mesen::broadcast {

std::vector<CameraPreset> camera_presets(const show::StudioSet& set) {
  std::vector<CameraPreset> presets;
  for (const show::SetCamera& camera : set.cameras) {
    std::string name = camera.node_name;
    if (name.starts_with("camera_")) name = name.substr(7);
    std::replace(name.begin(), name.end(), '_', '-');
    render::Pose pose;
    pose.position_m = glm::vec3(camera.world_from_camera[3]);
    pose.orientation = glm::normalize(glm::quat_cast(glm::mat3(camera.world_from_camera)));
    presets.push_back({name, pose, camera.yfov_rad});
  }
  return presets;
}

const CameraPreset& find_preset(const std::vector<CameraPreset>& presets, std::string_view name) {
  for (const CameraPreset& p : presets)
    if (p.name == name) return p;
  std::string known;
  for (const CameraPreset& p : presets) known += (known.empty() ? "" : ", ") + p.name;
  throw std::runtime_error("camera '" + std::string(name) + "': the set has no such camera (it has: " +
                           (known.empty() ? "none" : known) + ")");
}

render::View preset_view(const CameraPreset& preset, float aspect_width_over_height) {
  render::View view;
  view.world_from_view = preset.world_from_camera;
  view.fov = render::symmetric_fov(preset.yfov_rad, aspect_width_over_height);
  return view;
}

}  // namespace mesen::broadcast
