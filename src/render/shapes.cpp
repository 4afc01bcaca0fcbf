// Box and plane meshes (shapes.hpp): four vertices per face so each face has its own normal.
#include "mesen/render/shapes.hpp"

#include <glm/geometric.hpp>

namespace mesen::render {
namespace {

// A quad with centre c, spanned by half-edges a and b, normal a × b (so a → b turns
// counter-clockwise seen from the front).
void add_quad(Mesh& mesh, const glm::vec3& c, const glm::vec3& a, const glm::vec3& b) {
  const auto base = static_cast<uint32_t>(mesh.positions_object.size());
  const glm::vec3 n = glm::normalize(glm::cross(a, b));
  for (const glm::vec3 corner : {c - a - b, c + a - b, c + a + b, c - a + b}) {
    mesh.positions_object.push_back(corner);
    mesh.normals_object.push_back(n);
  }
  for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

}  // namespace

Mesh make_box(const glm::vec3& size_m) {
  const glm::vec3 h = 0.5f * size_m;
  const glm::vec3 x(h.x, 0, 0), y(0, h.y, 0), z(0, 0, h.z);
  Mesh mesh;
  add_quad(mesh, x, -z, y);   // +X
  add_quad(mesh, -x, z, y);   // −X
  add_quad(mesh, y, z, x);    // +Y
  add_quad(mesh, -y, x, z);   // −Y
  add_quad(mesh, z, x, y);    // +Z
  add_quad(mesh, -z, -x, y);  // −Z
  return mesh;
}

Mesh make_ground_plane(float size_m) {
  const float h = 0.5f * size_m;
  Mesh mesh;
  add_quad(mesh, glm::vec3(0.0f), glm::vec3(0, 0, h), glm::vec3(h, 0, 0));
  return mesh;
}

}  // namespace mesen::render
