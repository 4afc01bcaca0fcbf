// Pose evaluation into storage buffers and avatar draw recording (avatar_frame.hpp).
#include "avatar_frame.hpp"

#include "mesen/render/vk_check.hpp"
#include "barriers.hpp"
#include "descriptor_writes.hpp"
#include "shadow_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mesen::render {
namespace {

// Grows a host-visible storage buffer to hold `bytes` (doubling, so sizes settle quickly). The
// frame slot's previous submission has finished, so the old buffer can go at once.
bool reserve(Device& device, Buffer& buffer, VkDeviceSize bytes, const char* what,
             VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, bool host_visible = true) {
  bytes = std::max<VkDeviceSize>(bytes, 256);
  if (buffer.buffer && buffer.size_bytes >= bytes) return false;
  const VkDeviceSize grown = std::max(bytes, 2 * buffer.size_bytes);
  buffer = Buffer{};  // the old one goes before the new one is made
  buffer = make_buffer(device, grown, usage, host_visible, what);
  return true;
}

template <typename T>
void write(Device& device, const Buffer& buffer, const std::vector<T>& values) {
  if (!values.empty()) std::memcpy(buffer.memory.mapped(), values.data(), values.size() * sizeof(T));
  flush_host_writes(device, buffer);
}

void write_frame_set(Device& device, const AvatarFrameBuffers& frame, const FrameBindings& bindings) {
  constexpr VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write_descriptors(device.device(), frame.set,
                    {buffer_write(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, bindings.light->get()),
                     buffer_write(1, storage, frame.joints.get()), buffer_write(2, storage, frame.morphs.get()),
                     buffer_write(3, storage, frame.materials.get()),
                     buffer_write(4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, bindings.views->get(), bindings.views_range),
                     image_write(5, bindings.shadow_sampler, bindings.shadow_map, ShadowMap::read_layout),
                     buffer_write(6, storage, frame.skinned.get())});
}

bool has_outline(const avatar::Material& m) {
  return m.mtoon && m.mtoon->outline_width_mode != avatar::MToon::OutlineWidthMode::none &&
         m.mtoon->outline_width_factor > 0.0f;
}

// KHR_texture_transform's T · R · S as two rows acting on (u, v, 1), and the UV set in the first
// row's w (the renderer has TEXCOORD_0 and _1; any other set reads TEXCOORD_0).
void set_uv_rows(const avatar::TextureRef& ref, glm::vec4* rows) {
  const float c = std::cos(ref.rotation_rad), s = std::sin(ref.rotation_rad);
  rows[0] = {c * ref.uv_scale.x, s * ref.uv_scale.y, ref.offset.x, ref.uv_set == 1 ? 1.0f : 0.0f};
  rows[1] = {-s * ref.uv_scale.x, c * ref.uv_scale.y, ref.offset.y, 0.0f};
}

}  // namespace

GpuMaterial gpu_material(const avatar::Material& m, const avatar::MaterialColors& colors) {
  GpuMaterial g;
  g.base_color = colors.color;
  g.shade_color = glm::vec4(colors.shade_color, 0.0f);
  g.emissive = glm::vec4(colors.emission_color, 0.0f);
  g.surface = {m.metallic_factor, m.roughness_factor, m.alpha_mode == avatar::AlphaMode::mask ? m.alpha_cutoff : -1.0f,
               m.unlit ? 1.0f : 0.0f};
  g.outline_width.z = m.alpha_mode == avatar::AlphaMode::blend ? 1.0f : 0.0f;
  set_uv_rows(m.base_color_texture, &g.uv_rows[0]);
  if (m.mtoon) set_uv_rows(m.mtoon->shade_multiply_texture, &g.uv_rows[2]);
  set_uv_rows(m.metallic_roughness_texture, &g.uv_rows[4]);
  set_uv_rows(m.emissive_texture, &g.uv_rows[6]);
  set_uv_rows(m.normal_texture, &g.uv_rows[8]);
  if (m.normal_texture.texture >= 0) g.normal_map = {m.normal_texture.scale, 1.0f, 0.0f, 0.0f};
  if (m.mtoon) {
    const avatar::MToon& t = *m.mtoon;
    g.rim = glm::vec4(colors.rim_color, t.parametric_rim_fresnel_power_factor);
    g.outline = glm::vec4(colors.outline_color, t.outline_lighting_mix_factor);
    g.shading = {t.shading_shift_factor, t.shading_toony_factor, t.parametric_rim_lift_factor,
                 t.rim_lighting_mix_factor};
    g.outline_width.x = t.outline_width_factor;
    g.outline_width.y = t.outline_width_mode == avatar::MToon::OutlineWidthMode::world_coordinates    ? 1.0f
                        : t.outline_width_mode == avatar::MToon::OutlineWidthMode::screen_coordinates ? 2.0f
                                                                                                        : 0.0f;
  }
  return g;
}

void prepare_avatar_frame(Device& device, AvatarFrameBuffers& frame, const FrameBindings& bindings,
                          std::span<const AvatarInstance> instances,
                          const std::vector<std::unique_ptr<GpuAvatar>>& avatars, std::span<const PunctualLight> lights,
                          WorldBounds& bounds_world, std::vector<AvatarDraw>& draws, std::vector<SkinJob>& jobs) {
  jobs.clear();
  uint32_t skinned_count = 0;
  // The slot's own vectors, cleared: their capacity stays, so a frame like the last allocates
  // nothing here.
  AvatarFrameBuffers::Scratch& scratch = frame.scratch;
  std::vector<glm::mat4>& joints = scratch.joints;
  std::vector<ActiveMorph>& morphs = scratch.morphs;
  std::vector<GpuMaterial>& materials = scratch.materials;
  std::vector<AvatarDraw>& opaque = scratch.opaque;
  std::vector<AvatarDraw>& outlines = scratch.outlines;
  std::vector<AvatarDraw>& blended = scratch.blended;
  for (auto* v : {&opaque, &outlines, &blended}) v->clear();
  joints.clear();
  morphs.clear();
  materials.clear();
  for (const AvatarInstance& instance : instances) {
    const GpuAvatar& gpu = *avatars[instance.avatar];
    const avatar::AvatarModel& model = gpu.model;
    avatar::EvaluatedPose& pose = scratch.pose;  // storage reused frame after frame
    avatar::evaluate_pose(model, instance.pose, pose, scratch.pose_scratch);
    const glm::mat4& world_from_model = instance.pose.world_from_model;
    // Bones lie inside the body; 0.3 m round them covers a head, hair or a hand's fingertips.
    WorldBounds nodes;
    for (const glm::mat4& model_from_node : pose.model_from_node)
      nodes.add(glm::vec3(world_from_model * model_from_node[3]));
    if (!nodes.empty()) {
      nodes.add(nodes.min_m - glm::vec3(0.3f));
      nodes.add(nodes.max_m + glm::vec3(0.3f));
      bounds_world.add(nodes);
    }
    const DrawLights avatar_lights = lights_reaching(lights, nodes);

    std::vector<uint32_t>& skin_base = scratch.skin_base;
    skin_base.assign(model.skins.size(), 0u);
    for (size_t s = 0; s < model.skins.size(); ++s) {
      skin_base[s] = static_cast<uint32_t>(joints.size());
      for (const glm::mat4& model_from_bind : pose.model_from_bind[s]) joints.push_back(world_from_model * model_from_bind);
    }
    const auto material_base = static_cast<uint32_t>(materials.size());
    for (size_t m = 0; m < model.materials.size(); ++m)
      materials.push_back(gpu_material(model.materials[m], pose.material_colors[m]));
    materials.push_back(gpu_material(avatar::Material{}, avatar::MaterialColors{glm::vec4(1.0f), {}, {}, {}, {}, {}}));

    const uint8_t shown_bit = instance.first_person ? GpuAvatar::shown_first_person : GpuAvatar::shown_third_person;
    for (size_t mesh_node = 0; mesh_node < gpu.mesh_nodes.size(); ++mesh_node) {
      const int n = gpu.mesh_nodes[mesh_node];
      const avatar::Node& node = model.nodes[static_cast<size_t>(n)];
      uint32_t joint_base;
      const bool rigid = node.skin < 0;
      if (!rigid) {
        joint_base = skin_base[static_cast<size_t>(node.skin)];
      } else {  // rigid: one slot, joint 0 of every vertex
        joint_base = static_cast<uint32_t>(joints.size());
        joints.push_back(world_from_model * pose.model_from_node[static_cast<size_t>(n)]);
      }
      const auto active_base = static_cast<uint32_t>(morphs.size());
      const std::vector<float>& weights = pose.morph_weights_by_node[static_cast<size_t>(n)];
      const auto target_count = static_cast<size_t>(model.meshes[static_cast<size_t>(node.mesh)].morph_target_count);
      for (size_t t = 0; t < weights.size() && t < target_count; ++t)
        if (weights[t] != 0.0f) morphs.push_back({static_cast<uint32_t>(t), weights[t]});
      const auto active_count = static_cast<uint32_t>(morphs.size()) - active_base;

      const std::vector<GpuPrimitive>& prims = gpu.meshes[static_cast<size_t>(node.mesh)];
      for (size_t p = 0; p < prims.size(); ++p) {
        const GpuPrimitive& prim = prims[p];
        if (prim.index_count == 0 || (gpu.shown_by_mesh_node[mesh_node][p] & shown_bit) == 0) continue;
        SkinJob job{&gpu, &prim, {}};
        SkinJobConstants& c = job.constants;
        c.joint_base = joint_base;
        c.morph_base = prim.morph_base;
        c.vertex_count = prim.vertex_count;
        c.active_base = active_base;
        c.active_count = active_count;
        c.output_base = skinned_count;
        c.positions_word = 0;
        c.normals_word = uint32_t(prim.offsets[1] / 4);
        c.joints_word = uint32_t(prim.offsets[4] / 4);
        c.weights_word = uint32_t(prim.offsets[5] / 4);
        c.tangents_word = uint32_t(prim.offsets[7] / 4);
        jobs.push_back(job);
        skinned_count += prim.vertex_count;
        const bool default_material = prim.material >= model.materials.size();
        const avatar::Material fallback{};
        const avatar::Material& material = default_material ? fallback : model.materials[prim.material];
        AvatarDraw d;
        d.avatar = &gpu;
        d.primitive = &prim;
        d.skinned_base = job.constants.output_base;
        d.material = material_base + prim.material;
        d.features = gpu.material_features[prim.material];
        if (rigid && !prim.morphed) {
          WorldBounds prim_world;
          prim_world.add_transformed(joints[joint_base], prim.bounds_mesh);
          d.lights = lights_reaching(lights, prim_world);
          d.centre_world = 0.5f * (prim_world.min_m + prim_world.max_m);
          d.bounds_world = prim_world;
          d.fixed = instance.fixed;
          d.world_from_mesh = joints[joint_base];
        } else {
          d.lights = avatar_lights;
          d.centre_world = nodes.empty() ? glm::vec3(world_from_model[3]) : 0.5f * (nodes.min_m + nodes.max_m);
          d.bounds_world = nodes;
        }
        d.shading = material.mtoon ? AvatarShading::mtoon : AvatarShading::pbr;
        d.double_sided = material.double_sided;
        d.masked = material.alpha_mode == avatar::AlphaMode::mask;
        if (material.alpha_mode == avatar::AlphaMode::blend) {
          d.blend = true;
          d.depth_write = material.mtoon && material.mtoon->transparent_with_z_write;
          blended.push_back(d);
          continue;
        }
        opaque.push_back(d);
        if (has_outline(material)) {
          d.shading = AvatarShading::outline;
          d.double_sided = false;
          outlines.push_back(d);
        }
      }
    }
  }
  bool grown = reserve(device, frame.joints, joints.size() * sizeof(glm::mat4), "avatar joint matrices");
  grown |= reserve(device, frame.morphs, morphs.size() * sizeof(ActiveMorph), "avatar active morphs");
  grown |= reserve(device, frame.materials, materials.size() * sizeof(GpuMaterial), "avatar materials");
  grown |= reserve(device, frame.skinned, VkDeviceSize(skinned_count) * sizeof(SkinnedVertex), "skinned vertices",
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false);
  write(device, frame.joints, joints);
  write(device, frame.morphs, morphs);
  write(device, frame.materials, materials);
  if (grown || !frame.set_written) {
    write_frame_set(device, frame, bindings);
    frame.set_written = true;
  }
  // Blended surfaces last, over everything opaque (glTF 2.0 §3.9.5); among themselves in
  // instance and primitive order (no depth sort yet).
  draws.assign(opaque.begin(), opaque.end());
  draws.insert(draws.end(), outlines.begin(), outlines.end());
  draws.insert(draws.end(), blended.begin(), blended.end());
}

namespace {

// One primitive of one avatar: its avatar and material sets, its push constants, its vertex
// streams (one buffer, an offset per stream) and its indices.
void draw_primitive(VkCommandBuffer commands, VkPipelineLayout layout, const AvatarDraw& d, VkBuffer skinned,
                    const DetailChoice& detail) {
  const GpuPrimitive& prim = *d.primitive;
  const VkDescriptorSet sets[2] = {d.avatar->avatar_set, d.avatar->material_sets[prim.material]};
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 2, sets, 0, nullptr);
  AvatarDrawConstants c{};
  c.material = d.material;
  c.light_count = d.lights.count;
  c.light_list = d.lights.packed;
  vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof c, &c);
  // AvatarPipeline's bindings: the skinned vertices, then TEXCOORD_0, colours, TEXCOORD_1.
  const VkBuffer buffers[4] = {skinned, prim.buffer.get(), prim.buffer.get(), prim.buffer.get()};
  const VkDeviceSize offsets[4] = {VkDeviceSize(d.skinned_base) * sizeof(SkinnedVertex), prim.offsets[2],
                                   prim.offsets[3], prim.offsets[6]};
  vkCmdBindVertexBuffers(commands, 0, 4, buffers, offsets);
  const bool coarse = draws_coarse(prim, d.bounds_world, detail);
  if (coarse && detail.coarse_draws) ++*detail.coarse_draws;
  vkCmdBindIndexBuffer(commands, prim.buffer.get(), coarse ? prim.coarse_indices_offset : prim.indices_offset,
                       VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(commands, coarse ? prim.coarse_index_count : prim.index_count, 1, 0, 0, 0);
}

}  // namespace

bool in_view(const WorldBounds& bounds_world, std::span<const glm::mat4> clip_from_world) {
  if (bounds_world.empty()) return true;
  for (const glm::mat4& clip : clip_from_world) {
    // Per plane (x ≥ −w, x ≤ w, y ≥ −w, y ≤ w, z ≥ 0, z ≤ w): a corner on its inner side.
    uint32_t inside_some = 0;
    for (int c = 0; c < 8; ++c) {
      const glm::vec4 h = clip * glm::vec4(bounds_world.corner(c), 1.0f);
      inside_some |= (h.x >= -h.w ? 1u : 0u) | (h.x <= h.w ? 2u : 0u) | (h.y >= -h.w ? 4u : 0u) |
                     (h.y <= h.w ? 8u : 0u) | (h.z >= 0.0f ? 16u : 0u) | (h.z <= h.w ? 32u : 0u);
    }
    if (inside_some == 63u) return true;  // no plane has every corner outside it
  }
  return false;
}

void order_draws(const AvatarDrawPhases& phases, const glm::vec3& eye_world,
                 std::span<const glm::mat4> clip_from_world, DrawOrder& order) {
  const std::span<const AvatarDraw> opaque = phases.opaque;
  for (auto* list : {&order.prepass, &order.colour, &order.outlines, &order.blended}) list->clear();
  for (uint32_t i = 0; i < opaque.size(); ++i)
    if (!opaque[i].fixed && in_view(opaque[i].bounds_world, clip_from_world)) order.colour.push_back(i);
  const auto moving = static_cast<std::ptrdiff_t>(order.colour.size());
  for (uint32_t i = 0; i < opaque.size(); ++i)
    if (opaque[i].fixed && in_view(opaque[i].bounds_world, clip_from_world)) {
      order.colour.push_back(i);
      if (!opaque[i].masked) order.prepass.push_back(i);
    }
  for (uint32_t i = 0; i < phases.outlines.size(); ++i)
    if (in_view(phases.outlines[i].bounds_world, clip_from_world)) order.outlines.push_back(i);
  for (uint32_t i = 0; i < phases.blended.size(); ++i)
    if (in_view(phases.blended[i].bounds_world, clip_from_world)) order.blended.push_back(i);
  auto nearer = [&](uint32_t a, uint32_t b) {
    const glm::vec3 da = opaque[a].centre_world - eye_world, db = opaque[b].centre_world - eye_world;
    return glm::dot(da, da) < glm::dot(db, db);
  };
  // Stable sorts (std::sort allocates nothing; stable_sort may): draws at the same distance keep
  // their order. Insertion sort is stable and allocation-free, and a pass has some hundreds.
  auto sort_range = [&](std::vector<uint32_t>::iterator first, std::vector<uint32_t>::iterator last) {
    for (auto it = first; it != last; ++it)
      for (auto j = it; j != first && nearer(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
  };
  sort_range(order.colour.begin(), order.colour.begin() + moving);
  sort_range(order.colour.begin() + moving, order.colour.end());
  sort_range(order.prepass.begin(), order.prepass.end());
}


AvatarDrawPhases split_into_phases(const std::vector<AvatarDraw>& draws) {
  size_t outlines = 0;
  while (outlines < draws.size() && !draws[outlines].blend && draws[outlines].shading != AvatarShading::outline)
    ++outlines;
  size_t blended = outlines;
  while (blended < draws.size() && !draws[blended].blend) ++blended;
  const std::span<const AvatarDraw> all(draws);
  return {all.subspan(0, outlines), all.subspan(outlines, blended - outlines), all.subspan(blended)};
}

void record_avatar_draws(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                         std::span<const AvatarDraw> draws, uint32_t views_offset, const TargetDesc& target,
                         uint32_t view_mask, std::span<const uint32_t> order, const DetailChoice& detail) {
  if (order.empty()) return;
  const VkPipelineLayout layout = pipeline.layout();
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frame.set, 1, &views_offset);
  VkPipeline bound = VK_NULL_HANDLE;
  for (const uint32_t i : order) {
    const AvatarDraw& d = draws[i];
    const VkPipeline p = pipeline.pipeline(target.samples, d.shading, d.blend, view_mask, d.features);
    if (p != bound) {
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
      bound = p;
    }
    // The outline is the hull's inside: its front faces culled (MToon's inverted hull).
    vkCmdSetCullMode(commands, d.shading == AvatarShading::outline ? VK_CULL_MODE_FRONT_BIT
                               : d.double_sided                    ? VK_CULL_MODE_NONE
                                                                   : VK_CULL_MODE_BACK_BIT);
    vkCmdSetDepthWriteEnable(commands, d.depth_write ? VK_TRUE : VK_FALSE);
    draw_primitive(commands, layout, d, frame.skinned.get(), detail);
  }
}

void record_avatar_depth(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                         std::span<const AvatarDraw> draws, uint32_t views_offset, const TargetDesc& target,
                         uint32_t view_mask, std::span<const uint32_t> order, const DetailChoice& detail) {
  if (order.empty()) return;
  const VkPipelineLayout layout = pipeline.layout();
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frame.set, 1, &views_offset);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.depth_pipeline(target.samples, view_mask));
  vkCmdSetDepthWriteEnable(commands, VK_TRUE);
  for (const uint32_t i : order) {
    const AvatarDraw& d = draws[i];
    vkCmdSetCullMode(commands, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    draw_primitive(commands, layout, d, frame.skinned.get(), detail);
  }
}

namespace {

// FNV-1a over bytes.
void mix_bytes(uint64_t& hash, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
}

}  // namespace

uint64_t static_shadow_key(const std::vector<AvatarDraw>& draws, const glm::mat4& light_clip_from_world) {
  uint64_t hash = 14695981039346656037ull;
  mix_bytes(hash, &light_clip_from_world, sizeof light_clip_from_world);
  for (const AvatarDraw& d : draws) {
    if (!d.fixed || d.blend || d.shading == AvatarShading::outline) continue;
    const GpuPrimitive* primitive = d.primitive;
    mix_bytes(hash, &primitive, sizeof primitive);
    mix_bytes(hash, &d.world_from_mesh, sizeof d.world_from_mesh);
  }
  return hash;
}

void record_skinning(VkCommandBuffer commands, const AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                     std::span<const SkinJob> jobs) {
  if (jobs.empty()) return;
  const VkPipelineLayout layout = pipeline.skin_layout();
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.skin_pipeline());
  const uint32_t no_views_offset = 0;  // set 0's views binding is dynamic; skinning reads no view
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &frame.set, 1, &no_views_offset);
  const GpuAvatar* bound = nullptr;
  for (const SkinJob& job : jobs) {
    if (job.avatar != bound) {
      vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 1, 1, &job.avatar->avatar_set, 0, nullptr);
      bound = job.avatar;
    }
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 2, 1, &job.primitive->streams_set, 0,
                            nullptr);
    vkCmdPushConstants(commands, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof job.constants, &job.constants);
    vkCmdDispatch(commands, (job.constants.vertex_count + 63) / 64, 1, 1);
  }
  record_memory_barrier(commands, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                        {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT});
}

void record_avatar_shadow_draws(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                                const std::vector<AvatarDraw>& draws, uint32_t views_offset, Casters which,
                                const DetailChoice& detail) {
  if (draws.empty()) return;
  const VkPipelineLayout layout = pipeline.layout();
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &frame.set, 1, &views_offset);
  vkCmdSetDepthWriteEnable(commands, VK_TRUE);
  VkPipeline bound = VK_NULL_HANDLE;
  for (const AvatarDraw& d : draws) {
    if (d.blend || d.shading == AvatarShading::outline) continue;  // see-through, and the hull: no casters
    if ((which == Casters::fixed && !d.fixed) || (which == Casters::moving && d.fixed)) continue;
    const VkPipeline p = pipeline.shadow_pipeline(d.masked);
    if (p != bound) {
      vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
      bound = p;
    }
    // One-sided surfaces cast with their back faces (their lit fronts never shadow themselves).
    vkCmdSetCullMode(commands, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_FRONT_BIT);
    draw_primitive(commands, layout, d, frame.skinned.get(), detail);
  }
}

}  // namespace mesen::render
