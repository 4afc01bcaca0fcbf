// The broadcast shots a set offers: each glTF camera node named camera_<shot> becomes the preset
// <shot> with underscores as hyphens (camera_closeup_a → closeup-a), and the View it gives.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mesen/render/view.hpp"
#include "mesen/show/studio_set.hpp"

namespace mesen::broadcast {

struct CameraPreset {
  std::string name;  // "wide", "twoshot", "closeup-a", …
  render::Pose world_from_camera;
  float yfov_rad = 0.0f;
};

// In the set's file order. Camera nodes not named camera_* keep their node name.
std::vector<CameraPreset> camera_presets(const show::StudioSet& set);

// The preset of that name; throws std::runtime_error naming it and listing the known ones.
const CameraPreset& find_preset(const std::vector<CameraPreset>& presets, std::string_view name);
// The result refers into presets: a temporary list would leave it dangling.
const CameraPreset& find_preset(std::vector<CameraPreset>&& presets, std::string_view name) = delete;

// The view the preset gives for a picture of this aspect (the vertical field of view is the
// camera's; the horizontal one follows the picture, as glTF 2.0 §3.10.2 has it when the
// viewport's aspect differs from aspectRatio).
render::View preset_view(const CameraPreset& preset, float aspect_width_over_height);

}  // namespace mesen::broadcast
