// The coarser levels (simplify.hpp): flat parts collapse, borders and seams stay, a bent joint
// keeps its shape (and would not without the weights' limit), morphed primitives are left alone,
// the bundled avatars' meshes shrink within the error they were given.
#include "mesen/avatar/simplify.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"

namespace mesen::avatar {
namespace {

// An n × n grid of quads over the unit square in the XY plane, facing +Z, UVs its XY.
Primitive grid(int n) {
  Primitive p;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const glm::vec2 at{float(x) / float(n), float(y) / float(n)};
      p.positions_m.emplace_back(at, 0.0f);
      p.normals.emplace_back(0.0f, 0.0f, 1.0f);
      p.uv0.push_back(at);
    }
  const auto v = [n](int x, int y) { return std::uint32_t(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) p.indices.insert(p.indices.end(), {v(x, y), v(x + 1, y), v(x + 1, y + 1), v(x, y), v(x + 1, y + 1), v(x, y + 1)});
  return p;
}

double area_of(const Primitive& p, const std::vector<std::uint32_t>& indices) {
  double area = 0.0;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3 a = p.positions_m[indices[t]], b = p.positions_m[indices[t + 1]], c = p.positions_m[indices[t + 2]];
    area += 0.5 * double(glm::length(glm::cross(b - a, c - a)));
  }
  return area;
}

// A 1 m tube of radius 6 cm up +Y, open at both ends, skinned to joint 0 below and joint 1 above
// with the weights changing linearly over the middle 20 cm (a knee).
constexpr float kTubeLengthM = 1.0f, kTubeRadiusM = 0.06f, kBandM = 0.2f;
Primitive tube() {
  constexpr int rings = 100, segments = 48;
  Primitive p;
  p.joint_sets.resize(1);
  p.weight_sets.resize(1);
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float y = kTubeLengthM * float(r) / float(rings);
      const float a = 2.0f * 3.14159265f * float(s) / float(segments);
      const glm::vec3 out{std::sin(a), 0.0f, std::cos(a)};
      p.positions_m.push_back(glm::vec3(0.0f, y, 0.0f) + kTubeRadiusM * out);
      p.normals.push_back(out);
      const float upper = std::clamp((y - 0.5f * (kTubeLengthM - kBandM)) / kBandM, 0.0f, 1.0f);
      p.joint_sets[0].emplace_back(0, 1, 0, 0);
      p.weight_sets[0].emplace_back(1.0f - upper, upper, 0.0f, 0.0f);
    }
  const auto v = [](int r, int s) { return std::uint32_t(r * segments + (s % segments)); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
      p.indices.insert(p.indices.end(), {v(r, s), v(r, s + 1), v(r + 1, s + 1), v(r, s), v(r + 1, s + 1), v(r + 1, s)});
  return p;
}

// The tube bent 90° forward at its middle, by linear blend skinning.
std::vector<glm::vec3> bent(const Primitive& p) {
  const glm::vec3 knee{0.0f, 0.5f * kTubeLengthM, 0.0f};
  const glm::mat4 upper = glm::translate(glm::mat4(1.0f), knee) *
                          glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f)) *
                          glm::translate(glm::mat4(1.0f), -knee);
  std::vector<glm::vec3> out;
  for (std::size_t v = 0; v < p.positions_m.size(); ++v) {
    const float w1 = p.weight_sets[0][v][1];
    out.push_back((1.0f - w1) * p.positions_m[v] + w1 * glm::vec3(upper * glm::vec4(p.positions_m[v], 1.0f)));
  }
  return out;
}

float distance_to_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float n2 = glm::dot(n, n);
  if (n2 > 0.0f) {
    const glm::vec3 q = p - n * (glm::dot(p - a, n) / n2);  // in the plane
    const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0f && glm::dot(glm::cross(c - b, q - b), n) >= 0.0f &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0.0f;
    if (inside) return glm::length(p - q);
  }
  const auto to_segment = [p](glm::vec3 s, glm::vec3 e) {
    const glm::vec3 d = e - s;
    const float t = glm::dot(d, d) > 0.0f ? std::clamp(glm::dot(p - s, d) / glm::dot(d, d), 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (s + t * d));
  };
  return std::min({to_segment(a, b), to_segment(b, c), to_segment(c, a)});
}

// The farthest any of the original vertices (every `step`-th) lies from the coarse surface,
// both at `positions`.
float farthest_from(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& coarse, std::size_t step) {
  float farthest = 0.0f;
  for (std::size_t v = 0; v < positions.size(); v += step) {
    float nearest = 1e9f;
    for (std::size_t t = 0; t + 2 < coarse.size(); t += 3)
      nearest = std::min(nearest, distance_to_triangle(positions[v], positions[coarse[t]], positions[coarse[t + 1]], positions[coarse[t + 2]]));
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

TEST(Simplify, AFlatGridCollapsesToAFewTrianglesCoveringTheSameSquare) {
  const Primitive p = grid(30);
  const std::vector<std::uint32_t> coarse = simplified_indices(p);
  ASSERT_EQ(coarse.size() % 3, 0u);
  EXPECT_LT(coarse.size() / 3, p.indices.size() / 3 / 5);  // 1 800 triangles to under 360
  EXPECT_NEAR(area_of(p, coarse), 1.0, 1e-4);                // no hole, no fold
  for (std::size_t t = 0; t + 2 < coarse.size(); t += 3) {  // every triangle still faces +Z
    const glm::vec3 a = p.positions_m[coarse[t]], b = p.positions_m[coarse[t + 1]], c = p.positions_m[coarse[t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
  }
  // The border stays: every vertex on the square's edge is still used.
  const std::set<std::uint32_t> used(coarse.begin(), coarse.end());
  for (std::uint32_t v = 0; v < p.positions_m.size(); ++v) {
    const glm::vec3 at = p.positions_m[v];
    if (at.x == 0.0f || at.y == 0.0f || at.x == 1.0f || at.y == 1.0f) {
      EXPECT_TRUE(used.count(v)) << "border vertex " << v;
    }
  }
}

TEST(Simplify, ASeamsVerticesStay) {
  // The grid's middle column of vertices doubled, the right half's copies with other UVs: a seam.
  Primitive p = grid(20);
  const auto n = std::uint32_t(p.positions_m.size());
  std::vector<std::uint32_t> twin(n, 0);
  for (std::uint32_t v = 0; v < n; ++v)
    if (p.positions_m[v].x == 0.5f) {
      twin[v] = std::uint32_t(p.positions_m.size());
      p.positions_m.push_back(p.positions_m[v]);
      p.normals.push_back(p.normals[v]);
      p.uv0.push_back(p.uv0[v] + glm::vec2(0.25f, 0.0f));
    }
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const float cx = (p.positions_m[p.indices[t]].x + p.positions_m[p.indices[t + 1]].x + p.positions_m[p.indices[t + 2]].x) / 3.0f;
    if (cx > 0.5f)
      for (std::size_t k = t; k < t + 3; ++k)
        if (p.positions_m[p.indices[k]].x == 0.5f) p.indices[k] = twin[p.indices[k]];
  }
  const std::vector<std::uint32_t> coarse = simplified_indices(p);
  EXPECT_LT(coarse.size(), p.indices.size() / 3);
  const std::set<std::uint32_t> used(coarse.begin(), coarse.end());
  for (std::uint32_t v = 0; v < p.positions_m.size(); ++v)
    if (p.positions_m[v].x == 0.5f) {
      EXPECT_TRUE(used.count(v)) << "seam vertex " << v;
    }
  EXPECT_NEAR(area_of(p, coarse), 1.0, 1e-4);
}

TEST(Simplify, ABentKneeKeepsItsShapeBecauseOfTheWeightsLimit) {
  const Primitive p = tube();
  const SimplifyLimits limits;
  const std::vector<std::uint32_t> coarse = simplified_indices(p, limits);
  EXPECT_LT(coarse.size(), p.indices.size() / 3);  // under a third of the triangles
  const float straight_error_m = farthest_from(p.positions_m, coarse, 7);
  const float bent_error_m = farthest_from(bent(p), coarse, 7);  // bent 90° at the knee
  // Without the limit the straight tube simplifies over the knee, and bent it loses its corner.
  SimplifyLimits no_weight_limit = limits;
  no_weight_limit.follow_skin_weights = false;
  const std::vector<std::uint32_t> unaware = simplified_indices(p, no_weight_limit);
  const float unaware_bent_error_m = farthest_from(bent(p), unaware, 7);
  std::printf("tube: %zu triangles, %zu coarse: %.1f mm off straight, %.1f mm bent; without the weights' limit %zu, "
              "%.1f mm bent\n",
              p.indices.size() / 3, coarse.size() / 3, 1000.0f * straight_error_m, 1000.0f * bent_error_m,
              unaware.size() / 3, 1000.0f * unaware_bent_error_m);
  EXPECT_LT(straight_error_m, limits.max_error_m);
  EXPECT_LT(bent_error_m, 2.0f * limits.max_error_m);  // the bind pose's error, and the bend's
  EXPECT_GT(unaware_bent_error_m, 3.0f * bent_error_m);
}

TEST(Simplify, MorphedPrimitivesAndOtherModesAreLeftAsTheyAre) {
  Primitive p = grid(10);
  p.morph_targets.resize(1);
  EXPECT_EQ(simplified_indices(p), p.indices);
  Primitive lines = grid(10);
  lines.mode = PrimitiveMode::lines;
  EXPECT_EQ(simplified_indices(lines), lines.indices);
  Primitive unindexed;
  unindexed.positions_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  EXPECT_EQ(simplified_indices(unindexed), (std::vector<std::uint32_t>{0, 1, 2}));
}

// Each skinned primitive's vertices seated (thighs forward, shins down, upper arms down and
// forearms forward), by linear blend skinning as the renderer does.
std::vector<std::vector<glm::vec3>> seated_positions(const AvatarModel& model, const Mesh& mesh, int skin) {
  AvatarPose pose;
  for (const HumanoidBone b : {HumanoidBone::leftUpperLeg, HumanoidBone::rightUpperLeg})
    pose.set_rotation(b, glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)));
  for (const HumanoidBone b : {HumanoidBone::leftLowerLeg, HumanoidBone::rightLowerLeg})
    pose.set_rotation(b, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)));
  pose.set_rotation(HumanoidBone::leftUpperArm, glm::angleAxis(glm::radians(75.0f), glm::vec3(0, 0, 1)));
  pose.set_rotation(HumanoidBone::rightUpperArm, glm::angleAxis(glm::radians(-75.0f), glm::vec3(0, 0, 1)));
  for (const HumanoidBone b : {HumanoidBone::leftLowerArm, HumanoidBone::rightLowerArm})
    pose.set_rotation(b, glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)));
  const EvaluatedPose evaluated = evaluate_pose(model, pose);
  std::vector<std::vector<glm::vec3>> out;
  for (const Primitive& prim : mesh.primitives) {
    const FourInfluences f = four_strongest_influences(prim);
    std::vector<glm::vec3>& posed = out.emplace_back();
    for (std::size_t v = 0; v < prim.positions_m.size(); ++v) {
      glm::vec4 p(0.0f);
      for (int k = 0; k < 4 && !f.joints.empty(); ++k)
        p += f.weights[v][k] * (evaluated.model_from_bind[std::size_t(skin)][f.joints[v][k]] * glm::vec4(prim.positions_m[v], 1.0f));
      posed.push_back(f.joints.empty() ? prim.positions_m[v] : glm::vec3(p));
    }
  }
  return out;
}

TEST(Simplify, TheBundledAvatarsShrinkWithinTheErrorStandingAndSeated) {
  for (const char* file : {"host.vrm", "guest.vrm"}) {
    const AvatarModel model = load_avatar(std::string(MESEN_ASSETS_DIR) + "/avatars/" + file);
    std::size_t before = 0, after = 0;
    float standing_m = 0.0f, seated_m = 0.0f;
    for (const Node& node : model.nodes) {
      if (node.mesh < 0) continue;
      const Mesh& mesh = model.meshes[std::size_t(node.mesh)];
      const std::vector<std::vector<glm::vec3>> seated = node.skin >= 0 ? seated_positions(model, mesh, node.skin)
                                                                         : std::vector<std::vector<glm::vec3>>{};
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const Primitive& prim = mesh.primitives[p];
        const std::vector<std::uint32_t> coarse = simplified_indices(prim);
        before += prim.indices.size() / 3;
        after += coarse.size() / 3;
        if (prim.indices.size() < 3000 || coarse.size() == prim.indices.size()) continue;
        standing_m = std::max(standing_m, farthest_from(prim.positions_m, coarse, 31));
        if (!seated.empty()) seated_m = std::max(seated_m, farthest_from(seated[p], coarse, 31));
      }
    }
    std::printf("%s: %zu triangles, %zu coarse (%.0f%%); farthest vertex off the coarse surface %.1f mm standing, "
                "%.1f mm seated\n",
                file, before, after, 100.0 * double(after) / double(before), 1000.0 * standing_m, 1000.0 * seated_m);
    EXPECT_LT(after, before / 2) << file;
    EXPECT_LT(standing_m, SimplifyLimits{}.max_error_m) << file;
    EXPECT_LT(seated_m, 2.0f * SimplifyLimits{}.max_error_m) << file;
  }
}

}  // namespace
}  // namespace mesen::avatar
