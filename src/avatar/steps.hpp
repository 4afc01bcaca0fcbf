// The loader's steps, each in its own file, in the order load.cpp runs them.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "load_context.hpp"
#include "mesen/avatar/model.hpp"

namespace mesen::avatar::detail {

// gltf_file.cpp: bytes → tinygltf::Model (GLB or JSON) and the JSON document itself (`json`),
// which the VRM steps read: tinygltf's Values drop nulls and empty arrays and wrap big
// integers, so a damaged VRM block could read as a different valid one. `base_dir` empty: no
// external files.
tinygltf::Model parse_gltf(LoadContext& ctx, std::span<const std::uint8_t> bytes, const std::string& base_dir,
                           nlohmann::json& json);

// gltf_schema.cpp: the core glTF properties' JSON types (tinygltf skips wrong ones silently).
nlohmann::json check_gltf_json_types(LoadContext& ctx, std::span<const std::uint8_t> json_text);

// json_depth.cpp: the deepest nesting of arrays and objects in JSON text (strings skipped).
int json_nesting_depth(std::span<const std::uint8_t> text);

// nodes.cpp: nodes, the tree (one parent each, no cycles), scene roots and order.
void convert_nodes(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out);
// meshes.cpp: meshes and their primitives, with every index checked.
void convert_meshes(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out);
// materials.cpp: PBR, unlit and VRMC_materials_mtoon (VRM 0.x MToon in vrm0.cpp).
void convert_materials(LoadContext& ctx, const tinygltf::Model& in, const nlohmann::json& json, AvatarModel& out);
// images.cpp: textures, samplers, images (encoded bytes, decoded RGBA8 when asked).
void convert_textures(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out);
// skins.cpp: skins, and every skinned mesh's joint indices against its skin.
void convert_skins(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out);
// vrm1.cpp / vrm0.cpp: the VRM extension, when present.
void convert_vrm1(LoadContext& ctx, const nlohmann::json& vrm, AvatarModel& out);
void convert_vrm0(LoadContext& ctx, const nlohmann::json& vrm, AvatarModel& out);
// humanoid_names.cpp: a plain glTF file's bones from names or a mapping.
void map_humanoid_by_names(LoadContext& ctx, AvatarModel& out);

}  // namespace mesen::avatar::detail
