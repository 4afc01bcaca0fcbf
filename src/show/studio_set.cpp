// The studio set's anchors found by node name in the set's node tree: seats, cameras, lights.
#include "mesen/show/studio_set.hpp"

#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

namespace mesen::show {
namespace {

int find_node(const avatar::AvatarModel& model, const std::string& name) {
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].name == name) return static_cast<int>(n);
  return -1;
}

// The node's world transform without scale: an anchor is a place and a facing.
glm::mat4 rigid(const glm::mat4& m) {
  const glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])),
                                                              glm::normalize(glm::vec3(m[2])))));
  glm::mat4 r = glm::mat4_cast(q);
  r[3] = m[3];
  return r;
}

const avatar::Node* child_named(const avatar::AvatarModel& model, int parent, const std::string& name) {
  for (const int c : model.nodes[static_cast<size_t>(parent)].children)
    if (model.nodes[static_cast<size_t>(c)].name == name) return &model.nodes[static_cast<size_t>(c)];
  return nullptr;
}

}  // namespace

std::string seat_node_name(int seat) { return std::string("seat_") + static_cast<char>('a' + seat); }

bool looks_like_a_set(const avatar::AvatarModel& model) {
  if (model.humanoid.bone_count() > 0) return false;
  return find_node(model, seat_node_name(0)) >= 0 || find_node(model, seat_node_name(1)) >= 0;
}

StudioSet studio_set_from_model(avatar::AvatarModel model, const SetFileExtras& extras) {
  StudioSet set;
  const std::vector<glm::mat4> world_from_node = avatar::rest_model_from_node(model);
  const std::string file = "set file '" + model.source + "'";
  for (int k = 0; k < kMaxSeats; ++k) {
    const std::string seat = seat_node_name(k);
    const int node = find_node(model, seat);
    if (node < 0 && k >= 2) break;  // the seats after b are as many as the file names
    if (node < 0)
      throw std::runtime_error(file + ": no node '" + seat + "' (each seat is an empty node named seat_a, seat_b with a child " +
                               "<seat>_hips where a seated avatar's hips go; see tools/asset_generator)");
    if (child_named(model, node, seat + "_hips") == nullptr)
      throw std::runtime_error(file + ": node '" + seat + "' has no child '" + seat + "_hips' (where its avatar's hips go)");
    const int hips = find_node(model, seat + "_hips");
    set.world_from_seat_hips.push_back(rigid(world_from_node[static_cast<size_t>(hips)]));
  }
  for (const auto& [name, yfov_rad] : extras.camera_yfov_by_node) {
    const int node = find_node(model, name);
    if (node < 0) continue;  // a camera the loader did not keep cannot be placed
    set.cameras.push_back({name, rigid(world_from_node[static_cast<size_t>(node)]), yfov_rad});
  }
  for (const SetLightSource& source : extras.lights) {
    const int node = find_node(model, source.node_name);
    if (node < 0) continue;
    set.lights.push_back({source, rigid(world_from_node[static_cast<size_t>(node)])});
  }
  set.model = std::move(model);
  return set;
}

StudioSet load_studio_set(const std::string& path) {
  avatar::LoadOptions options;
  return studio_set_from_model(avatar::load_avatar(path, options), read_set_file_extras(path));
}

}  // namespace mesen::show
