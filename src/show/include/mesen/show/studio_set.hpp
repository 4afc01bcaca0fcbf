// The talk-show set as the show needs it: the set's own model (drawn like an unskinned avatar),
// where each seat puts an avatar's hips, the broadcast camera nodes and the set's lights.
// Read from a plain glTF file (assets/set/studio.glb) through src/avatar's loader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesen/avatar/model.hpp"

namespace mesen::show {

// Seat k's node is seat_node_name(k): "seat_a", "seat_b", "seat_c", …; its hips anchor is that
// name + "_hips". A set has seats a, b and as many more as it goes on naming (up to kMaxSeats).
inline constexpr int kMaxSeats = 26;
std::string seat_node_name(int seat);

// A glTF camera node of the set: it looks down its −Z, +Y up (glTF 2.0 §3.10).
struct SetCamera {
  std::string node_name;             // "camera_wide"
  glm::mat4 world_from_camera{1.0f};  // rigid (any scale in the node tree is taken out)
  float yfov_rad = 0.0f;             // the glTF camera's perspective.yfov
};

// A KHR_lights_punctual light of the set file, as the file gives it.
struct SetLightSource {
  enum class Type { directional, point, spot };
  std::string node_name;  // the node that holds it ("key_light_a")
  Type type = Type::point;
  glm::vec3 color{1.0f};     // linear
  float intensity = 1.0f;    // glTF's units: candela (point, spot), lux (directional)
  float range_m = 0.0f;      // 0: unlimited
  float inner_cone_rad = 0.0f;
  float outer_cone_rad = 0.785398f;
};

// A light placed in the set: its node's world transform (rigid); it shines down its −Z.
struct SetLight {
  SetLightSource source;
  glm::mat4 world_from_light{1.0f};

  glm::vec3 position_world() const { return glm::vec3(world_from_light[3]); }
  glm::vec3 beam_world() const { return -glm::vec3(world_from_light[2]); }
};

struct StudioSet {
  avatar::AvatarModel model;  // its nodes' world frame is the set's world (model frame = world)
  // Where seat k's avatar's hips go, facing as the avatar should face (+Z: toward the partners);
  // one per seat the set has (at least two).
  std::vector<glm::mat4> world_from_seat_hips;
  int seats() const { return static_cast<int>(world_from_seat_hips.size()); }
  std::vector<SetCamera> cameras;  // in file order
  std::vector<SetLight> lights;    // in file order
};

// What src/avatar's model leaves out of a glTF file and the set needs, read from the file's
// JSON (a .gltf, or a .glb's JSON chunk): the yfov of each perspective camera node by node name,
// and the KHR_lights_punctual light of each node that has one. Throws std::runtime_error naming
// the file, the node and the problem (a camera or light index past the end, an orthographic
// camera, a light of unknown type, cones outside 0 ≤ inner < outer ≤ π/2, …).
struct SetFileExtras {
  std::vector<std::pair<std::string, float>> camera_yfov_by_node;
  std::vector<SetLightSource> lights;
};
SetFileExtras read_set_file_extras(const std::string& path);

// Setup: throws std::runtime_error naming the file and what is missing ("set file 'x.glb': no
// node 'seat_a' …"); the loader's AvatarError for a bad glTF file.
StudioSet load_studio_set(const std::string& path);

// Whether a loaded file is a set rather than an avatar: no humanoid bones and a seat_a or seat_b
// node (what avatar-info and render --avatar tell the user when given the set).
bool looks_like_a_set(const avatar::AvatarModel& model);

// The same from a model already loaded and its file's extras (cameras and lights whose node the
// loader did not keep are left out).
StudioSet studio_set_from_model(avatar::AvatarModel model, const SetFileExtras& extras);

}  // namespace mesen::show
