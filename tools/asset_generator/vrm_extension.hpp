// The VRMC_vrm 1.0 extension object of a default avatar: meta, humanoid, lookAt, expressions,
// firstPerson (VRM 1.0 specification, VRMC_vrm-1.0/README.md and its sub-pages).
#pragma once

#include <tiny_gltf.h>

#include "avatar.hpp"

namespace mesen::assets {

// Node indices of the avatar's meshes in the file; bone k is node k.
struct AvatarNodes {
  int body = -1, head = -1, eyes = -1, eyelids = -1, mouth = -1;
};

tinygltf::Value vrm_extension(const BuiltAvatar& avatar, const AvatarNodes& nodes);

}  // namespace mesen::assets
