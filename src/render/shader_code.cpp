// Wraps the arrays glslangValidator --vn wrote (one header per shader, in the build folder).
#include "shader_code.hpp"

#include "lit.frag.h"
#include "mesh.vert.h"

namespace mesen::render {

std::span<const uint32_t> mesh_vert_spirv() { return mesh_vert; }
std::span<const uint32_t> lit_frag_spirv() { return lit_frag; }

}  // namespace mesen::render
