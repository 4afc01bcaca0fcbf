// Timestamp queries per frame slot (pass_timer.hpp).
#include "pass_timer.hpp"

#include "mesen/render/vk_check.hpp"

#include <vector>

namespace mesen::render {

const char* render_pass_name(RenderPass pass) {
  switch (pass) {
    case RenderPass::skinning: return "skinning";
    case RenderPass::shadow: return "shadow";
    case RenderPass::colour: return "colour";
    case RenderPass::outline: return "outline";
    case RenderPass::blend: return "blend";
    case RenderPass::resolve: return "resolve";
  }
  return "?";
}

PassTimer::PassTimer(Device& device) : device_(device.device()) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device(), &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical_device(), &count, families.data());
  if (device.queue_family() >= count || families[device.queue_family()].timestampValidBits == 0) return;
  ns_per_tick_ = double(device.properties().limits.timestampPeriod);
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = max_marks;
  vk_check(vkCreateQueryPool(device_, &info, nullptr, &pool_), "vkCreateQueryPool (pass timer)");
}

PassTimer::~PassTimer() {
  if (pool_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_, pool_, nullptr);
}

void PassTimer::begin_frame(VkCommandBuffer commands) {
  used_ = 0;
  if (!available()) return;
  vkCmdResetQueryPool(commands, pool_, 0, max_marks);
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 0);
  first_of_mark_[0] = true;
  used_ = 1;
}

void PassTimer::mark(VkCommandBuffer commands, RenderPass pass, uint32_t queries) {
  if (!available() || used_ == 0 || used_ + queries > max_marks) return;
  for (uint32_t q = 0; q < queries; ++q) {
    pass_of_[used_ + q] = pass;
    first_of_mark_[used_ + q] = q == 0;
  }
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, used_);
  used_ += queries;
}

PassTimes PassTimer::read() {
  PassTimes times;
  if (!available() || used_ < 2) return times;
  const VkResult r = vkGetQueryPoolResults(device_, pool_, 0, used_, used_ * sizeof(uint64_t), ticks_.data(),
                                           sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
  if (r != VK_SUCCESS) return times;
  // Each mark's first query against the previous mark's first.
  uint32_t previous = 0;
  for (uint32_t q = 1; q < used_; ++q) {
    if (!first_of_mark_[q]) continue;
    times.ms[size_t(pass_of_[q])] += 1e-6 * ns_per_tick_ * double(ticks_[q] - ticks_[previous]);
    previous = q;
  }
  times.measured = true;
  return times;
}

}  // namespace mesen::render
