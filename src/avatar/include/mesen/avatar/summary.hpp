// Counts over an avatar (what `mesen avatar-info` prints).
#pragma once

#include <cstddef>

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

struct AvatarCounts {
  std::size_t nodes = 0, meshes = 0, primitives = 0, vertices = 0, triangles = 0;
  std::size_t morph_targets = 0;  // over meshes
  std::size_t materials = 0, mtoon_materials = 0, textures = 0, images = 0, decoded_images = 0;
  std::size_t skins = 0, joints = 0, max_joints_per_skin = 0;
  int max_influences = 0;  // 4 per JOINTS_n/WEIGHTS_n set
};

AvatarCounts count_contents(const AvatarModel& model);

}  // namespace mesen::avatar
