// Tangents for normal maps where a file gives none (glTF 2.0 §3.7.2.1 asks the client to make
// them): per vertex, the direction of increasing u on the surface, from each triangle's position
// and UV gradients summed over the triangles round the vertex, made perpendicular to the normal;
// w = ±1, the handedness glTF defines (bitangent = cross(normal, tangent.xyz) · w), the
// bitangent toward the image's top (decreasing v), where a green-up normal map's +Y points. Not
// MikkTSpace, so a map baked with MikkTSpace can shade a little differently at UV seams.
#pragma once

#include <glm/vec4.hpp>

#include <vector>

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

// The primitive's own TANGENT when it has one for every vertex, else made from positions,
// normals and the UV set `uv_set` (0 or 1); vertices without a usable gradient (no UVs,
// degenerate triangles) get a unit vector perpendicular to their normal.
std::vector<glm::vec4> vertex_tangents(const Primitive& primitive, int uv_set = 0);

}  // namespace mesen::avatar
