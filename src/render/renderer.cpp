// Scene upload, per-frame resources and command recording (renderer.hpp).
#include "mesen/render/renderer.hpp"

#include "avatar_frame.hpp"
#include "avatar_pipeline.hpp"
#include "descriptor_writes.hpp"
#include "dissolve_pass.hpp"
#include "gpu_avatar.hpp"
#include "light_uniforms.hpp"
#include "mesen/render/resources.hpp"
#include "mesen/render/vk_check.hpp"
#include "mesh_pipeline.hpp"
#include "pass_timer.hpp"
#include "render_passes.hpp"
#include "shadow_fit.hpp"
#include "shadow_map.hpp"
#include "view_slots.hpp"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace mesen::render {

// One mesh's streams in one buffer: positions | normals | colours | indices.
struct GpuMesh {
  Buffer buffer;
  VkDeviceSize normals_offset = 0;
  VkDeviceSize colors_offset = 0;
  VkDeviceSize indices_offset = 0;
  uint32_t index_count = 0;
  WorldBounds bounds_object;  // for fitting the shadow map
};

struct Renderer::GpuScene {
  std::vector<GpuMesh> meshes;
  std::vector<Material> materials;
  std::vector<MeshInstance> instances;
  std::vector<AvatarInstance> avatars;
  DirectionalLight light;
  std::vector<PunctualLight> punctual_lights;
  glm::vec4 clear_color{0.0f};
};

struct Renderer::Frame {
  UniqueCommandPool pool;
  VkCommandBuffer commands = VK_NULL_HANDLE;  // freed with the pool
  UniqueFence done;                           // signalled when the frame last submitted here ends
  bool submitted = false;
  Buffer light;  // host-visible LightUniforms
  std::optional<ViewSlots> views;  // one view block per pass
  VkDescriptorSet light_set = VK_NULL_HANDLE;  // freed with the pool below
  AvatarFrameBuffers avatar;                    // its set too
  std::vector<AvatarDraw> avatar_draws;         // this frame's, for every view
  std::vector<SkinJob> skin_jobs;               // this frame's, once for every pass and view
  std::unique_ptr<PassTimer> timer;             // with set_pass_timing(true)
  uint64_t number = 0;                          // of the frame last submitted here
  bool timed = false;                           // this slot's last frame was marked
};

struct Renderer::Impl {
  Impl(Device& device, const QualitySettings& quality)
      : pipeline(device, quality.shadow_kernel_radius),
        avatar_pipeline(device, quality.shadow_kernel_radius),
        shadow_map(device, quality.shadow_map_px) {}
  MeshPipeline pipeline;
  AvatarPipeline avatar_pipeline;
  ShadowMap shadow_map;  // one for every frame in flight: the queue runs their passes in order
  std::vector<std::unique_ptr<GpuAvatar>> avatars;  // by handle; after the pipeline that laid out their sets
  UniqueDescriptorPool descriptor_pool;
  std::array<Frame, frames_in_flight> frames;
  std::unique_ptr<GpuScene> scene;
  DrawOrder draw_order;  // one pass's draws in view, in order (reused)
  std::vector<RenderPassViews> passes;   // this frame's (reused)
  std::vector<uint32_t> views_offsets;   // per pass (reused)
  std::unique_ptr<DissolvePass> dissolve;  // made at the first frame that dissolves
};

namespace {

// "" when every instance names an avatar the renderer holds, else what is wrong.
std::string check_avatars(std::span<const AvatarInstance> instances, size_t avatar_count) {
  for (size_t i = 0; i < instances.size(); ++i)
    if (instances[i].avatar >= avatar_count)
      return "avatar instance " + std::to_string(i) + " names avatar " + std::to_string(instances[i].avatar) + " of " +
             std::to_string(avatar_count);
  return "";
}

void check_scene(const Scene& scene) {
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    const std::string name = "scene mesh " + std::to_string(m);
    const size_t n = mesh.positions_object.size();
    if (mesh.normals_object.size() != n)
      throw std::invalid_argument(name + ": " + std::to_string(mesh.normals_object.size()) + " normals for " +
                                  std::to_string(n) + " positions");
    if (!mesh.colors.empty() && mesh.colors.size() != n)
      throw std::invalid_argument(name + ": " + std::to_string(mesh.colors.size()) + " colours for " +
                                  std::to_string(n) + " positions");
    if (mesh.indices.size() % 3 != 0)
      throw std::invalid_argument(name + ": " + std::to_string(mesh.indices.size()) +
                                  " indices is not a whole number of triangles");
    for (size_t i = 0; i < mesh.indices.size(); ++i)
      if (mesh.indices[i] >= n)
        throw std::invalid_argument(name + ": index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                                    ", past the last of " + std::to_string(n) + " vertices");
  }
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const MeshInstance& instance = scene.instances[i];
    if (instance.mesh >= scene.meshes.size())
      throw std::invalid_argument("scene instance " + std::to_string(i) + " names mesh " +
                                  std::to_string(instance.mesh) + " of " + std::to_string(scene.meshes.size()));
    if (instance.material >= scene.materials.size())
      throw std::invalid_argument("scene instance " + std::to_string(i) + " names material " +
                                  std::to_string(instance.material) + " of " +
                                  std::to_string(scene.materials.size()));
  }
}

GpuMesh upload(Device& device, const Mesh& mesh, size_t index) {
  const size_t n = mesh.positions_object.size();
  GpuMesh g;
  const VkDeviceSize positions_bytes = n * sizeof(glm::vec3);
  g.normals_offset = positions_bytes;
  g.colors_offset = g.normals_offset + n * sizeof(glm::vec3);
  g.indices_offset = g.colors_offset + n * sizeof(glm::vec4);
  g.index_count = static_cast<uint32_t>(mesh.indices.size());
  for (const glm::vec3& p : mesh.positions_object) g.bounds_object.add(p);
  const VkDeviceSize bytes = std::max<VkDeviceSize>(g.indices_offset + mesh.indices.size() * sizeof(uint32_t), 4);
  // Host-visible for now (lavapipe's memory is all host memory); a staging copy into
  // device-local memory is the step for discrete GPUs.
  g.buffer = make_buffer(device, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, true,
                         "mesh " + std::to_string(index));
  auto* base = static_cast<char*>(g.buffer.memory.mapped());
  std::memcpy(base, mesh.positions_object.data(), positions_bytes);
  std::memcpy(base + g.normals_offset, mesh.normals_object.data(), n * sizeof(glm::vec3));
  if (mesh.colors.empty()) {
    const glm::vec4 white(1.0f);
    for (size_t v = 0; v < n; ++v) std::memcpy(base + g.colors_offset + v * sizeof(glm::vec4), &white, sizeof white);
  } else {
    std::memcpy(base + g.colors_offset, mesh.colors.data(), n * sizeof(glm::vec4));
  }
  std::memcpy(base + g.indices_offset, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
  flush_host_writes(device, g.buffer);
  return g;
}

}  // namespace

Renderer::Renderer(Device& device, Quality quality)
    : device_(device), quality_(quality), impl_(std::make_unique<Impl>(device, quality_settings(quality))) {
  const VkDevice d = device.device();
  // Per frame: the light set (light uniforms, views, shadow map) and the avatar set (them again,
  // four storage buffers).
  const VkDescriptorPoolSize pool_sizes[4] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 * frames_in_flight},
                                              {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 2 * frames_in_flight},
                                              {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4 * frames_in_flight},
                                              {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * frames_in_flight}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 2 * frames_in_flight;
  pool_info.poolSizeCount = 4;
  pool_info.pPoolSizes = pool_sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  vk_check(vkCreateDescriptorPool(d, &pool_info, nullptr, &pool), "vkCreateDescriptorPool (frames)");
  impl_->descriptor_pool = UniqueDescriptorPool(d, pool);

  for (uint32_t i = 0; i < frames_in_flight; ++i) {
    Frame& f = impl_->frames[i];
    VkCommandPoolCreateInfo command_pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    command_pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    command_pool_info.queueFamilyIndex = device.queue_family();
    VkCommandPool command_pool = VK_NULL_HANDLE;
    vk_check(vkCreateCommandPool(d, &command_pool_info, nullptr, &command_pool), "vkCreateCommandPool (frame)");
    f.pool = UniqueCommandPool(d, command_pool);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = command_pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    vk_check(vkAllocateCommandBuffers(d, &alloc, &f.commands), "vkAllocateCommandBuffers (frame)");
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    vk_check(vkCreateFence(d, &fence_info, nullptr, &fence), "vkCreateFence (frame)");
    f.done = UniqueFence(d, fence);
    f.light = make_buffer(device, sizeof(LightUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "light uniforms");
    f.views.emplace(device);

    const VkDescriptorSetLayout set_layout = impl_->pipeline.light_set_layout();
    VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    set_alloc.descriptorPool = pool;
    set_alloc.descriptorSetCount = 1;
    set_alloc.pSetLayouts = &set_layout;
    vk_check(vkAllocateDescriptorSets(d, &set_alloc, &f.light_set), "vkAllocateDescriptorSets (light)");
    write_descriptors(d, f.light_set,
                      {buffer_write(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, f.light.get(), sizeof(LightUniforms)),
                       buffer_write(1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, f.views->buffer().get(),
                                    f.views->slot_bytes()),
                       image_write(2, impl_->shadow_map.sampler(), impl_->shadow_map.view(), ShadowMap::read_layout)});

    const VkDescriptorSetLayout avatar_layout = impl_->avatar_pipeline.frame_set_layout();
    set_alloc.pSetLayouts = &avatar_layout;
    vk_check(vkAllocateDescriptorSets(d, &set_alloc, &f.avatar.set), "vkAllocateDescriptorSets (avatar frame)");
  }
  impl_->scene = std::make_unique<GpuScene>();
  set_stereo_mode(StereoMode::automatic);
}

void Renderer::set_stereo_mode(StereoMode mode) {
  if (mode == StereoMode::automatic) {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(device_.physical_device(), &properties);
    mode = driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE ? StereoMode::layer_by_layer : StereoMode::multiview;
  }
  stereo_mode_ = mode;
}

Renderer::~Renderer() {
  // Its own frames, each for at most the frame timeout: a hung GPU must not hang the exit too.
  for (Frame& f : impl_->frames) {
    if (!f.submitted || lost_) continue;
    const VkFence done = f.done.get();
    fence_wait_(device_.device(), 1, &done, VK_TRUE, frame_timeout_ns_);  // nothing to do with a failure but go on
  }
  deletion_.flush_all();
}

void Renderer::set_scene(const Scene& scene) {
  check_scene(scene);
  if (const std::string problem = check_avatars(scene.avatars, impl_->avatars.size()); !problem.empty())
    throw std::invalid_argument("scene " + problem);
  // The lights, as render() will use them: too many, bad ones, two shadow casters.
  light_uniforms(scene.light, scene.punctual_lights, shadow_caster(scene.light, scene.punctual_lights), {}, 1);
  auto next = std::make_unique<GpuScene>();
  for (size_t m = 0; m < scene.meshes.size(); ++m) next->meshes.push_back(upload(device_, scene.meshes[m], m));
  next->materials = scene.materials;
  next->instances = scene.instances;
  next->avatars = scene.avatars;
  next->light = scene.light;
  next->punctual_lights = scene.punctual_lights;
  next->clear_color = scene.clear_color;
  // The frame now recorded last may still draw the old scene: free it after that frame.
  std::shared_ptr<GpuScene> old(std::move(impl_->scene));
  deletion_.defer([old]() mutable { old.reset(); });
  impl_->scene = std::move(next);
  static_map_key_.reset();
}

uint32_t Renderer::add_avatar(const avatar::AvatarModel& model) {
  impl_->avatars.push_back(
      upload_avatar(device_, impl_->avatar_pipeline, model, quality_settings(quality_).coarse_error_px > 0.0f));
  return static_cast<uint32_t>(impl_->avatars.size() - 1);
}

bool Renderer::set_avatars(std::span<const AvatarInstance> avatars) {
  if (std::string problem = check_avatars(avatars, impl_->avatars.size()); !problem.empty()) {
    last_error_ = "Renderer::set_avatars: " + problem;
    return false;
  }
  impl_->scene->avatars.assign(avatars.begin(), avatars.end());
  return true;
}

VkResult Renderer::render_stereo(const View& left, const View& right, const OffscreenTarget& target) {
  ViewTarget eyes[2] = {{left, &target}, {right, &target}};
  eyes[0].view.target_layer = 0;
  eyes[1].view.target_layer = 1;
  return render(eyes);
}

uint64_t Renderer::completed_frame() {
  for (const Frame& f : impl_->frames)
    if (f.submitted && f.number > frames_completed_ && vkGetFenceStatus(device_.device(), f.done.get()) == VK_SUCCESS)
      frames_completed_ = f.number;
  return frames_completed_;
}

VkResult Renderer::render(std::span<const ViewTarget> views, std::span<FrameReadback* const> readbacks,
                          std::span<const Dissolve> dissolves) {
  const uint64_t number = frames_submitted_ + 1;
  // Any failure before the submission frees the readback slots this frame took.
  struct CancelReadbacks {
    std::span<FrameReadback* const> readbacks;
    uint64_t number;
    bool submitted = false;
    ~CancelReadbacks() {
      if (!submitted)
        for (FrameReadback* r : readbacks) r->cancel(number);
    }
  } cancel{readbacks, number};
  try {
    std::vector<RenderPassViews>& passes = impl_->passes;
    group_into_passes(views, stereo_mode_ == StereoMode::layer_by_layer, passes);
    if (!dissolves.empty()) {
      if (!impl_->dissolve) impl_->dissolve = std::make_unique<DissolvePass>(device_);  // once, at the first
      impl_->dissolve->check(dissolves);
    }
    frame_slot_ = (frame_slot_ + 1) % frames_in_flight;
    Frame& f = impl_->frames[frame_slot_];
    const VkDevice d = device_.device();
    const VkFence done = f.done.get();
    if (lost_) return VK_ERROR_DEVICE_LOST;  // last_error_ still says where it was lost
    if (f.submitted) {
      if (const VkResult r = wait_for(done, "vkWaitForFences (frame)"); r != VK_SUCCESS) return r;
      vk_check(vkResetFences(d, 1, &done), "vkResetFences (frame)");
      f.submitted = false;
      frames_completed_ = std::max(frames_completed_, f.number);
      collect_pass_times(f);
    }
    deletion_.begin_frame(frame_slot_);

    const GpuScene& scene = *impl_->scene;
    std::vector<uint32_t>& views_offsets = impl_->views_offsets;
    views_offsets.clear();
    for (size_t p = 0; p < passes.size(); ++p) {
      const TargetDesc& desc = passes[p].target->desc();
      views_offsets.push_back(f.views->write(static_cast<uint32_t>(p),
                                             gpu_views({passes[p].views.data(), passes[p].view_count}, desc.width_px,
                                                       desc.height_px)));
    }
    const FrameBindings bindings{&f.light, &f.views->buffer(), f.views->slot_bytes(), impl_->shadow_map.view(),
                                 impl_->shadow_map.sampler()};
    WorldBounds bounds_world;
    prepare_avatar_frame(device_, f.avatar, bindings, scene.avatars, impl_->avatars, scene.punctual_lights,
                         bounds_world, f.avatar_draws, f.skin_jobs);
    for (const MeshInstance& instance : scene.instances)
      bounds_world.add_transformed(instance.world_from_object, scene.meshes[instance.mesh].bounds_object);

    // The shadow pass's view block: the light's projection as eye 0, after the views' blocks.
    const DirectionalLight& light = scene.light;
    const ShadowCaster caster = shadow_caster(light, scene.punctual_lights);
    const uint32_t map_px = impl_->shadow_map.size_px();
    ShadowProjection shadow;
    if (caster.kind == ShadowCaster::Kind::spot) {
      const PunctualLight& spot = scene.punctual_lights[caster.spot];
      shadow = fit_spot_shadow(spot.position_world, spot.beam_world, spot.outer_cone_rad, bounds_world, map_px);
    } else {
      shadow = fit_shadow(light.direction_world, bounds_world, map_px);
    }
    GpuViews light_view{};
    light_view.clip_from_world[0] = shadow.clip_from_world;
    light_view.viewport_px = glm::vec4(float(impl_->shadow_map.size_px()));
    const uint32_t shadow_offset = f.views->write(static_cast<uint32_t>(passes.size()), light_view);
    f.views->flush(device_);
    const LightUniforms uniforms = light_uniforms(light, scene.punctual_lights, caster, shadow, map_px);
    std::memcpy(f.light.memory.mapped(), &uniforms, sizeof uniforms);
    flush_host_writes(device_, f.light);

    vk_check(vkResetCommandPool(d, f.pool.get(), 0), "vkResetCommandPool (frame)");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk_check(vkBeginCommandBuffer(f.commands, &begin), "vkBeginCommandBuffer (frame)");
    f.timed = pass_timing_;
    if (f.timed) {
      if (!f.timer) f.timer = std::make_unique<PassTimer>(device_);
      f.timer->begin_frame(f.commands);
    }
    record_skinning(f.commands, impl_->avatar_pipeline, f.avatar, f.skin_jobs);
    mark(f, RenderPass::skinning);
    const DetailChoice shadow_detail{{&shadow.clip_from_world, 1}, glm::vec2(float(map_px)),
                                     quality_settings(quality_).coarse_error_px, &coarse_draws_};
    record_shadow(f.commands, caster.kind != ShadowCaster::Kind::none, shadow_offset, f,
                  static_shadow_key(f.avatar_draws, shadow.clip_from_world), shadow_detail);
    mark(f, RenderPass::shadow);
    record(f.commands, passes, views_offsets, f);
    if (!dissolves.empty()) impl_->dissolve->record(f.commands, dissolves);
    for (FrameReadback* readback : readbacks) readback->record(f.commands, number);
    vk_check(vkEndCommandBuffer(f.commands), "vkEndCommandBuffer (frame)");

    VkCommandBufferSubmitInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    command_info.commandBuffer = f.commands;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &command_info;
    vk_check(device_.submit(submit, done), "vkQueueSubmit2 (frame)");
    f.submitted = true;
    f.number = number;
    frames_submitted_ = number;
    cancel.submitted = true;
    return VK_SUCCESS;
  } catch (const VulkanError& e) {
    last_error_ = e.what();
    if (e.result == VK_ERROR_DEVICE_LOST) lost_ = true;
    return e.result;
  } catch (const std::exception& e) {  // views that do not fit their targets, too many passes
    last_error_ = e.what();
    return VK_ERROR_UNKNOWN;
  }
}

VkResult Renderer::wait_for(VkFence fence, const char* call) {
  const VkResult r = fence_wait_(device_.device(), 1, &fence, VK_TRUE, frame_timeout_ns_);
  if (r == VK_SUCCESS) return r;
  // Only on failure is a message built.
  last_error_ = std::string(call) + ": " + result_name(r);
  if (r == VK_TIMEOUT)
    last_error_ += " (the GPU has not finished a frame in " + std::to_string(frame_timeout_ns_ / 1000000) +
                   " ms; the frame is kept and waited for again next time)";
  if (r == VK_ERROR_DEVICE_LOST) {
    lost_ = true;
    last_error_ += " (every later frame fails at once; make the device and the renderer anew)";
  }
  return r;
}

VkResult Renderer::finish() {
  if (lost_) return VK_ERROR_DEVICE_LOST;
  for (Frame& f : impl_->frames) {
    if (!f.submitted) continue;
    const VkFence done = f.done.get();
    if (const VkResult r = wait_for(done, "vkWaitForFences (finish)"); r != VK_SUCCESS) return r;
    vkResetFences(device_.device(), 1, &done);
    f.submitted = false;
    frames_completed_ = std::max(frames_completed_, f.number);
    collect_pass_times(f);
  }
  deletion_.flush_all();
  return VK_SUCCESS;
}

void Renderer::record_shadow(VkCommandBuffer commands, bool draw_casters, uint32_t views_offset, const Frame& frame,
                             uint64_t static_key, const DetailChoice& detail) {
  // Cleared every frame even without shadows: the shaders' set binds the map in its read layout.
  const ShadowMap& map = impl_->shadow_map;
  if (!draw_casters) {
    map.begin_rendering(commands);
    map.end_rendering(commands);
    return;
  }
  Casters which = Casters::all;
  if (static_shadow_cache_) {
    // The fixed casters' map again only when it would differ from the one kept.
    if (static_map_key_ != static_key) {
      map.begin_static_rendering(commands);
      record_avatar_shadow_draws(commands, impl_->avatar_pipeline, frame.avatar, frame.avatar_draws, views_offset,
                                 Casters::fixed, detail);
      map.end_static_rendering(commands);
      static_map_key_ = static_key;
      ++static_shadow_draws_;
    }
    map.begin_rendering_over_static(commands);
    which = Casters::moving;
  } else {
    map.begin_rendering(commands);
  }
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipeline.shadow_pipeline());
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipeline.layout(), 0, 1, &frame.light_set,
                          1, &views_offset);
  for (const MeshInstance& instance : impl_->scene->instances) record_mesh(commands, instance);
  record_avatar_shadow_draws(commands, impl_->avatar_pipeline, frame.avatar, frame.avatar_draws, views_offset, which,
                             detail);
  map.end_rendering(commands);
}

void Renderer::record_mesh(VkCommandBuffer commands, const MeshInstance& instance) {
  const GpuScene& scene = *impl_->scene;
  const GpuMesh& mesh = scene.meshes[instance.mesh];
  if (mesh.index_count == 0) return;
  DrawConstants c{};
  c.world_from_object = instance.world_from_object;
  const glm::mat3 normals = glm::transpose(glm::inverse(glm::mat3(instance.world_from_object)));
  for (int i = 0; i < 3; ++i) c.world_from_object_normals[i] = glm::vec4(normals[i], 0.0f);
  c.base_color = scene.materials[instance.material].base_color;
  vkCmdPushConstants(commands, impl_->pipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof c, &c);
  const VkBuffer buffers[3] = {mesh.buffer.get(), mesh.buffer.get(), mesh.buffer.get()};
  const VkDeviceSize offsets[3] = {0, mesh.normals_offset, mesh.colors_offset};
  vkCmdBindVertexBuffers(commands, 0, 3, buffers, offsets);
  vkCmdBindIndexBuffer(commands, mesh.buffer.get(), mesh.indices_offset, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(commands, mesh.index_count, 1, 0, 0, 0);
}

void Renderer::record(VkCommandBuffer commands, std::span<const RenderPassViews> passes,
                      std::span<const uint32_t> views_offsets, const Frame& frame) {
  const GpuScene& scene = *impl_->scene;
  const VkDescriptorSet light_set = frame.light_set;
  for (size_t p = 0; p < passes.size(); ++p) {
    const OffscreenTarget& target = *passes[p].target;
    const TargetDesc& desc = target.desc();
    const int layer = passes[p].layer;
    const uint32_t view_mask = layer < 0 ? target.view_mask() : 0u;
    if (layer < 0)
      target.begin_rendering(commands, scene.clear_color);
    else
      target.begin_rendering_layer(commands, scene.clear_color, uint32_t(layer));
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipeline.pipeline(desc.samples, view_mask));
    const VkViewport viewport{0.0f, 0.0f, float(desc.width_px), float(desc.height_px), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {desc.width_px, desc.height_px}};
    vkCmdSetViewport(commands, 0, 1, &viewport);
    vkCmdSetScissor(commands, 0, 1, &scissor);
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, impl_->pipeline.layout(), 0, 1, &light_set, 1,
                            &views_offsets[p]);
    for (const MeshInstance& instance : scene.instances) record_mesh(commands, instance);
    // Inside a multiview pass a timestamp takes one query per view (Vulkan spec,
    // vkCmdWriteTimestamp2).
    const uint32_t queries = view_mask == 0 ? 1u : uint32_t(__builtin_popcount(view_mask));
    const AvatarDrawPhases phases = split_into_phases(frame.avatar_draws);
    std::array<glm::mat4, 2> clip_from_world;
    for (uint32_t v = 0; v < passes[p].view_count; ++v) {
      const View& view = passes[p].views[v];
      clip_from_world[v] = clip_from_view(view.fov, view.near_m, view.far_m) * view_from_world(view.world_from_view);
    }
    const DetailChoice detail{{clip_from_world.data(), passes[p].view_count},
                              glm::vec2(float(desc.width_px), float(desc.height_px)),
                              quality_settings(quality_).coarse_error_px, &coarse_draws_};
    DrawOrder& order = impl_->draw_order;
    order_draws(phases, passes[p].views[0].world_from_view.position_m, {clip_from_world.data(), passes[p].view_count},
                order);
    record_avatar_depth(commands, impl_->avatar_pipeline, frame.avatar, phases.opaque, views_offsets[p], desc,
                        view_mask, order.prepass, detail);
    record_avatar_draws(commands, impl_->avatar_pipeline, frame.avatar, phases.opaque, views_offsets[p], desc,
                        view_mask, order.colour, detail);
    mark(frame, RenderPass::colour, queries);
    record_avatar_draws(commands, impl_->avatar_pipeline, frame.avatar, phases.outlines, views_offsets[p], desc,
                        view_mask, order.outlines, detail);
    mark(frame, RenderPass::outline, queries);
    record_avatar_draws(commands, impl_->avatar_pipeline, frame.avatar, phases.blended, views_offsets[p], desc,
                        view_mask, order.blended, detail);
    mark(frame, RenderPass::blend, queries);
    if (layer < 0)
      target.end_rendering(commands);
    else
      target.end_rendering_layer(commands, uint32_t(layer));
    mark(frame, RenderPass::resolve);
  }
}

void Renderer::mark(const Frame& frame, RenderPass pass, uint32_t queries) {
  if (frame.timed && frame.timer) frame.timer->mark(frame.commands, pass, queries);
}

void Renderer::collect_pass_times(Frame& frame) {
  if (!frame.timed || !frame.timer) return;
  const PassTimes times = frame.timer->read();
  if (times.measured) pass_times_ = times;
  frame.timed = false;
}

}  // namespace mesen::render
