// Avatar geometry and morph deltas into buffers (gpu_avatar.hpp); textures and
// descriptor sets in gpu_avatar_materials.cpp.
#include "gpu_avatar.hpp"

#include "mesen/avatar/first_person.hpp"

#include "gpu_avatar_materials.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/avatar/simplify.hpp"
#include "mesen/avatar/tangents.hpp"
#include "mesen/render/vk_check.hpp"
#include "upload.hpp"

#include <cstring>
#include <stdexcept>

namespace mesen::render {
namespace {

template <typename T>
void append(std::vector<std::byte>& out, const std::vector<T>& values) {
  const size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(out.data() + at, values.data(), values.size() * sizeof(T));
}

template <typename T>
std::vector<T> or_fill(const std::vector<T>& values, size_t n, const T& fill) {
  return values.size() == n ? values : std::vector<T>(n, fill);
}

GpuPrimitive upload_primitive(Device& device, const avatar::Primitive& prim, int normal_uv_set, bool coarse_level,
                              const std::string& what) {
  GpuPrimitive g;
  const size_t n = prim.positions_m.size();
  g.vertex_count = static_cast<uint32_t>(n);
  if (prim.mode != avatar::PrimitiveMode::triangles || n == 0) return g;  // points and lines: not drawn
  for (const glm::vec3& p : prim.positions_m) g.bounds_mesh.add(p);
  g.morphed = !prim.morph_targets.empty();
  std::vector<uint32_t> indices = prim.indices;
  if (indices.empty())
    for (uint32_t v = 0; v < n; ++v) indices.push_back(v);
  indices.resize(indices.size() / 3 * 3);
  // An unskinned primitive gets joint 0 at weight 1: its draw's one joint slot is world_from_node.
  avatar::FourInfluences influences = avatar::four_strongest_influences(prim);
  if (influences.joints.empty()) {
    influences.joints.assign(n, glm::u16vec4(0));
    influences.weights.assign(n, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
  }
  std::vector<std::byte> bytes;
  append(bytes, prim.positions_m);
  g.offsets[1] = bytes.size();
  // No normals: glTF says flat normals (§3.7.2.1); +Z is a stand-in until they are computed.
  append(bytes, or_fill(prim.normals, n, glm::vec3(0.0f, 0.0f, 1.0f)));
  g.offsets[2] = bytes.size();
  append(bytes, or_fill(prim.uv0, n, glm::vec2(0.0f)));
  g.offsets[3] = bytes.size();
  append(bytes, or_fill(prim.colors, n, glm::vec4(1.0f)));
  g.offsets[4] = bytes.size();
  append(bytes, influences.joints);
  g.offsets[5] = bytes.size();
  append(bytes, influences.weights);
  g.offsets[6] = bytes.size();
  // Without TEXCOORD_1, a texture asking for it reads TEXCOORD_0.
  append(bytes, prim.uv1.size() == n ? prim.uv1 : or_fill(prim.uv0, n, glm::vec2(0.0f)));
  g.offsets[7] = bytes.size();
  // The normal map's UV set decides the tangents; the file's TANGENT wins where it has one.
  append(bytes, avatar::vertex_tangents(prim, normal_uv_set));
  g.indices_offset = bytes.size();
  append(bytes, indices);
  g.index_count = static_cast<uint32_t>(indices.size());
  if (coarse_level) {
    avatar::SimplifyLimits limits;
    limits.max_error_m = coarse_level_error_m;
    const std::vector<uint32_t> coarse = avatar::simplified_indices(prim, limits);
    if (coarse.size() * 10 <= indices.size() * 9) {
      g.coarse_indices_offset = bytes.size();
      append(bytes, coarse);
      g.coarse_index_count = static_cast<uint32_t>(coarse.size());
    }
  }
  g.buffer = upload_buffer(
      device, bytes,
      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, what);
  return g;
}

// Per target, per vertex: position delta, normal delta (vec4s, w = 0), as avatar.vert reads them.
void append_deltas(std::vector<glm::vec4>& out, const avatar::Primitive& prim) {
  const size_t n = prim.positions_m.size();
  for (const avatar::MorphTarget& t : prim.morph_targets)
    for (size_t v = 0; v < n; ++v) {
      out.emplace_back(t.position_deltas_m.size() == n ? t.position_deltas_m[v] : glm::vec3(0.0f), 0.0f);
      out.emplace_back(t.normal_deltas.size() == n ? t.normal_deltas[v] : glm::vec3(0.0f), 0.0f);
    }
}

}  // namespace

std::unique_ptr<GpuAvatar> upload_avatar(Device& device, const AvatarPipeline& pipeline,
                                         const avatar::AvatarModel& model, bool coarse_levels) {
  auto g = std::make_unique<GpuAvatar>();
  const std::string name = "avatar '" + model.source + "'";
  std::vector<glm::vec4> deltas;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    std::vector<GpuPrimitive>& prims = g->meshes.emplace_back();
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const avatar::Primitive& prim = model.meshes[m].primitives[p];
      const bool has_material = prim.material >= 0 && static_cast<size_t>(prim.material) < model.materials.size();
      const int normal_uv_set = has_material ? model.materials[static_cast<size_t>(prim.material)].normal_texture.uv_set : 0;
      GpuPrimitive gp = upload_primitive(device, prim, normal_uv_set, coarse_levels,
                                         name + " mesh " + std::to_string(m) + " primitive " + std::to_string(p));
      gp.morph_base = static_cast<uint32_t>(deltas.size());
      append_deltas(deltas, prim);
      gp.material = prim.material >= 0 ? static_cast<uint32_t>(prim.material)
                                       : static_cast<uint32_t>(model.materials.size());
      prims.push_back(std::move(gp));
    }
  }
  if (deltas.size() > (size_t(1) << 31))
    throw std::invalid_argument(name + ": " + std::to_string(deltas.size() / 2) +
                                " morph deltas are more than a storage buffer index reaches");
  g->morph_deltas = upload_buffer(device, std::as_bytes(std::span(deltas)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  name + " morph deltas");
  for (const int n : model.node_order) {
    const int mesh = model.nodes[static_cast<size_t>(n)].mesh;
    if (mesh < 0) continue;
    g->mesh_nodes.push_back(n);
    // What the wearer's own eyes see of it (AvatarInstance::first_person), decided once here.
    std::vector<uint8_t> shown;
    for (const avatar::Primitive& prim : model.meshes[static_cast<size_t>(mesh)].primitives)
      shown.push_back(uint8_t((avatar::hidden_in_first_person(model, n, prim) ? 0 : GpuAvatar::shown_first_person) |
                              (avatar::only_in_first_person(model, n) ? 0 : GpuAvatar::shown_third_person)));
    g->shown_by_mesh_node.push_back(std::move(shown));
  }

  bind_materials(device, pipeline, model, *g, name);

  g->model = model;
  for (avatar::Image& image : g->model.images) {  // on the GPU now; the pose code needs no pixels
    image.encoded.clear();
    image.encoded.shrink_to_fit();
    image.rgba8.clear();
    image.rgba8.shrink_to_fit();
  }
  return g;
}

}  // namespace mesen::render
