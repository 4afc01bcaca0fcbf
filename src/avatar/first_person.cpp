#include "mesen/avatar/first_person.hpp"

#include <vector>

namespace mesen::avatar {
namespace {

// Nodes at or below the head bone.
std::vector<bool> head_nodes(const AvatarModel& model) {
  std::vector<bool> under(model.nodes.size(), false);
  const int head = model.humanoid.node(HumanoidBone::head);
  if (head < 0) return under;
  for (const int n : model.node_order) {  // parents come first
    const int parent = model.nodes[static_cast<size_t>(n)].parent;
    under[static_cast<size_t>(n)] = n == head || (parent >= 0 && under[static_cast<size_t>(parent)]);
  }
  return under;
}

bool follows_head(const AvatarModel& model, int node, const Primitive& prim) {
  const std::vector<bool> under = head_nodes(model);
  const Node& n = model.nodes[static_cast<size_t>(node)];
  if (n.skin < 0 || prim.joint_sets.empty()) return under[static_cast<size_t>(node)];  // rigid: where it hangs
  const Skin& skin = model.skins[static_cast<size_t>(n.skin)];
  size_t on_head = 0;
  const size_t count = prim.joint_sets[0].size();
  for (size_t v = 0; v < count; ++v) {
    // The strongest influence among every set.
    float best = -1.0f;
    int joint = -1;
    for (size_t set = 0; set < prim.joint_sets.size(); ++set)
      for (int i = 0; i < 4; ++i)
        if (prim.weight_sets[set][v][i] > best) {
          best = prim.weight_sets[set][v][i];
          joint = prim.joint_sets[set][v][i];
        }
    if (joint >= 0 && size_t(joint) < skin.joints.size() && under[static_cast<size_t>(skin.joints[size_t(joint)])]) ++on_head;
  }
  return count > 0 && 2 * on_head > count;
}

}  // namespace

bool hidden_in_first_person(const AvatarModel& model, int node, const Primitive& prim) {
  switch (model.nodes[static_cast<size_t>(node)].first_person) {
    case FirstPerson::third_person_only: return true;
    case FirstPerson::both:
    case FirstPerson::first_person_only: return false;
    case FirstPerson::automatic: return follows_head(model, node, prim);
  }
  return false;
}

bool only_in_first_person(const AvatarModel& model, int node) {
  return model.nodes[static_cast<size_t>(node)].first_person == FirstPerson::first_person_only;
}

}  // namespace mesen::avatar
