// The SPIR-V of shaders/, compiled by glslangValidator at build time and linked into the
// library, so the renderer never reads shader files at run time.
#pragma once

#include <cstdint>
#include <span>

namespace mesen::render {

std::span<const uint32_t> mesh_vert_spirv();
std::span<const uint32_t> lit_frag_spirv();

}  // namespace mesen::render
