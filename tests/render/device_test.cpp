// The device on lavapipe: Vulkan 1.3 with the features the renderer needs, validation that really
// reports misuse, results named by the call, and the sub-allocator's blocks shared.
#include "mesen/render/resources.hpp"
#include "mesen/render/vk_check.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

using DeviceTest = RenderTest;

TEST(VulkanError, NamesTheCallAndTheResult) {
  EXPECT_STREQ(VulkanError("vkCreateImage", VK_ERROR_OUT_OF_DEVICE_MEMORY).what(),
               "vkCreateImage: VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_EQ(result_name(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST");
  EXPECT_EQ(result_name(static_cast<VkResult>(-12345)), "VkResult(-12345)");
  EXPECT_THROW(vk_check(VK_ERROR_INITIALIZATION_FAILED, "vkCreateDevice"), VulkanError);
}

TEST_F(DeviceTest, IsLavapipeWithVulkan13) {
  EXPECT_EQ(device->properties().deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU);
  EXPECT_NE(device->name().find("llvmpipe"), std::string::npos) << device->name();
  EXPECT_GE(device->properties().apiVersion, VK_API_VERSION_1_3);
}

TEST_F(DeviceTest, ValidationReportsMisuse) {
  // An image of width 0 breaks VUID-VkImageCreateInfo-extent-00944: the layer must say so, or
  // "no messages" in every other test proves nothing.
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {0, 4, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImage image = VK_NULL_HANDLE;
  const VkResult r = vkCreateImage(device->device(), &info, nullptr, &image);
  if (r == VK_SUCCESS) vkDestroyImage(device->device(), image, nullptr);
  const std::vector<std::string> messages = device->validation_messages();
  ASSERT_FALSE(messages.empty());
  EXPECT_NE(messages.front().find("VUID-VkImageCreateInfo-extent-00944"), std::string::npos) << messages.front();
  device->clear_validation_messages();
}

TEST_F(DeviceTest, SmallBuffersShareOneBlockAtAlignedOffsets) {
  const size_t blocks_before = device->allocator().block_count();
  std::vector<Buffer> buffers;
  for (int i = 0; i < 50; ++i)
    buffers.push_back(make_buffer(*device, 1000 + VkDeviceSize(i), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true, "test"));
  EXPECT_LE(device->allocator().block_count(), blocks_before + 1);
  for (size_t i = 0; i < buffers.size(); ++i) {
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device->device(), buffers[i].get(), &req);
    EXPECT_EQ(buffers[i].memory.offset() % req.alignment, 0u);
    ASSERT_NE(buffers[i].memory.mapped(), nullptr);
    for (size_t j = 0; j < i; ++j)  // no two ranges overlap
      if (buffers[i].memory.memory() == buffers[j].memory.memory()) {
        EXPECT_TRUE(buffers[i].memory.offset() >= buffers[j].memory.offset() + buffers[j].memory.size() ||
                    buffers[j].memory.offset() >= buffers[i].memory.offset() + buffers[i].memory.size());
      }
  }
}

TEST_F(DeviceTest, RejectsATargetSizeItCannotRender) {
  EXPECT_THROW(OffscreenTarget(*device, {0, 100, VK_SAMPLE_COUNT_1_BIT}), std::runtime_error);
  EXPECT_THROW(OffscreenTarget(*device, {64, 64, VK_SAMPLE_COUNT_2_BIT}), std::runtime_error);
}

}  // namespace
}  // namespace mesen::render::test
