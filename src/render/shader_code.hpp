// The SPIR-V of shaders/, compiled by glslangValidator at build time and linked into the
// library, so the renderer never reads shader files at run time.
#pragma once

#include "mesen/render/handles.hpp"

#include <cstdint>
#include <span>

namespace mesen::render {

std::span<const uint32_t> mesh_vert_spirv();
std::span<const uint32_t> lit_frag_spirv();
std::span<const uint32_t> avatar_vert_spirv();
std::span<const uint32_t> mtoon_frag_spirv();
std::span<const uint32_t> pbr_frag_spirv();
std::span<const uint32_t> caster_frag_spirv();
std::span<const uint32_t> skin_comp_spirv();
std::span<const uint32_t> dissolve_vert_spirv();
std::span<const uint32_t> dissolve_frag_spirv();

// A shader module of this code; `what` names it in errors ("vkCreateShaderModule (lit.frag)").
UniqueShaderModule make_shader_module(VkDevice device, std::span<const uint32_t> spirv, const char* what);

}  // namespace mesen::render
