// Wraps the arrays glslangValidator --vn wrote (one header per shader, in the build folder).
#include "shader_code.hpp"

#include "mesen/render/vk_check.hpp"

#include "avatar.vert.h"
#include "caster.frag.h"
#include "dissolve.frag.h"
#include "dissolve.vert.h"
#include "lit.frag.h"
#include "mesh.vert.h"
#include "mtoon.frag.h"
#include "pbr.frag.h"
#include "skin.comp.h"

namespace mesen::render {

std::span<const uint32_t> mesh_vert_spirv() { return mesh_vert; }
std::span<const uint32_t> lit_frag_spirv() { return lit_frag; }
std::span<const uint32_t> avatar_vert_spirv() { return avatar_vert; }
std::span<const uint32_t> mtoon_frag_spirv() { return mtoon_frag; }
std::span<const uint32_t> pbr_frag_spirv() { return pbr_frag; }
std::span<const uint32_t> caster_frag_spirv() { return caster_frag; }
std::span<const uint32_t> skin_comp_spirv() { return skin_comp; }
std::span<const uint32_t> dissolve_vert_spirv() { return dissolve_vert; }
std::span<const uint32_t> dissolve_frag_spirv() { return dissolve_frag; }

UniqueShaderModule make_shader_module(VkDevice device, std::span<const uint32_t> spirv, const char* what) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  vk_check(vkCreateShaderModule(device, &info, nullptr, &module), what);
  return UniqueShaderModule(device, module);
}

}  // namespace mesen::render
