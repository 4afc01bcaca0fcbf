// The pipeline behind render::Dissolve: one triangle over `onto`, its fragment shader fetching
// `from`'s pixel, fixed-function blending weighing the two by the blend constant. Both targets
// are the renderer's own one-layer pictures of one size (their images in TRANSFER_SRC_OPTIMAL
// after a frame's passes), and stay so after it. Descriptor sets are made once per `from` image
// and kept: a frame allocates nothing.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/dissolve.hpp"
#include "mesen/render/handles.hpp"

#include <vulkan/vulkan.h>

#include <span>
#include <vector>

namespace mesen::render {

class DissolvePass {
 public:
  explicit DissolvePass(Device& device);
  // Throws std::invalid_argument for targets it cannot blend (different sizes, stereo, an
  // external image), VulkanError when the sets run out; checked before anything is recorded.
  void check(std::span<const Dissolve> dissolves);
  void record(VkCommandBuffer commands, std::span<const Dissolve> dissolves);

 private:
  VkDescriptorSet set_for(VkImageView view);

  Device& device_;
  UniqueSampler sampler_;
  UniqueDescriptorSetLayout set_layout_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
  UniqueDescriptorPool pool_;
  struct Bound {
    VkImageView view;
    VkDescriptorSet set;
  };
  std::vector<Bound> sets_;  // one per `from` image seen
};

}  // namespace mesen::render
