// The talk-show set as the show needs it: the set's own model (drawn like an unskinned avatar),
// where each seat puts an avatar's hips, the broadcast camera nodes and the set's key light.
// Read from a plain glTF file (assets/set/studio.glb) through src/avatar's loader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesen/avatar/model.hpp"

namespace mesen::show {

inline constexpr int kSeatCount = 2;
// Node names the set file must have: seat k is seat_names[k], its hips anchor seat_names[k] + "_hips".
inline constexpr std::array<const char*, kSeatCount> seat_names = {"seat_a", "seat_b"};

// A glTF camera node of the set: it looks down its −Z, +Y up (glTF 2.0 §3.10).
struct SetCamera {
  std::string node_name;             // "camera_wide"
  glm::mat4 world_from_camera{1.0f};  // rigid (any scale in the node tree is taken out)
  float yfov_rad = 0.0f;             // the glTF camera's perspective.yfov
};

// The directional light the renderer's one light stands for: the beam of the set's node
// fill_light, else house_light, else from above and in front.
struct SetLight {
  glm::vec3 travel_world{0.0f, -0.77f, -0.64f};  // unit: the way the light goes
  glm::vec3 color{1.0f};                      // linear
};

struct StudioSet {
  avatar::AvatarModel model;  // its nodes' world frame is the set's world (model frame = world)
  // Where seat k's avatar's hips go, facing as the avatar should face (+Z: toward the partner).
  std::array<glm::mat4, kSeatCount> world_from_seat_hips{};
  std::vector<SetCamera> cameras;  // in file order
  SetLight light;
};

// Setup: throws std::runtime_error naming the file and what is missing ("set file 'x.glb': no
// node 'seat_a' …"); the loader's AvatarError for a bad glTF file.
StudioSet load_studio_set(const std::string& path);

// The same from a model already loaded and the yfov of each camera node by node name (as
// set_camera_fovs reads them).
StudioSet studio_set_from_model(avatar::AvatarModel model, const std::vector<std::pair<std::string, float>>& yfov_by_node);

// glTF camera data is not part of src/avatar's model: the yfov of each perspective camera node,
// by node name, read from the file's JSON (a .gltf, or a .glb's JSON chunk). Throws naming the file.
std::vector<std::pair<std::string, float>> set_camera_fovs(const std::string& path);

}  // namespace mesen::show
