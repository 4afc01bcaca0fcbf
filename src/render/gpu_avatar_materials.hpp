// The textures, samplers and descriptor sets of an avatar's materials (gpu_avatar.hpp).
#pragma once

#include "gpu_avatar.hpp"

#include <optional>
#include <string>

namespace mesen::render {

// Uploads the images the materials use (colour textures as sRGB, data textures as linear: glTF
// 2.0 §3.9), makes a sampler per glTF texture and writes the avatar's and each material's
// descriptor set into `gpu`. `name` names the avatar in errors.
void bind_materials(Device& device, const AvatarPipeline& pipeline, const avatar::AvatarModel& model, GpuAvatar& gpu,
                    const std::string& name);

// glTF sampler codes (glTF 2.0 §5.26) as Vulkan's; -1 (unset) filters linearly. The mip mode of
// a minification filter: none for NEAREST and LINEAR (level 0 only), else nearest or linear
// between levels; unset, linear (trilinear with the linear filter).
VkFilter filter_from_gltf(int code);
std::optional<VkSamplerMipmapMode> mipmap_mode_from_gltf(int code);
VkSamplerAddressMode address_mode_from_gltf(int code);

}  // namespace mesen::render
