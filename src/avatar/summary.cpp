// Counts over a loaded avatar, for `mesen avatar-info` and tests.
#include "mesen/avatar/summary.hpp"

#include <algorithm>

namespace mesen::avatar {

AvatarCounts count_contents(const AvatarModel& model) {
  AvatarCounts c;
  c.nodes = model.nodes.size();
  c.meshes = model.meshes.size();
  for (const Mesh& mesh : model.meshes) {
    c.morph_targets += static_cast<std::size_t>(mesh.morph_target_count);
    for (const Primitive& p : mesh.primitives) {
      ++c.primitives;
      c.vertices += p.positions_m.size();
      if (p.mode == PrimitiveMode::triangles) c.triangles += (p.indices.empty() ? p.positions_m.size() : p.indices.size()) / 3;
      c.max_influences = std::max(c.max_influences, 4 * static_cast<int>(p.joint_sets.size()));
    }
  }
  c.materials = model.materials.size();
  for (const Material& m : model.materials) c.mtoon_materials += m.mtoon ? 1 : 0;
  c.textures = model.textures.size();
  c.images = model.images.size();
  for (const Image& i : model.images) c.decoded_images += i.rgba8.empty() ? 0 : 1;
  c.skins = model.skins.size();
  for (const Skin& s : model.skins) {
    c.joints += s.joints.size();
    c.max_joints_per_skin = std::max(c.max_joints_per_skin, s.joints.size());
  }
  return c;
}

}  // namespace mesen::avatar
