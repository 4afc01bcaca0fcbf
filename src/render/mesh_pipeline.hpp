// The graphics pipeline for lit meshes (shaders/mesh.vert, shaders/lit.frag) for dynamic
// rendering into OffscreenTarget's formats, one per sample count and view mask (mono or
// multiview stereo), and the layouts its draws use.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/handles.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <map>

namespace mesen::render {

// shaders/mesh.vert's push constants (std430: a mat3 is three vec4 columns).
struct DrawConstants {
  glm::mat4 world_from_object;
  glm::vec4 world_from_object_normals[3];
  glm::vec4 base_color;
};
static_assert(sizeof(DrawConstants) == 128, "push constants must fit the 128 bytes every device has");

// Vertex streams: binding 0 positions (vec3), 1 normals (vec3), 2 colours (vec4).
class MeshPipeline {
 public:
  // shadow_kernel_radius: the quality level's (quality.hpp).
  MeshPipeline(Device& device, int shadow_kernel_radius);

  VkPipeline pipeline(VkSampleCountFlagBits samples, uint32_t view_mask);  // made on first use
  // Depth only, into ShadowMap's format, back faces only (the lit fronts are never their own
  // casters) with a slope-scaled bias; made on first use.
  VkPipeline shadow_pipeline();
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout light_set_layout() const { return set_layout_.get(); }

 private:
  Device& device_;
  int shadow_kernel_radius_;
  UniqueShaderModule vertex_;
  UniqueShaderModule fragment_;
  UniqueDescriptorSetLayout set_layout_;
  UniquePipelineLayout layout_;
  std::map<std::pair<VkSampleCountFlagBits, uint32_t>, UniquePipeline> pipelines_;
  UniquePipeline shadow_;

  UniquePipeline make(VkSampleCountFlagBits samples, uint32_t view_mask, bool depth_only);
};

}  // namespace mesen::render
