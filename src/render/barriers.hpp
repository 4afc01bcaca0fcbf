// Pipeline barriers (synchronization2) in the few shapes the renderer uses: one helper for the
// targets, the shadow maps, uploads, skinning and readback, so each states only its stages,
// accesses and layouts.
#pragma once

#include <vulkan/vulkan.h>

namespace mesen::render {

struct Access {
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

// An image layout change (or none: from == to) of `levels` mip levels from 0 and `layers`
// layers from first_layer, after `before` and before `after`.
VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                    Access before, Access after, uint32_t first_layer = 0, uint32_t layers = 1,
                                    uint32_t levels = 1);
void record_barriers(VkCommandBuffer commands, const VkImageMemoryBarrier2* barriers, uint32_t count);
inline void record_barrier(VkCommandBuffer commands, const VkImageMemoryBarrier2& barrier) {
  record_barriers(commands, &barrier, 1);
}
// A global memory dependency (buffers: uploads, skinned vertices, readback).
void record_memory_barrier(VkCommandBuffer commands, Access before, Access after);

}  // namespace mesen::render
