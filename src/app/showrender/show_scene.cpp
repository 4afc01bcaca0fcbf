// Loading, seating and uploading the talk show.
#include "show_scene.hpp"

#include <stdexcept>

#include "cli/usage_error.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/show/seating.hpp"
#include "set_lighting.hpp"
#include "showrender/data_dir.hpp"

namespace mesen::app {

std::string bundled_set_path(int seats) {
  return asset_dir().string() + (seats == 3 ? "/set/studio_three.glb" : "/set/studio.glb");
}
std::string bundled_scenario_path(int seat) {
  return asset_dir().string() + "/simxr/seat_" + char('a' + seat) + ".toml";
}

std::vector<std::string> bundled_avatar_paths(int seats) {
  std::vector<std::string> paths = {asset_dir().string() + "/avatars/host.vrm", asset_dir().string() + "/avatars/guest.vrm"};
  if (seats >= 3) paths.push_back(asset_dir().string() + "/avatars/panelist.vrm");
  return paths;
}

ShowModels load_show_models(const std::string& set_path, const std::vector<std::string>& avatar_paths) {
  ShowModels models{cli::reading_input([&] { return show::load_studio_set(set_path); }), {}, {}};
  if (avatar_paths.size() > static_cast<size_t>(models.set.seats()))
    throw cli::UsageError("--avatar given " + std::to_string(avatar_paths.size()) + " times: the set '" + set_path +
                          "' has " + std::to_string(models.set.seats()) + " seats");
  for (const std::string& path : avatar_paths) {
    models.avatars.push_back(cli::reading_input([&] { return avatar::load_avatar(path); }));
    if (show::looks_like_a_set(models.avatars.back()))
      throw cli::UsageError("--avatar '" + path + "': this is a set (it has seat nodes and no humanoid bones), not an "
                            "avatar; give it with --set");
  }
  models.cameras = broadcast::camera_presets(models.set);
  return models;
}

void check_expressions(const ShowModels& models, const PoseOptions& options) {
  for (const avatar::AvatarModel& model : models.avatars) {
    for (const auto& [name, weight] : options.expressions) {
      if (model.find_expression(name) >= 0) continue;
      std::string known;
      for (const avatar::Expression& e : model.expressions) known += (known.empty() ? "" : " ") + e.name;
      throw cli::UsageError("--expression '" + name + "': avatar '" + model.source + "' has no such expression (it has: " +
                               (known.empty() ? "none" : known) + ")");
    }
  }
}

std::vector<avatar::AvatarPose> seated_poses(const ShowModels& models, const PoseOptions& options,
                                             std::vector<SeatAtMoment>* seats_at_moment) {
  std::vector<avatar::AvatarPose> poses;
  for (size_t k = 0; k < models.avatars.size(); ++k) {
    avatar::AvatarPose pose;
    pose.world_from_model = show::world_from_model_at_seat(models.avatars[k], models.set.world_from_seat_hips[k]);
    show::add_seated_pose(pose);
    poses.push_back(pose);
  }
  if (options.moment) {
    std::vector<SeatAtMoment> seats = pose_at_moment(models.set, models.avatars, poses, *options.moment);
    if (seats_at_moment != nullptr) *seats_at_moment = std::move(seats);
  }
  for (avatar::AvatarPose& pose : poses) {
    for (const auto& [name, weight] : options.expressions) pose.expression_weights[name] = weight;
    if (options.look_yaw_deg || options.look_pitch_deg) {
      avatar::LookAngles look = pose.look.value_or(avatar::LookAngles{});
      if (options.look_yaw_deg) look.yaw_deg = *options.look_yaw_deg;
      if (options.look_pitch_deg) look.pitch_deg = *options.look_pitch_deg;
      pose.look = look;
    }
  }
  return poses;
}

render::Scene upload_show(render::Renderer& renderer, const ShowModels& models, const std::vector<avatar::AvatarPose>& poses) {
  render::Scene scene;
  // The set never moves: the renderer keeps its shadow and draws its depth first (fixed).
  scene.avatars.push_back({renderer.add_avatar(models.set.model), avatar::AvatarPose{}, true});
  for (size_t k = 0; k < models.avatars.size(); ++k)
    scene.avatars.push_back({renderer.add_avatar(models.avatars[k]), poses.at(k)});
  light_the_set(models.set, scene);
  // What the spots do not reach, bounce light from the stage and the walls: a dim ambient.
  scene.light.ambient = glm::vec3(0.12f);
  scene.clear_color = {0.01f, 0.01f, 0.015f, 1.0f};
  return scene;
}

}  // namespace mesen::app
