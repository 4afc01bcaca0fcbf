// Avatars in one frame: their poses evaluated on the CPU by src/avatar (skinning matrices,
// morph weights, expression colours), written into the frame's storage buffers, and the draws
// that read them, in the order they must be recorded (opaque and masked, outlines, blended).
#pragma once

#include "avatar_pipeline.hpp"
#include "detail_level.hpp"
#include "gpu_avatar.hpp"
#include "light_cull.hpp"
#include "mesen/avatar/pose.hpp"
#include "shadow_fit.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/render/view.hpp"

#include <memory>
#include <span>
#include <vector>

namespace mesen::render {


// One primitive of one posed avatar for skin.comp (record_skinning): once a frame, whatever
// passes and views draw it.
struct SkinJob {
  const GpuAvatar* avatar = nullptr;
  const GpuPrimitive* primitive = nullptr;
  SkinJobConstants constants;
};

struct AvatarDraw {
  const GpuAvatar* avatar = nullptr;
  const GpuPrimitive* primitive = nullptr;
  uint32_t skinned_base = 0;  // its first vertex in AvatarFrameBuffers::skinned
  uint32_t material = 0;  // into this frame's materials
  uint32_t features = 0;  // the material's MaterialFeature bits
  DrawLights lights;      // the punctual lights that reach it
  glm::vec3 centre_world{0.0f};  // of its bounds (its avatar's where it is skinned or morphed)
  WorldBounds bounds_world;      // those bounds (empty: unknown, never culled)
  // Rigid and unmorphed, of a fixed instance (the set): its depth is drawn first (DrawOrder)
  // and its shadow kept (the static shadow map).
  bool fixed = false;
  glm::mat4 world_from_mesh{1.0f};  // a rigid draw's place (the static shadow map's key)
  AvatarShading shading = AvatarShading::pbr;
  bool blend = false;
  bool masked = false;  // alphaMode MASK: casts through shaders/caster.frag
  bool double_sided = false;
  bool depth_write = true;
};

// One frame slot's avatar data: host-visible storage buffers that grow when a frame needs more,
// and the set 0 that binds them with the frame's light uniforms.
struct AvatarFrameBuffers {
  Buffer joints;     // mat4 world_from_bind per joint slot
  Buffer morphs;     // ActiveMorph per active target
  Buffer materials;  // GpuMaterial per material of every instance
  Buffer skinned;    // SkinnedVertex per vertex of every drawn primitive, written by skin.comp
  VkDescriptorSet set = VK_NULL_HANDLE;
  bool set_written = false;
  // What prepare_avatar_frame builds each frame, kept so that it allocates only when it grows.
  struct Scratch {
    std::vector<glm::mat4> joints;
    std::vector<ActiveMorph> morphs;
    std::vector<GpuMaterial> materials;
    std::vector<AvatarDraw> opaque, outlines, blended;
    std::vector<uint32_t> skin_base;
    avatar::EvaluatedPose pose;  // each instance's in turn
    avatar::PoseScratch pose_scratch;
  } scratch;
};

// The GpuMaterial of a material with the pose's colours (expressions' material colour binds).
GpuMaterial gpu_material(const avatar::Material& material, const avatar::MaterialColors& colors);

// Per frame, so nothing throws past a VkResult: every instance must name an avatar in `avatars`
// (the renderer checks that when the instances are set). Throws VulkanError when a buffer
// cannot grow.
// What set 0 binds besides the avatars' own buffers.
struct FrameBindings {
  const Buffer* light = nullptr;
  const Buffer* views = nullptr;  // binding 4, a dynamic uniform buffer of views_range bytes
  VkDeviceSize views_range = 0;
  VkImageView shadow_map = VK_NULL_HANDLE;  // binding 5, in ShadowMap::read_layout
  VkSampler shadow_sampler = VK_NULL_HANDLE;
};

// bounds_world grows round every posed avatar (its nodes, padded for the flesh round them), for
// fitting the shadow map. Each draw lists the lights that reach it (light_cull.hpp): a rigid,
// unmorphed primitive by its own bounds, any other by its avatar's.
// `draws` gets the frame's draws in recording order, `jobs` its skinning work, one per drawn
// primitive of each instance (both replaced; their capacity reused).
void prepare_avatar_frame(Device& device, AvatarFrameBuffers& frame, const FrameBindings& bindings,
                          std::span<const AvatarInstance> instances,
                          const std::vector<std::unique_ptr<GpuAvatar>>& avatars, std::span<const PunctualLight> lights,
                          WorldBounds& bounds_world, std::vector<AvatarDraw>& draws, std::vector<SkinJob>& jobs);

// Records the skinning of every job (compute, outside any rendering) and the barrier that makes
// the skinned vertices visible to the vertex input of every pass after it.
void record_skinning(VkCommandBuffer commands, const AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                     std::span<const SkinJob> jobs);

// prepare_avatar_frame's draws in their three phases: opaque and masked, outlines, blended.
struct AvatarDrawPhases {
  std::span<const AvatarDraw> opaque, outlines, blended;
};
AvatarDrawPhases split_into_phases(const std::vector<AvatarDraw>& draws);

// One pass's opaque draws in the order that shades each pixel about once: a CPU rasteriser
// (llvmpipe) shades every fragment that passes the depth test, and the set drawn behind and
// before the people was much of a frame's cost. First the depth of the fixed draws (the set:
// few vertices, and big surfaces that hide each other), then the moving ones' colour (the
// people, tested against the set's depth), then the fixed ones' colour, which only their own
// nearest surfaces and nothing the people cover pass; each group nearest first by their bounds'
// centres from eye_world. Indices into the opaque draws; reused from frame to frame (no
// allocation once grown).
//
// Draws whose bounds lie wholly outside every view of the pass (clip_from_world, one per view)
// are left out: they would give no fragment, and their vertices cost a CPU rasteriser as much
// as any other's. The outlines and blended draws get the same test (outlines, in their order).
struct DrawOrder {
  std::vector<uint32_t> prepass;   // fixed, not alphaMode MASK (a cut-out texel must not hide)
  std::vector<uint32_t> colour;    // every opaque draw in view
  std::vector<uint32_t> outlines;  // into the phases' outlines
  std::vector<uint32_t> blended;   // into the phases' blended
};
struct AvatarDrawPhases;
void order_draws(const AvatarDrawPhases& phases, const glm::vec3& eye_world,
                 std::span<const glm::mat4> clip_from_world, DrawOrder& order);

// False only where the box is wholly outside one of the clip volume's planes in every view.
bool in_view(const WorldBounds& bounds_world, std::span<const glm::mat4> clip_from_world);

// Records the depth pre-pass of `order`'s draws into the pass's target (depth only).
void record_avatar_depth(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                         std::span<const AvatarDraw> draws, uint32_t views_offset, const TargetDesc& target,
                         uint32_t view_mask, std::span<const uint32_t> order, const DetailChoice& detail);

// Records draws for one pass inside its target's rendering (viewport and scissor set),
// reading its views at views_offset (ViewSlots::write): those `order` names (indices into
// draws), in that order, each at the level `detail` picks.
void record_avatar_draws(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                         std::span<const AvatarDraw> draws, uint32_t views_offset, const TargetDesc& target,
                         uint32_t view_mask, std::span<const uint32_t> order, const DetailChoice& detail);
// Records the shadow casters among the draws (opaque and masked surfaces, not outlines) inside
// the shadow map's rendering, reading the light's view at views_offset: all of them, or only the
// fixed ones (the static map), or only the moving ones (over the static map).
enum class Casters { all, fixed, moving };
void record_avatar_shadow_draws(VkCommandBuffer commands, AvatarPipeline& pipeline, const AvatarFrameBuffers& frame,
                                const std::vector<AvatarDraw>& draws, uint32_t views_offset, Casters which,
                                const DetailChoice& detail);

// What the static shadow map was drawn from: the fixed casters and their places, and the
// light's projection. Equal keys, equal maps.
uint64_t static_shadow_key(const std::vector<AvatarDraw>& draws, const glm::mat4& light_clip_from_world);

}  // namespace mesen::render
