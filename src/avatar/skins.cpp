// Skins: joints and inverse bind matrices, and every skinned mesh instance checked against its
// skin (a joint index past the skin's joints would read past the renderer's joint buffer). No
// limit on joints: a skin with 300 is as fine as one with 30 (the renderer uses a storage
// buffer, not a 256-entry uniform array).
#include "accessors.hpp"
#include "steps.hpp"

namespace mesen::avatar::detail {

void convert_skins(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out) {
  out.skins.resize(in.skins.size());
  for (std::size_t s = 0; s < in.skins.size(); ++s) {
    const tinygltf::Skin& src = in.skins[s];
    Skin& skin = out.skins[s];
    const std::string what = "skin " + std::to_string(s) + (src.name.empty() ? "" : " '" + src.name + "'");
    skin.name = src.name;
    for (const int joint : src.joints)
      if (joint < 0 || static_cast<std::size_t>(joint) >= in.nodes.size())
        ctx.fail(what + " has joint node " + std::to_string(joint) + ", which does not exist");
    skin.joints = src.joints;
    if (src.skeleton < -1 || src.skeleton >= static_cast<int>(in.nodes.size()))
      ctx.fail(what + " has skeleton node " + std::to_string(src.skeleton) + ", which does not exist");
    skin.skeleton = src.skeleton;
    if (src.inverseBindMatrices >= 0) {
      skin.joint_from_bind = read_mat4s(ctx, in, src.inverseBindMatrices, what + " inverseBindMatrices");
      if (skin.joint_from_bind.size() < skin.joints.size())
        ctx.fail(what + " has " + std::to_string(skin.joint_from_bind.size()) + " inverse bind matrices for " +
                 std::to_string(skin.joints.size()) + " joints");
      skin.joint_from_bind.resize(skin.joints.size());
    } else {
      skin.joint_from_bind.assign(skin.joints.size(), glm::mat4(1.0f));
    }
  }

  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    const Node& node = out.nodes[i];
    if (node.mesh < 0) continue;
    Mesh& mesh = out.meshes[static_cast<std::size_t>(node.mesh)];
    bool has_joints = false;
    for (const Primitive& prim : mesh.primitives) has_joints = has_joints || !prim.joint_sets.empty();
    if (!has_joints) continue;
    if (node.skin < 0) {
      ctx.warn("node " + std::to_string(i) + " draws skinned mesh " + std::to_string(node.mesh) +
               " without a skin; it is drawn unskinned");
      continue;
    }
    const std::size_t joints = out.skins[static_cast<std::size_t>(node.skin)].joints.size();
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      Primitive& prim = mesh.primitives[p];
      for (std::size_t set = 0; set < prim.joint_sets.size(); ++set)
        for (std::size_t v = 0; v < prim.joint_sets[set].size(); ++v)
          for (int k = 0; k < 4; ++k) {
            const std::size_t joint = prim.joint_sets[set][v][k];
            if (joint < joints) continue;
            // A joint with weight 0 still must be valid (glTF 2.0 §3.7.3.1), but exporters write
            // 0-weight garbage often enough that only weighted ones are refused; the others
            // become joint 0, so a shader that reads them stays inside the joint buffer.
            if (prim.weight_sets[set][v][k] == 0.0f) {
              prim.joint_sets[set][v][k] = 0;
              continue;
            }
            ctx.fail("mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p) + " vertex " +
                     std::to_string(v) + " uses joint " + std::to_string(joint) + ", but skin " +
                     std::to_string(node.skin) + " (on node " + std::to_string(i) + ") has " + std::to_string(joints) +
                     " joints");
          }
    }
  }
}

}  // namespace mesen::avatar::detail
