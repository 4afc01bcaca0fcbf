// Distance-based skinning: the bones of every part within a blend distance of the nearest one
// compete, each weighted 1/(d² + σ²)² by its distance d to the vertex (σ sets how soft a joint
// bends). Only arithmetic and sqrt, so weights are bit-identical everywhere.
#include "skin_weights.hpp"

#include <algorithm>
#include <limits>

namespace mesen::assets {
namespace {

float segment_distance_m(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0F ? std::clamp(glm::dot(p - a, ab) / len2, 0.0F, 1.0F) : 0.0F;
  return glm::length(p - (a + t * ab));
}

}  // namespace

Influences rigid_influence(int joint) {
  Influences in;
  in.joints = {static_cast<std::uint8_t>(joint), 0, 0, 0};
  in.weights = {1.0F, 0.0F, 0.0F, 0.0F};
  return in;
}

Influences skin_influences(const Body& body, const Skeleton& sk, glm::vec3 p_m) {
  // Parts near the vertex: the nearest, and those within the blend zone of the seams.
  constexpr float kNearM = 0.025F;
  std::vector<float> part_d(body.parts.size(), std::numeric_limits<float>::max());
  float nearest_m = std::numeric_limits<float>::max();
  for (std::size_t k = 0; k < body.parts.size(); ++k) {
    if (body.parts[k].carve) continue;
    part_d[k] = body.parts[k].distance(p_m);
    nearest_m = std::min(nearest_m, part_d[k]);
  }
  std::vector<float> score(sk.bones.size(), 0.0F);
  constexpr float kSigmaM = 0.03F;
  for (std::size_t k = 0; k < body.parts.size(); ++k) {
    if (part_d[k] > nearest_m + kNearM) continue;
    for (const int bone : body.parts[k].bones) {
      const Bone& b = sk.bones[static_cast<std::size_t>(bone)];
      const float d = segment_distance_m(p_m, b.joint_m, b.tail_m);
      const float q = d * d + kSigmaM * kSigmaM;
      score[static_cast<std::size_t>(bone)] = 1.0F / (q * q);
    }
  }
  std::vector<int> order(sk.bones.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] > score[b]; });
  Influences in;
  float total = 0.0F;
  for (int k = 0; k < 4; ++k) total += score[order[k]];
  // Drop influences under 2 % (they only add noise to a bend), then renormalize.
  float kept = 0.0F;
  for (int k = 0; k < 4; ++k) {
    const float w = score[order[k]] / total;
    in.joints[k] = static_cast<std::uint8_t>(w >= 0.02F ? order[k] : 0);
    in.weights[k] = w >= 0.02F ? w : 0.0F;
    kept += in.weights[k];
  }
  for (float& w : in.weights) w /= kept;
  return in;
}

}  // namespace mesen::assets
