// Staged and in-place uploads (upload.hpp).
#include "upload.hpp"

#include "barriers.hpp"

#include "mip_chain.hpp"

#include <algorithm>
#include <cstring>

namespace mesen::render {

Buffer upload_buffer(Device& device, std::span<const std::byte> bytes, VkBufferUsageFlags usage,
                     const std::string& what) {
  const VkDeviceSize size = std::max<VkDeviceSize>(bytes.size(), 4);
  Buffer buffer = make_buffer(device, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, what);
  if (buffer.memory.mapped() != nullptr) {
    if (!bytes.empty()) std::memcpy(buffer.memory.mapped(), bytes.data(), bytes.size());
    flush_host_writes(device, buffer);
    return buffer;
  }
  Buffer staging = make_buffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, what + " (staging)");
  if (!bytes.empty()) std::memcpy(staging.memory.mapped(), bytes.data(), bytes.size());
  flush_host_writes(device, staging);
  device.submit_and_wait([&](VkCommandBuffer commands) {
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(commands, staging.get(), buffer.get(), 1, &region);
    // Later submissions read it as vertices, indices and storage (skin.comp too): a barrier here
    // covers them (submission order carries it, spec 7.4 "Execution and Memory Dependencies").
    record_memory_barrier(commands, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                               VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT});
  });
  return buffer;
}

Image upload_rgba8_image(Device& device, uint32_t width_px, uint32_t height_px, const uint8_t* rgba, VkFormat format,
                         const std::string& what, bool mipmapped) {
  const std::vector<MipLevel> below =
      mipmapped ? mip_chain(rgba, width_px, height_px, format == VK_FORMAT_R8G8B8A8_SRGB) : std::vector<MipLevel>{};
  const auto levels = static_cast<uint32_t>(below.size() + 1);
  Image image = make_image(device,
                           {width_px, height_px, format, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                            VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, 1, levels},
                           what);
  // Every level one after the other in the staging buffer (each a multiple of 4 bytes, as
  // vkCmdCopyBufferToImage wants its offsets for this format).
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize bytes = 0;
  for (uint32_t l = 0; l < levels; ++l) {
    VkBufferImageCopy region{};
    region.bufferOffset = bytes;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
    region.imageExtent = l == 0 ? VkExtent3D{width_px, height_px, 1} : VkExtent3D{below[l - 1].width_px, below[l - 1].height_px, 1};
    regions.push_back(region);
    bytes += VkDeviceSize(region.imageExtent.width) * region.imageExtent.height * 4;
  }
  Buffer staging = make_buffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, what + " (staging)");
  auto* out = static_cast<uint8_t*>(staging.memory.mapped());
  std::memcpy(out, rgba, size_t(width_px) * height_px * 4);
  for (uint32_t l = 1; l < levels; ++l)
    std::memcpy(out + regions[l].bufferOffset, below[l - 1].rgba.data(), below[l - 1].rgba.size());
  flush_host_writes(device, staging);
  device.submit_and_wait([&](VkCommandBuffer commands) {
    record_barrier(commands, image_barrier(image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_NONE},
                                           {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, 0, 1, levels));
    vkCmdCopyBufferToImage(commands, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(regions.size()), regions.data());
    record_barrier(commands, image_barrier(image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                           {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                                           {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                                           0, 1, levels));
  });
  return image;
}

}  // namespace mesen::render
