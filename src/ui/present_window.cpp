#include "mesen/ui/present_window.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/vk_check.hpp"

namespace mesen::ui {
namespace {

constexpr uint64_t kWaitNs = 100'000'000;  // the longest a frame waits for the window (100 ms)

void blit(VkCommandBuffer cb, const render::OffscreenTarget& from, VkImage to, float x, float y, float w, float h) {
  VkImageBlit2 region{};
  region.sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2;
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {int32_t(from.desc().width_px), int32_t(from.desc().height_px), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[0] = {int32_t(x), int32_t(y), 0};
  region.dstOffsets[1] = {int32_t(x + w), int32_t(y + h), 1};
  VkBlitImageInfo2 info{};
  info.sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2;
  info.srcImage = from.output_image();
  info.srcImageLayout = from.final_layout();
  info.dstImage = to;
  info.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  info.regionCount = 1;
  info.pRegions = &region;
  info.filter = VK_FILTER_LINEAR;
  vkCmdBlitImage2(cb, &info);
}

void image_barrier(VkCommandBuffer cb, VkImage image, VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 src_stage,
                   VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkImageMemoryBarrier2 barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
  barrier.srcStageMask = src_stage;
  barrier.srcAccessMask = src_access;
  barrier.dstStageMask = dst_stage;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  // And every earlier write on the queue (the renderer's pictures) visible to the blits.
  VkMemoryBarrier2 memory{};
  memory.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
  memory.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  memory.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  memory.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  memory.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  VkDependencyInfo dependency{};
  dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &memory;
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cb, &dependency);
}

}  // namespace

std::vector<std::string> window_instance_extensions() {
  if (glfwInit() != GLFW_TRUE) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw std::runtime_error(std::string("no window: GLFW could not start (") + (why ? why : "no display") +
                             "); a window needs a display (DISPLAY, or xvfb-run)");
  }
  if (glfwVulkanSupported() != GLFW_TRUE) throw std::runtime_error("no window: GLFW finds no Vulkan loader for windows");
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr) throw std::runtime_error("no window: GLFW knows no Vulkan surface for this display");
  return std::vector<std::string>(names, names + count);
}

void poll_window_events() { glfwPollEvents(); }

PresentWindow::PresentWindow(render::Device& device, uint32_t width_px, uint32_t height_px, const std::string& title)
    : device_(device), wanted_width_px_(width_px), wanted_height_px_(height_px) {
  try {
    window_instance_extensions();  // GLFW started, or why not
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(int(width_px), int(height_px), title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) throw std::runtime_error("window: GLFW could not open one");
    render::vk_check(glfwCreateWindowSurface(device.instance(), window_, nullptr, &surface_), "glfwCreateWindowSurface");
    VkBool32 presents = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(device.physical_device(), device.queue_family(), surface_, &presents);
    if (!presents) throw std::runtime_error("window: the device's queue cannot show pictures in it");
    make_swapchain();
    VkDevice dev = device.device();
    VkCommandPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = device.queue_family();
    render::vk_check(vkCreateCommandPool(dev, &pool_info, nullptr, &pool_), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = kFramesInFlight;
    render::vk_check(vkAllocateCommandBuffers(dev, &alloc, commands_.data()), "vkAllocateCommandBuffers");
    for (int k = 0; k < kFramesInFlight; ++k) {
      VkFenceCreateInfo fence_info{};
      fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
      fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      render::vk_check(vkCreateFence(dev, &fence_info, nullptr, &fences_[size_t(k)]), "vkCreateFence");
      VkSemaphoreCreateInfo semaphore_info{};
      semaphore_info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
      render::vk_check(vkCreateSemaphore(dev, &semaphore_info, nullptr, &acquired_[size_t(k)]), "vkCreateSemaphore");
    }
  } catch (...) {
    destroy();
    throw;
  }
}

PresentWindow::~PresentWindow() { destroy(); }

bool PresentWindow::closed() const { return window_ == nullptr || glfwWindowShouldClose(window_); }

void PresentWindow::fail(const std::string& what) {
  if (error_.empty()) error_ = what;
}

void PresentWindow::make_swapchain() {
  VkDevice dev = device_.device();
  VkSurfaceCapabilitiesKHR caps{};
  render::vk_check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical_device(), surface_, &caps),
                   "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  extent_ = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : VkExtent2D{wanted_width_px_, wanted_height_px_};
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical_device(), surface_, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical_device(), surface_, &count, formats.data());
  if (formats.empty()) throw std::runtime_error("window: it offers no image format");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
      chosen = f;
  format_ = chosen.format;
  vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical_device(), surface_, &count, nullptr);
  std::vector<VkPresentModeKHR> modes(count);
  vkGetPhysicalDeviceSurfacePresentModesKHR(device_.physical_device(), surface_, &count, modes.data());
  // Never held to the display's refresh: the show's loop draws its windows between its ticks.
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  for (const VkPresentModeKHR m : {VK_PRESENT_MODE_FIFO_KHR, VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(modes.begin(), modes.end(), m) != modes.end()) mode = m;
  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface_;
  info.minImageCount = std::max(caps.minImageCount, 2u);
  if (caps.maxImageCount > 0) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  render::vk_check(vkCreateSwapchainKHR(dev, &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");
  vkGetSwapchainImagesKHR(dev, swapchain_, &count, nullptr);
  images_.resize(count);
  vkGetSwapchainImagesKHR(dev, swapchain_, &count, images_.data());

  if (pass_ == VK_NULL_HANDLE) {
    // Whatever is drawn over the blitted pictures: load, and leave the image for the presentation.
    VkAttachmentDescription attachment{};
    attachment.format = format_;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    VkRenderPassCreateInfo pass_info{};
    pass_info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    pass_info.attachmentCount = 1;
    pass_info.pAttachments = &attachment;
    pass_info.subpassCount = 1;
    pass_info.pSubpasses = &subpass;
    render::vk_check(vkCreateRenderPass(dev, &pass_info, nullptr, &pass_), "vkCreateRenderPass");
  }
  for (VkImage image : images_) {
    VkImageViewCreateInfo view_info{};
    view_info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format_;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    render::vk_check(vkCreateImageView(dev, &view_info, nullptr, &view), "vkCreateImageView");
    views_.push_back(view);
    VkFramebufferCreateInfo fb_info{};
    fb_info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb_info.renderPass = pass_;
    fb_info.attachmentCount = 1;
    fb_info.pAttachments = &view;
    fb_info.width = extent_.width;
    fb_info.height = extent_.height;
    fb_info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    render::vk_check(vkCreateFramebuffer(dev, &fb_info, nullptr, &framebuffer), "vkCreateFramebuffer");
    framebuffers_.push_back(framebuffer);
    VkSemaphoreCreateInfo semaphore_info{};
    semaphore_info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    render::vk_check(vkCreateSemaphore(dev, &semaphore_info, nullptr, &semaphore), "vkCreateSemaphore");
    rendered_.push_back(semaphore);
  }
  needs_new_swapchain_ = false;
}

void PresentWindow::destroy_swapchain() {
  VkDevice dev = device_.device();
  for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(dev, f, nullptr);
  for (VkImageView v : views_) vkDestroyImageView(dev, v, nullptr);
  for (VkSemaphore s : rendered_) vkDestroySemaphore(dev, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  rendered_.clear();
  images_.clear();
  if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

void PresentWindow::destroy() {
  VkDevice dev = device_.device();
  for (VkFence f : fences_)
    if (f) vkWaitForFences(dev, 1, &f, VK_TRUE, 2'000'000'000);
  destroy_swapchain();
  for (VkFence& f : fences_) {
    if (f) vkDestroyFence(dev, f, nullptr);
    f = VK_NULL_HANDLE;
  }
  for (VkSemaphore& s : acquired_) {
    if (s) vkDestroySemaphore(dev, s, nullptr);
    s = VK_NULL_HANDLE;
  }
  if (pool_) vkDestroyCommandPool(dev, pool_, nullptr);
  if (pass_) vkDestroyRenderPass(dev, pass_, nullptr);
  pool_ = VK_NULL_HANDLE;
  pass_ = VK_NULL_HANDLE;
  if (surface_) vkDestroySurfaceKHR(device_.instance(), surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
}

bool PresentWindow::show(const std::vector<Picture>& pictures, const std::function<void(VkCommandBuffer)>& draw) {
  if (closed()) return false;
  try {
    VkDevice dev = device_.device();
    const VkFence fence = fences_[size_t(slot_)];
    if (vkWaitForFences(dev, 1, &fence, VK_TRUE, kWaitNs) != VK_SUCCESS) return false;  // the last frame is not done yet
    if (needs_new_swapchain_) {
      vkDeviceWaitIdle(dev);
      destroy_swapchain();
      make_swapchain();
    }
    uint32_t index = 0;
    const VkResult got = vkAcquireNextImageKHR(dev, swapchain_, kWaitNs, acquired_[size_t(slot_)], VK_NULL_HANDLE, &index);
    if (got == VK_ERROR_OUT_OF_DATE_KHR) {
      needs_new_swapchain_ = true;
      return false;
    }
    if (got == VK_TIMEOUT || got == VK_NOT_READY) return false;
    if (got != VK_SUCCESS && got != VK_SUBOPTIMAL_KHR) {
      fail(std::string("window: vkAcquireNextImageKHR: ") + render::result_name(got));
      return false;
    }
    vkResetFences(dev, 1, &fence);

    VkCommandBuffer cb = commands_[size_t(slot_)];
    vkResetCommandBuffer(cb, 0);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cb, &begin);
    VkImage image = images_[index];
    image_barrier(cb, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkClearColorValue grey = {{0.01f, 0.01f, 0.012f, 1.0f}};
    const VkImageSubresourceRange all = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &grey, 1, &all);
    VkMemoryBarrier2 cleared{};
    cleared.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    cleared.srcStageMask = cleared.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    cleared.srcAccessMask = cleared.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    VkDependencyInfo after_clear{};
    after_clear.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    after_clear.memoryBarrierCount = 1;
    after_clear.pMemoryBarriers = &cleared;
    vkCmdPipelineBarrier2(cb, &after_clear);
    for (const Picture& p : pictures)
      if (p.target) blit(cb, *p.target, image, p.x, p.y, p.width, p.height);
    image_barrier(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderPassBeginInfo pass_begin{};
    pass_begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    pass_begin.renderPass = pass_;
    pass_begin.framebuffer = framebuffers_[index];
    pass_begin.renderArea.extent = extent_;
    vkCmdBeginRenderPass(cb, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
    if (draw) draw(cb);
    vkCmdEndRenderPass(cb);
    vkEndCommandBuffer(cb);

    VkSemaphoreSubmitInfo wait{};
    wait.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    wait.semaphore = acquired_[size_t(slot_)];
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSemaphoreSubmitInfo signal{};
    signal.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signal.semaphore = rendered_[index];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo command{};
    command.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
    command.commandBuffer = cb;
    VkSubmitInfo2 submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &command;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    if (const VkResult r = device_.submit(submit, fence); r != VK_SUCCESS) {
      fail(std::string("window: vkQueueSubmit2: ") + render::result_name(r));
      return false;
    }
    VkPresentInfoKHR present{};
    present.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &rendered_[index];
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_;
    present.pImageIndices = &index;
    VkResult presented;
    {
      const std::lock_guard lock(device_.queue_mutex());
      presented = vkQueuePresentKHR(device_.queue(), &present);
    }
    slot_ = (slot_ + 1) % kFramesInFlight;
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
      needs_new_swapchain_ = true;
    } else if (presented != VK_SUCCESS) {
      fail(std::string("window: vkQueuePresentKHR: ") + render::result_name(presented));
      return false;
    }
    ++shown_;
    return true;
  } catch (const std::exception& e) {
    fail(std::string("window: ") + e.what());
    return false;
  }
}

}  // namespace mesen::ui
