// Distance-based skinning: the bones of every part within a blend distance of the nearest one
// compete, each weighted 1/(d² + σ²)² by its distance d to the vertex (σ sets how soft a joint
// bends); a hand's share is then split among its finger bones the same way, on a finer scale.
// Only arithmetic and sqrt, so weights are bit-identical everywhere.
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

// The hand's share of a vertex, split between the hand and its finger bones (the mitten has no
// separate fingers; each finger bone bends a strip of it). The hand's own skin is the fan of its
// metacarpals, from the wrist to each child's joint; every bone scores 1/(d² + σ²)² with σ much
// smaller than the body's, and distances across the palm's thickness (y in the T-pose) count
// less, so a strip follows its finger on both the back and the palm of the mitten.
void split_hand_share(const Skeleton& sk, int hand, glm::vec3 p_m, std::vector<float>& score) {
  std::vector<int> fingers;  // the hand's descendants (parents come before children)
  for (std::size_t k = 0; k < sk.bones.size(); ++k) {
    const int parent = sk.bones[k].parent;
    if (parent == hand || std::find(fingers.begin(), fingers.end(), parent) != fingers.end()) fingers.push_back(static_cast<int>(k));
  }
  if (fingers.empty()) return;
  const Bone& h = sk.bones[static_cast<std::size_t>(hand)];
  const glm::vec3 thin{1.0F, 0.3F, 1.0F};
  const glm::vec3 p = p_m * thin;
  constexpr float kSigmaM = 0.007F;
  auto weight = [&](float d) {
    const float q = d * d + kSigmaM * kSigmaM;
    return 1.0F / (q * q);
  };
  float hand_d = std::numeric_limits<float>::max();
  for (const int f : fingers)
    if (sk.bones[static_cast<std::size_t>(f)].parent == hand)
      hand_d = std::min(hand_d, segment_distance_m(p, h.joint_m * thin, sk.bones[static_cast<std::size_t>(f)].joint_m * thin));
  std::vector<float> local(fingers.size());
  float total = weight(hand_d);
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    const Bone& b = sk.bones[static_cast<std::size_t>(fingers[k])];
    local[k] = weight(segment_distance_m(p, b.joint_m * thin, b.tail_m * thin));
    total += local[k];
  }
  const float share = score[static_cast<std::size_t>(hand)];
  score[static_cast<std::size_t>(hand)] = share * weight(hand_d) / total;
  for (std::size_t k = 0; k < fingers.size(); ++k) score[static_cast<std::size_t>(fingers[k])] = share * local[k] / total;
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
  for (const char* hand : {"leftHand", "rightHand"}) {
    const int h = sk.index(hand);
    if (score[static_cast<std::size_t>(h)] > 0.0F) split_hand_share(sk, h, p_m, score);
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
