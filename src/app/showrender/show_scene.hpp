// The talk show as one picture: the set and up to two seated avatars, loaded, posed and handed
// to the renderer. Shared by `mesen render`, `mesen render-bench` and their tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/broadcast/camera_presets.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/show/studio_set.hpp"

namespace mesen::app {

// The bundled set and avatars (absolute paths into the source tree's assets/).
std::string bundled_set_path();
std::vector<std::string> bundled_avatar_paths();  // host, guest

struct ShowModels {
  show::StudioSet set;
  std::vector<avatar::AvatarModel> avatars;  // avatars[k] sits in seat k
  std::vector<broadcast::CameraPreset> cameras;
};

// Setup: throws naming the file and the problem; more than two avatars is an error.
ShowModels load_show_models(const std::string& set_path, const std::vector<std::string>& avatar_paths);

struct PoseOptions {
  std::vector<std::pair<std::string, float>> expressions;  // name → weight 0…1, for every avatar
  avatar::LookAngles look;                                 // eyes relative to the head
  double time_s = 0.0;  // the pose is static for now: idle motion comes with the show's clock
};

// Checks that every avatar has every expression named; throws naming the first that lacks one
// and listing that avatar's expressions.
void check_expressions(const ShowModels& models, const PoseOptions& options);

// Each avatar seated at its seat, with the expressions and look applied.
std::vector<avatar::AvatarPose> seated_poses(const ShowModels& models, const PoseOptions& options);

// Uploads the set and the avatars (the set draws as an unskinned avatar at the world origin)
// and returns the scene that places them: instance 0 is the set, instance 1 + k avatar k.
render::Scene upload_show(render::Renderer& renderer, const ShowModels& models,
                          const std::vector<avatar::AvatarPose>& poses);

}  // namespace mesen::app
