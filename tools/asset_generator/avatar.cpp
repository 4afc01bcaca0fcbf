// Building a default avatar: mesh the body (11 mm) and the head (7 mm, for the face) from the
// implicit parts, split by material, skin; add the face meshes; write nodes, skin and VRM data.
#include "avatar.hpp"

#include <map>

#include "face.hpp"
#include "gltf_writer.hpp"
#include "skin_weights.hpp"
#include "surface_nets.hpp"
#include "vrm_extension.hpp"

namespace mesen::assets {
namespace {

// Splits a soup into one primitive per material (by each triangle's centroid) and skins it.
Mesh split_and_skin(const char* name, const TriangleSoup& soup, const BuiltAvatar& a, const Body& body) {
  std::map<int, Primitive> by_material;
  std::map<int, std::vector<int>> remap;  // material → soup vertex → primitive vertex
  for (std::size_t t = 0; t + 2 < soup.indices.size(); t += 3) {
    const std::uint32_t i0 = soup.indices[t], i1 = soup.indices[t + 1], i2 = soup.indices[t + 2];
    const glm::vec3 centroid = (soup.positions_m[i0] + soup.positions_m[i1] + soup.positions_m[i2]) / 3.0F;
    const int material = slot_index(material_at(a.spec, a.landmarks, body, centroid));
    Primitive& prim = by_material[material];
    prim.material = material;
    std::vector<int>& map = remap[material];
    if (map.empty()) map.assign(soup.positions_m.size(), -1);
    for (const std::uint32_t i : {i0, i1, i2}) {
      if (map[i] < 0) {
        map[i] = static_cast<int>(prim.positions_m.size());
        prim.positions_m.push_back(soup.positions_m[i]);
        prim.normals.push_back(soup.normals[i]);
        prim.influences.push_back(skin_influences(body, a.skeleton, soup.positions_m[i]));
      }
      prim.indices.push_back(static_cast<std::uint32_t>(map[i]));
    }
  }
  Mesh mesh;
  mesh.name = name;
  for (auto& [material, prim] : by_material) mesh.primitives.push_back(std::move(prim));
  return mesh;
}

}  // namespace

BuiltAvatar build_avatar(const CharacterSpec& spec) {
  BuiltAvatar a;
  a.spec = spec;
  a.landmarks = make_landmarks(spec);
  a.skeleton = make_skeleton(a.landmarks);
  const Landmarks& lm = a.landmarks;
  const Body body = make_body(spec, lm, a.skeleton);
  const DistanceFn distance = [&body](glm::vec3 p) { return body.distance(p); };

  const float s = lm.s;
  const float hr = lm.head_radius_m;
  const float body_cell_m = 0.011F * s;
  const float head_cell_m = 0.007F * s;
  // The two meshes overlap by a cell round the neck, so no crack opens between them; both
  // follow the same surface and the same weights there.
  GridBox body_box{{-(lm.hand_tip_x_m + 0.04F * s), -0.01F * s, -0.3F * s}, {lm.hand_tip_x_m + 0.04F * s, lm.neck_cut_y_m + body_cell_m, 0.3F * s},
                   body_cell_m};
  GridBox head_box{{-1.35F * hr, lm.neck_cut_y_m - 0.5F * body_cell_m, -1.8F * hr},
                   {1.35F * hr, lm.head_top_m.y + 0.45F * hr, 1.45F * hr}, head_cell_m};
  a.meshes.resize(static_cast<std::size_t>(AvatarMesh::count));
  a.meshes[static_cast<std::size_t>(AvatarMesh::body)] = split_and_skin("body", surface_nets(distance, body_box), a, body);
  a.meshes[static_cast<std::size_t>(AvatarMesh::head)] = split_and_skin("head", surface_nets(distance, head_box), a, body);
  a.meshes[static_cast<std::size_t>(AvatarMesh::eyes)] = make_eyes(lm, a.skeleton);
  a.meshes[static_cast<std::size_t>(AvatarMesh::eyelids)] = make_eyelids(lm, a.skeleton, body);
  a.meshes[static_cast<std::size_t>(AvatarMesh::mouth)] = make_mouth(lm, a.skeleton, body);
  return a;
}

std::vector<std::uint8_t> avatar_vrm_bytes(const BuiltAvatar& a) {
  GltfWriter w;
  for (const MaterialSpec& m : a.spec.materials) w.add_material(m, true);

  // Bones: node k is bone k, translated from its parent, with no rotation (VRM 1.0 rest pose).
  const Skeleton& sk = a.skeleton;
  std::vector<glm::vec3> joint_m;
  for (const Bone& b : sk.bones) joint_m.push_back({round_to(b.joint_m.x, 1e-6F), round_to(b.joint_m.y, 1e-6F), round_to(b.joint_m.z, 1e-6F)});
  std::vector<glm::mat4> inverse_bind;
  for (std::size_t k = 0; k < sk.bones.size(); ++k) {
    tinygltf::Node node;
    node.name = sk.bones[k].name;
    const int parent = sk.bones[k].parent;
    const glm::vec3 local = parent < 0 ? joint_m[k] : joint_m[k] - joint_m[static_cast<std::size_t>(parent)];
    node.translation = {round_to(local.x, 1e-6F), round_to(local.y, 1e-6F), round_to(local.z, 1e-6F)};
    w.add_node(node);
    glm::mat4 joint_from_model(1.0F);
    joint_from_model[3] = glm::vec4(-joint_m[k], 1.0F);
    inverse_bind.push_back(joint_from_model);
  }
  for (std::size_t k = 0; k < sk.bones.size(); ++k)
    if (sk.bones[k].parent >= 0) w.model().nodes[static_cast<std::size_t>(sk.bones[k].parent)].children.push_back(static_cast<int>(k));

  tinygltf::Skin skin;
  skin.name = a.spec.id + "_skin";
  for (std::size_t k = 0; k < sk.bones.size(); ++k) skin.joints.push_back(static_cast<int>(k));
  skin.skeleton = 0;
  skin.inverseBindMatrices = w.add_matrices(inverse_bind);
  w.model().skins.push_back(skin);

  w.model().scenes[0].name = a.spec.id;
  w.model().scenes[0].nodes.push_back(0);
  AvatarNodes nodes;
  int* slots[] = {&nodes.body, &nodes.head, &nodes.eyes, &nodes.eyelids, &nodes.mouth};
  for (std::size_t k = 0; k < a.meshes.size(); ++k) {
    tinygltf::Node node;
    node.name = a.spec.id + "_" + a.meshes[k].name;
    node.mesh = w.add_mesh(a.meshes[k]);
    node.skin = 0;
    *slots[k] = w.add_node(node);
    w.model().scenes[0].nodes.push_back(*slots[k]);
  }
  w.model().extensionsUsed = {"VRMC_materials_mtoon", "VRMC_vrm"};
  w.model().extensions["VRMC_vrm"] = vrm_extension(a, nodes);
  return w.glb_bytes();
}

}  // namespace mesen::assets
