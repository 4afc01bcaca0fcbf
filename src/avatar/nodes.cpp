// The node tree: glTF requires a tree (glTF 2.0 §3.5.3: one parent per node, no cycles), and
// everything after this walks it, so a file that breaks that is refused here.
#include <cmath>

#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// parent_from_node as T * R * S. glTF requires node matrices to be decomposable this way; a
// negative determinant goes into scale.x.
void decompose(const glm::mat4& m, Node& node) {
  node.translation_m = glm::vec3(m[3]);
  glm::vec3 axes[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  node.scale = {glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2])};
  if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0.0f) node.scale.x = -node.scale.x;
  for (int i = 0; i < 3; ++i)
    if (node.scale[i] != 0.0f) axes[i] /= node.scale[i];
  node.rotation = glm::normalize(glm::quat_cast(glm::mat3(axes[0], axes[1], axes[2])));
}

}  // namespace

void convert_nodes(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out) {
  const std::size_t n = in.nodes.size();
  out.nodes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& src = in.nodes[i];
    Node& node = out.nodes[i];
    const std::string name = "node " + std::to_string(i) + (src.name.empty() ? "" : " '" + src.name + "'");
    node.name = src.name;
    if (!finite(src.translation) || !finite(src.rotation) || !finite(src.scale) || !finite(src.matrix))
      ctx.fail(name + " has a transform that is not finite");
    if (src.matrix.size() == 16) {
      glm::mat4 m;
      for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = static_cast<float>(src.matrix[static_cast<std::size_t>(k)]);
      decompose(m, node);
    } else {
      if (src.translation.size() == 3)
        node.translation_m = {src.translation[0], src.translation[1], src.translation[2]};
      if (src.rotation.size() == 4) {  // glTF stores x y z w
        const glm::quat q(static_cast<float>(src.rotation[3]), static_cast<float>(src.rotation[0]),
                          static_cast<float>(src.rotation[1]), static_cast<float>(src.rotation[2]));
        node.rotation = glm::length(q) > 1e-6f ? glm::normalize(q) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
      }
      if (src.scale.size() == 3) node.scale = {src.scale[0], src.scale[1], src.scale[2]};
    }
    if (src.mesh >= static_cast<int>(in.meshes.size()) || src.mesh < -1)
      ctx.fail(name + " names mesh " + std::to_string(src.mesh) + ", which does not exist");
    if (src.skin >= static_cast<int>(in.skins.size()) || src.skin < -1)
      ctx.fail(name + " names skin " + std::to_string(src.skin) + ", which does not exist");
    node.mesh = src.mesh;
    node.skin = src.skin;
    for (const int child : src.children) {
      if (child < 0 || static_cast<std::size_t>(child) >= n)
        ctx.fail(name + " has child " + std::to_string(child) + ", which does not exist");
      if (static_cast<std::size_t>(child) == i) ctx.fail(name + " is its own child");
      if (out.nodes[static_cast<std::size_t>(child)].parent >= 0)
        ctx.fail("node " + std::to_string(child) + " has two parents (nodes " +
                 std::to_string(out.nodes[static_cast<std::size_t>(child)].parent) + " and " + std::to_string(i) +
                 "; glTF nodes form a tree)");
      out.nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(i);
      node.children.push_back(child);
    }
  }

  // Parents before children: from every parentless node down. A node not reached sits on a
  // cycle (every node on a cycle has a parent).
  out.node_order.clear();
  out.node_order.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (out.nodes[i].parent < 0) out.node_order.push_back(static_cast<int>(i));
  for (std::size_t k = 0; k < out.node_order.size(); ++k)
    for (const int child : out.nodes[static_cast<std::size_t>(out.node_order[k])].children) out.node_order.push_back(child);
  if (out.node_order.size() != n) ctx.fail("its nodes form a cycle (glTF nodes form a tree)");

  // The scene shown: the default one, else the first, else every parentless node.
  out.scene_roots.clear();
  if (!in.scenes.empty()) {
    const int scene = in.defaultScene >= 0 && static_cast<std::size_t>(in.defaultScene) < in.scenes.size() ? in.defaultScene : 0;
    for (const int root : in.scenes[static_cast<std::size_t>(scene)].nodes) {
      if (root < 0 || static_cast<std::size_t>(root) >= n)
        ctx.fail("scene " + std::to_string(scene) + " names node " + std::to_string(root) + ", which does not exist");
      if (out.nodes[static_cast<std::size_t>(root)].parent >= 0)
        ctx.fail("scene " + std::to_string(scene) + " lists node " + std::to_string(root) +
                 " as a root, but it has a parent");
      out.scene_roots.push_back(root);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (out.nodes[i].parent < 0) out.scene_roots.push_back(static_cast<int>(i));
  }
}

}  // namespace mesen::avatar::detail
