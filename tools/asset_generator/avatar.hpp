// One default avatar, from spec to VRM 1.0 file.
#pragma once

#include <cstdint>
#include <vector>

#include "body.hpp"
#include "character.hpp"
#include "mesh.hpp"
#include "skeleton.hpp"

namespace mesen::assets {

struct BuiltAvatar {
  CharacterSpec spec;
  Landmarks landmarks;
  Skeleton skeleton;
  std::vector<Mesh> meshes;  // body, head, eyes, eyelids, mouth (AvatarMesh order)
};

enum class AvatarMesh : int { body, head, eyes, eyelids, mouth, count };

BuiltAvatar build_avatar(const CharacterSpec& spec);

// The .vrm file: GLB with VRMC_vrm and VRMC_materials_mtoon.
std::vector<std::uint8_t> avatar_vrm_bytes(const BuiltAvatar& avatar);

}  // namespace mesen::assets
