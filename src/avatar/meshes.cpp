// Meshes to CPU primitives: attributes read and checked against each other (one vertex count
// per primitive, indices below it), morph targets made consistent across a mesh's primitives.
#include <cmath>

#include "accessors.hpp"
#include "steps.hpp"

namespace mesen::avatar::detail {
namespace {

int attribute(const std::map<std::string, int>& attributes, const std::string& name) {
  const auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

template <class T>
void require_count(LoadContext& ctx, const std::vector<T>& v, std::size_t vertices, const std::string& what) {
  if (!v.empty() && v.size() != vertices)
    ctx.fail(what + " has " + std::to_string(v.size()) + " elements, but POSITION has " + std::to_string(vertices) +
             " (every attribute has one element per vertex)");
}

std::vector<std::string> names_from_extras(const tinygltf::Value& extras) {
  std::vector<std::string> names;
  if (!extras.IsObject() || !extras.Has("targetNames")) return names;
  const tinygltf::Value& list = extras.Get("targetNames");
  if (!list.IsArray()) return names;
  for (std::size_t i = 0; i < list.ArrayLen(); ++i)
    names.push_back(list.Get(static_cast<int>(i)).IsString() ? list.Get(static_cast<int>(i)).Get<std::string>() : "");
  return names;
}

Primitive convert_primitive(LoadContext& ctx, const tinygltf::Model& in, const tinygltf::Primitive& src,
                            const std::string& what) {
  Primitive prim;
  if (src.extensions.count("KHR_draco_mesh_compression"))
    ctx.fail(what + " is Draco-compressed (KHR_draco_mesh_compression), which mesen does not read");
  if (src.mode < 0 || src.mode > 6) ctx.fail(what + " has mode " + std::to_string(src.mode) + " (glTF has 0…6)");
  prim.mode = static_cast<PrimitiveMode>(src.mode);
  if (src.material < -1 || src.material >= static_cast<int>(in.materials.size()))
    ctx.fail(what + " names material " + std::to_string(src.material) + ", which does not exist");
  prim.material = src.material;

  const auto& attrs = src.attributes;
  prim.positions_m = read_vec3s(ctx, in, attribute(attrs, "POSITION"), what + " POSITION");
  const std::size_t n = prim.positions_m.size();
  for (const glm::vec3& p : prim.positions_m)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ctx.warn(what + " has positions that are not finite");
      break;
    }
  if (const int a = attribute(attrs, "NORMAL"); a >= 0) prim.normals = read_vec3s(ctx, in, a, what + " NORMAL");
  if (const int a = attribute(attrs, "TANGENT"); a >= 0) prim.tangents = read_vec4s(ctx, in, a, what + " TANGENT");
  if (const int a = attribute(attrs, "TEXCOORD_0"); a >= 0) prim.uv0 = read_vec2s(ctx, in, a, what + " TEXCOORD_0");
  if (const int a = attribute(attrs, "TEXCOORD_1"); a >= 0) prim.uv1 = read_vec2s(ctx, in, a, what + " TEXCOORD_1");
  if (const int a = attribute(attrs, "COLOR_0"); a >= 0) prim.colors = read_vec4s(ctx, in, a, what + " COLOR_0");
  require_count(ctx, prim.normals, n, what + " NORMAL");
  require_count(ctx, prim.tangents, n, what + " TANGENT");
  require_count(ctx, prim.uv0, n, what + " TEXCOORD_0");
  require_count(ctx, prim.uv1, n, what + " TEXCOORD_1");
  require_count(ctx, prim.colors, n, what + " COLOR_0");

  // JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1, …: 4 influences a set, as many sets as given.
  for (int set = 0;; ++set) {
    const std::string joints_name = "JOINTS_" + std::to_string(set), weights_name = "WEIGHTS_" + std::to_string(set);
    const int j = attribute(attrs, joints_name), w = attribute(attrs, weights_name);
    if (j < 0 && w < 0) break;
    if (j < 0 || w < 0) ctx.fail(what + " has " + (j < 0 ? weights_name : joints_name) + " without its pair");
    prim.joint_sets.push_back(read_joints(ctx, in, j, what + " " + joints_name));
    prim.weight_sets.push_back(read_vec4s(ctx, in, w, what + " " + weights_name));
    if (prim.joint_sets.back().size() != n || prim.weight_sets.back().size() != n)
      ctx.fail(what + " " + joints_name + "/" + weights_name + " do not have one element per vertex");
  }

  if (src.indices >= 0) {
    prim.indices = read_indices(ctx, in, src.indices, what + " indices");
    for (std::size_t i = 0; i < prim.indices.size(); ++i)
      if (prim.indices[i] >= n)
        ctx.fail(what + " index " + std::to_string(i) + " is " + std::to_string(prim.indices[i]) + ", past its " +
                 std::to_string(n) + " vertices");
  }
  if (prim.mode == PrimitiveMode::triangles) {
    const std::size_t count = prim.indices.empty() ? n : prim.indices.size();
    if (count % 3 != 0) {
      ctx.warn(what + " has " + std::to_string(count) + " triangle corners, not a multiple of 3; the rest is dropped");
      if (!prim.indices.empty()) prim.indices.resize(count - count % 3);
    }
  }

  for (std::size_t t = 0; t < src.targets.size(); ++t) {
    const std::string target = what + " morph target " + std::to_string(t);
    MorphTarget morph;
    if (const int a = attribute(src.targets[t], "POSITION"); a >= 0)
      morph.position_deltas_m = read_vec3s(ctx, in, a, target + " POSITION");
    if (const int a = attribute(src.targets[t], "NORMAL"); a >= 0)
      morph.normal_deltas = read_vec3s(ctx, in, a, target + " NORMAL");
    require_count(ctx, morph.position_deltas_m, n, target + " POSITION");
    require_count(ctx, morph.normal_deltas, n, target + " NORMAL");
    prim.morph_targets.push_back(std::move(morph));
  }
  return prim;
}

}  // namespace

void convert_meshes(LoadContext& ctx, const tinygltf::Model& in, AvatarModel& out) {
  out.meshes.resize(in.meshes.size());
  for (std::size_t m = 0; m < in.meshes.size(); ++m) {
    const tinygltf::Mesh& src = in.meshes[m];
    Mesh& mesh = out.meshes[m];
    const std::string what = "mesh " + std::to_string(m) + (src.name.empty() ? "" : " '" + src.name + "'");
    mesh.name = src.name;
    for (std::size_t p = 0; p < src.primitives.size(); ++p) {
      const std::string prim_what = what + " primitive " + std::to_string(p);
      if (attribute(src.primitives[p].attributes, "POSITION") < 0) {
        ctx.warn(prim_what + " has no POSITION; it is not drawn");
        continue;
      }
      mesh.primitives.push_back(convert_primitive(ctx, in, src.primitives[p], prim_what));
      mesh.morph_target_count =
          std::max(mesh.morph_target_count, static_cast<int>(mesh.primitives.back().morph_targets.size()));
    }
    // glTF wants the same targets on every primitive; some exporters give fewer on some
    // primitives. Pad with empty targets so one target index works for the whole mesh.
    for (Primitive& prim : mesh.primitives)
      if (static_cast<int>(prim.morph_targets.size()) < mesh.morph_target_count) {
        ctx.warn(what + " has primitives with different numbers of morph targets; the missing ones move nothing");
        prim.morph_targets.resize(static_cast<std::size_t>(mesh.morph_target_count));
      }
    mesh.target_names = names_from_extras(src.extras);
    if (mesh.target_names.empty() && !src.primitives.empty())
      mesh.target_names = names_from_extras(src.primitives[0].extras);  // where UniVRM puts them
    mesh.target_names.resize(static_cast<std::size_t>(mesh.morph_target_count));
  }

  // Each instance's rest weights: the node's, else the mesh's, else zero (glTF 2.0 §3.7.2.2).
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    Node& node = out.nodes[i];
    if (node.mesh < 0) continue;
    const auto count = static_cast<std::size_t>(out.meshes[static_cast<std::size_t>(node.mesh)].morph_target_count);
    const std::vector<double>& given =
        !in.nodes[i].weights.empty() ? in.nodes[i].weights : in.meshes[static_cast<std::size_t>(node.mesh)].weights;
    if (!given.empty() && given.size() != count)
      ctx.warn("node " + std::to_string(i) + " has " + std::to_string(given.size()) + " morph weights for " +
               std::to_string(count) + " targets");
    node.morph_weights.assign(count, 0.0f);
    for (std::size_t k = 0; k < std::min(count, given.size()); ++k) node.morph_weights[k] = static_cast<float>(given[k]);
  }
}

}  // namespace mesen::avatar::detail
