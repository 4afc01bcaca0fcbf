// Reading glTF accessors (glTF 2.0 §3.6) with every offset, stride and count checked against
// the buffers actually there, sparse accessors applied, and normalised integers converted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "load_context.hpp"

namespace mesen::avatar::detail {

struct DecodedAccessor {
  int components = 0;  // per element: 1 (SCALAR) … 16 (MAT4)
  std::size_t count = 0;
  int component_type = 0;
  std::vector<double> values;  // count * components, element by element
  double at(std::size_t element, int component) const { return values[element * components + component]; }
};

// `what` says who reads it ("mesh 2 primitive 0 POSITION"), for messages.
DecodedAccessor decode_accessor(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);

std::vector<glm::vec2> read_vec2s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);
std::vector<glm::vec3> read_vec3s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);
// VEC4, or VEC3 with w = `w_if_vec3` (COLOR_0 may be RGB).
std::vector<glm::vec4> read_vec4s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what,
                                  float w_if_vec3 = 1.0f);
std::vector<glm::mat4> read_mat4s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);
// Unsigned integer scalars (indices): UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT.
std::vector<std::uint32_t> read_indices(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);
// JOINTS_n: VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT.
std::vector<glm::u16vec4> read_joints(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what);

// Bytes [offset, offset+length) of buffer view `view`, checked against its buffer; `what` for messages.
std::vector<std::uint8_t> buffer_view_bytes(LoadContext& ctx, const tinygltf::Model& model, int view, const std::string& what);

}  // namespace mesen::avatar::detail
