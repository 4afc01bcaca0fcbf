// Tangents made for normal maps (tangents.hpp): along increasing u, perpendicular to the normal,
// with glTF's handedness; the file's own kept; something sensible without UVs.
#include "mesen/avatar/tangents.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace mesen::avatar {
namespace {

// A unit quad in the XY plane facing +Z, two triangles, UVs from `uv_of(x, y)`.
Primitive quad(glm::vec2 (*uv_of)(float, float)) {
  Primitive p;
  p.positions_m = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  p.normals.assign(4, glm::vec3(0, 0, 1));
  for (const glm::vec3& v : p.positions_m) p.uv0.push_back(uv_of(v.x, v.y));
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

TEST(Tangents, UAlongXGivesTangentXWithTheBitangentTowardTheImagesTop) {
  // glTF's UV origin is the image's top left, v growing down: with v = −y the image's top is +Y,
  // where cross(N, T) = cross(+Z, +X) points already: handedness +1.
  const std::vector<glm::vec4> t = vertex_tangents(quad([](float x, float y) { return glm::vec2(x, -y); }));
  ASSERT_EQ(t.size(), 4u);
  for (const glm::vec4& v : t) {
    EXPECT_NEAR(v.x, 1.0f, 1e-5f);
    EXPECT_NEAR(v.y, 0.0f, 1e-5f);
    EXPECT_NEAR(v.z, 0.0f, 1e-5f);
    EXPECT_EQ(v.w, 1.0f);
  }
  // v = +y: the image upside down on the quad, the same tangent, the other hand.
  EXPECT_EQ(vertex_tangents(quad([](float x, float y) { return glm::vec2(x, y); }))[0].w, -1.0f);
}

TEST(Tangents, AMirroredUFlipsTheTangent) {
  const std::vector<glm::vec4> t = vertex_tangents(quad([](float x, float y) { return glm::vec2(-x, -y); }));
  EXPECT_NEAR(t[2].x, -1.0f, 1e-5f);
  // The bitangent cross(N, T)·w must still point to the image's top (+Y): cross(+Z, −X) = −Y, so
  // w = −1.
  EXPECT_EQ(t[2].w, -1.0f);
}

TEST(Tangents, TheFilesOwnAreKeptAndNoUvsGiveAPerpendicular) {
  Primitive p = quad([](float x, float y) { return glm::vec2(x, y); });
  p.tangents.assign(4, glm::vec4(0, 1, 0, -1));
  EXPECT_EQ(vertex_tangents(p)[1], glm::vec4(0, 1, 0, -1));
  p.tangents.clear();
  p.uv0.clear();
  for (const glm::vec4& v : vertex_tangents(p)) {
    EXPECT_NEAR(glm::length(glm::vec3(v)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(v), glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace mesen::avatar
