// JOINTS_1/WEIGHTS_1 and beyond folded to four influences, for shaders that take one set.
#include <algorithm>
#include <utility>

#include "mesen/avatar/pose.hpp"

namespace mesen::avatar {

FourInfluences four_strongest_influences(const Primitive& prim) {
  FourInfluences out;
  if (prim.joint_sets.empty()) return out;
  const std::size_t n = prim.positions_m.size();
  out.joints.assign(n, glm::u16vec4(0));
  out.weights.assign(n, glm::vec4(0.0f));
  std::vector<std::pair<float, std::uint16_t>> all;
  for (std::size_t v = 0; v < n; ++v) {
    all.clear();
    for (std::size_t s = 0; s < prim.joint_sets.size(); ++s)
      for (int k = 0; k < 4; ++k) all.emplace_back(prim.weight_sets[s][v][k], prim.joint_sets[s][v][k]);
    std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    float sum = 0.0f;
    for (int k = 0; k < 4 && k < static_cast<int>(all.size()); ++k) sum += std::max(0.0f, all[static_cast<std::size_t>(k)].first);
    for (int k = 0; k < 4 && k < static_cast<int>(all.size()); ++k) {
      out.joints[v][k] = all[static_cast<std::size_t>(k)].second;
      out.weights[v][k] = sum > 0.0f ? std::max(0.0f, all[static_cast<std::size_t>(k)].first) / sum : (k == 0 ? 1.0f : 0.0f);
    }
  }
  return out;
}

}  // namespace mesen::avatar
