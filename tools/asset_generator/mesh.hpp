// The generator's plain mesh data, in the model frame (glTF: metres, +Y up, avatars face +Z),
// before it is packed into glTF accessors.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace mesen::assets {

// Four joint influences of one vertex; weights sum to 1 (skin_weights.cpp normalizes them).
struct Influences {
  std::array<std::uint8_t, 4> joints{};
  std::array<float, 4> weights{1.0F, 0.0F, 0.0F, 0.0F};
};

struct Primitive {
  int material = 0;  // index into the file's materials
  std::vector<glm::vec3> positions_m;
  std::vector<glm::vec3> normals;
  std::vector<Influences> influences;          // empty for unskinned meshes (the set)
  std::vector<std::uint32_t> indices;          // triangles, counter-clockwise seen from outside
  std::vector<std::vector<glm::vec3>> target_deltas_m;  // one per morph target, per vertex
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<std::string> target_names;  // glTF convention: mesh.extras.targetNames
};

// Triangles without materials, as the mesher makes them.
struct TriangleSoup {
  std::vector<glm::vec3> positions_m;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
};

// Colours are written in sRGB (as an artist picks them) and turned linear for glTF.
struct MaterialSpec {
  std::string name;
  glm::vec3 color_srgb{1.0F};
  glm::vec3 shade_srgb{0.7F};  // MToon's shade colour: the lit colour's darker, cooler twin
  float emissive = 0.0F;       // 0..1 of the colour, for the eyes' catch-lights and the set's lamps
  float roughness = 0.8F;      // the set's plain PBR materials
  float metallic = 0.0F;
};

}  // namespace mesen::assets
