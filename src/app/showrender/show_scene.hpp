// The talk show as one picture: the set and an avatar in each of (some of) its seats, loaded, posed and handed
// to the renderer. Shared by `mesen render`, `mesen render-bench` and their tests.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesen/avatar/model.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/broadcast/camera_presets.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/show/studio_set.hpp"
#include "show_moment.hpp"

namespace mesen::app {

// The bundled set and avatars (paths into the assets/ found beside the program): the two-seat
// set (studio.glb) or the three-seat one (studio_three.glb); host, guest and, with three seats,
// panelist.
std::string bundled_set_path(int seats = 2);
std::vector<std::string> bundled_avatar_paths(int seats = 2);
// The simulated runtime's scenario for a seat of the bundled show (assets/simxr/seat_<x>.toml).
std::string bundled_scenario_path(int seat);

struct ShowModels {
  show::StudioSet set;
  std::vector<avatar::AvatarModel> avatars;  // avatars[k] sits in seat k
  std::vector<broadcast::CameraPreset> cameras;
};

// Setup: throws naming the file and the problem; more avatars than the set has seats is an error.
ShowModels load_show_models(const std::string& set_path, const std::vector<std::string>& avatar_paths);

struct PoseOptions {
  // A moment of a recorded conversation: the avatars' gaze, lids and mouths then. Without one,
  // they sit still, looking ahead.
  std::optional<ShowMoment> moment;
  std::vector<std::pair<std::string, float>> expressions;  // name → weight 0…1, for every avatar (over the moment's)
  // The eyes relative to the head, each angle over the moment's (the other one kept).
  std::optional<float> look_yaw_deg, look_pitch_deg;
};

// Checks that every avatar has every expression named; throws naming the first that lacks one
// and listing that avatar's expressions.
void check_expressions(const ShowModels& models, const PoseOptions& options);

// Each avatar seated at its seat, at the moment if any, with the expressions and look applied.
// With a moment and seats_at_moment, what each seat does then goes there too.
std::vector<avatar::AvatarPose> seated_poses(const ShowModels& models, const PoseOptions& options,
                                             std::vector<SeatAtMoment>* seats_at_moment = nullptr);

// Uploads the set and the avatars (the set draws as an unskinned avatar at the world origin)
// and returns the scene that places them: instance 0 is the set, instance 1 + k avatar k.
render::Scene upload_show(render::Renderer& renderer, const ShowModels& models,
                          const std::vector<avatar::AvatarPose>& poses);

}  // namespace mesen::app
