#include "mesen/ui/console.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/vk_check.hpp"
#include "console_panels.hpp"

namespace mesen::ui {
namespace {

constexpr uint64_t kWaitNs = 100'000'000;  // the longest a frame waits for the window (100 ms)
constexpr int kFramesInFlight = 2;
float linear_of_srgb(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

void check_imgui_vk(VkResult result) {
  if (result != VK_SUCCESS) throw render::VulkanError("ImGui's Vulkan backend", result);
}

}  // namespace

std::vector<std::string> console_instance_extensions() {
  if (glfwInit() != GLFW_TRUE) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw std::runtime_error(std::string("no window: GLFW could not start (") + (why ? why : "no display") +
                             "); a console needs a display (DISPLAY, or xvfb-run)");
  }
  if (glfwVulkanSupported() != GLFW_TRUE) throw std::runtime_error("no window: GLFW finds no Vulkan loader for windows");
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr) throw std::runtime_error("no window: GLFW knows no Vulkan surface for this display");
  return std::vector<std::string>(names, names + count);
}

struct Console::Impl {
  render::Device& device;
  ConsoleOptions options;
  GLFWwindow* window = nullptr;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  std::vector<VkFramebuffer> framebuffers;
  std::vector<VkSemaphore> rendered;  // per swapchain image
  VkRenderPass pass = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkCommandPool commands_pool = VK_NULL_HANDLE;
  std::array<VkCommandBuffer, kFramesInFlight> commands{};
  std::array<VkFence, kFramesInFlight> fences{};
  std::array<VkSemaphore, kFramesInFlight> acquired{};
  int slot = 0;
  bool imgui_vulkan = false, imgui_glfw = false, needs_new_swapchain = false;
  uint64_t shown = 0;
  std::string error;
  // Keys pressed since the last frame: ImGui 1.86 keeps only whether a key is down, so a press
  // and release between two frames (the console draws a few times a second on lavapipe) would
  // be lost.
  std::vector<int> keys_pressed;
  ImGuiContext* context = nullptr;

  explicit Impl(render::Device& d, ConsoleOptions o) : device(d), options(std::move(o)) {}
  ~Impl() { destroy(); }

  void make_swapchain();
  void destroy_swapchain();
  void destroy();
  void fail(const std::string& what) {
    if (error.empty()) error = what;
  }
};

void Console::Impl::make_swapchain() {
  VkDevice dev = device.device();
  VkSurfaceCapabilitiesKHR caps{};
  render::vk_check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical_device(), surface, &caps),
                   "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  extent = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : VkExtent2D{options.width_px, options.height_px};
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical_device(), surface, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical_device(), surface, &count, formats.data());
  if (formats.empty()) throw std::runtime_error("console: the window offers no image format");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
      chosen = f;
  format = chosen.format;
  vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical_device(), surface, &count, nullptr);
  std::vector<VkPresentModeKHR> modes(count);
  vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical_device(), surface, &count, modes.data());
  // Never held to the display's refresh: the show's loop draws the console between its ticks.
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  for (const VkPresentModeKHR m : {VK_PRESENT_MODE_FIFO_KHR, VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(modes.begin(), modes.end(), m) != modes.end()) mode = m;
  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface;
  info.minImageCount = std::max(caps.minImageCount, 2u);
  if (caps.maxImageCount > 0) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  render::vk_check(vkCreateSwapchainKHR(dev, &info, nullptr, &swapchain), "vkCreateSwapchainKHR");
  vkGetSwapchainImagesKHR(dev, swapchain, &count, nullptr);
  images.resize(count);
  vkGetSwapchainImagesKHR(dev, swapchain, &count, images.data());

  if (pass == VK_NULL_HANDLE) {
    // ImGui draws over the blitted pictures: load, and leave the image for the presentation.
    VkAttachmentDescription attachment{};
    attachment.format = format;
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
    render::vk_check(vkCreateRenderPass(dev, &pass_info, nullptr, &pass), "vkCreateRenderPass");
  }
  for (VkImage image : images) {
    VkImageViewCreateInfo view_info{};
    view_info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view_info.image = image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    render::vk_check(vkCreateImageView(dev, &view_info, nullptr, &view), "vkCreateImageView");
    views.push_back(view);
    VkFramebufferCreateInfo fb_info{};
    fb_info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb_info.renderPass = pass;
    fb_info.attachmentCount = 1;
    fb_info.pAttachments = &view;
    fb_info.width = extent.width;
    fb_info.height = extent.height;
    fb_info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    render::vk_check(vkCreateFramebuffer(dev, &fb_info, nullptr, &framebuffer), "vkCreateFramebuffer");
    framebuffers.push_back(framebuffer);
    VkSemaphoreCreateInfo semaphore_info{};
    semaphore_info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    render::vk_check(vkCreateSemaphore(dev, &semaphore_info, nullptr, &semaphore), "vkCreateSemaphore");
    rendered.push_back(semaphore);
  }
  needs_new_swapchain = false;
}

void Console::Impl::destroy_swapchain() {
  VkDevice dev = device.device();
  for (VkFramebuffer f : framebuffers) vkDestroyFramebuffer(dev, f, nullptr);
  for (VkImageView v : views) vkDestroyImageView(dev, v, nullptr);
  for (VkSemaphore s : rendered) vkDestroySemaphore(dev, s, nullptr);
  framebuffers.clear();
  views.clear();
  rendered.clear();
  images.clear();
  if (swapchain) vkDestroySwapchainKHR(dev, swapchain, nullptr);
  swapchain = VK_NULL_HANDLE;
}

void Console::Impl::destroy() {
  VkDevice dev = device.device();
  for (VkFence f : fences)
    if (f) vkWaitForFences(dev, 1, &f, VK_TRUE, 2'000'000'000);
  if (imgui_vulkan) ImGui_ImplVulkan_Shutdown();
  if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
  if (context) ImGui::DestroyContext(context);
  imgui_vulkan = imgui_glfw = false;
  context = nullptr;
  destroy_swapchain();
  for (VkFence& f : fences) {
    if (f) vkDestroyFence(dev, f, nullptr);
    f = VK_NULL_HANDLE;
  }
  for (VkSemaphore& s : acquired) {
    if (s) vkDestroySemaphore(dev, s, nullptr);
    s = VK_NULL_HANDLE;
  }
  if (commands_pool) vkDestroyCommandPool(dev, commands_pool, nullptr);
  if (pool) vkDestroyDescriptorPool(dev, pool, nullptr);
  if (pass) vkDestroyRenderPass(dev, pass, nullptr);
  commands_pool = VK_NULL_HANDLE;
  pool = VK_NULL_HANDLE;
  pass = VK_NULL_HANDLE;
  if (surface) vkDestroySurfaceKHR(device.instance(), surface, nullptr);
  surface = VK_NULL_HANDLE;
  if (window) glfwDestroyWindow(window);
  window = nullptr;
}

Console::Console(render::Device& device, ConsoleOptions options) : impl_(std::make_unique<Impl>(device, std::move(options))) {
  Impl& m = *impl_;
  console_instance_extensions();  // GLFW started, or why not
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  m.window = glfwCreateWindow(int(m.options.width_px), int(m.options.height_px), m.options.title.c_str(), nullptr, nullptr);
  if (m.window == nullptr) throw std::runtime_error("console: GLFW could not open a window");
  render::vk_check(glfwCreateWindowSurface(device.instance(), m.window, nullptr, &m.surface), "glfwCreateWindowSurface");
  VkBool32 presents = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(device.physical_device(), device.queue_family(), m.surface, &presents);
  if (!presents) throw std::runtime_error("console: the device's queue cannot show pictures in this window");
  m.make_swapchain();

  VkDevice dev = device.device();
  VkCommandPoolCreateInfo pool_info{};
  pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = device.queue_family();
  render::vk_check(vkCreateCommandPool(dev, &pool_info, nullptr, &m.commands_pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = m.commands_pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = kFramesInFlight;
  render::vk_check(vkAllocateCommandBuffers(dev, &alloc, m.commands.data()), "vkAllocateCommandBuffers");
  for (int k = 0; k < kFramesInFlight; ++k) {
    VkFenceCreateInfo fence_info{};
    fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    render::vk_check(vkCreateFence(dev, &fence_info, nullptr, &m.fences[size_t(k)]), "vkCreateFence");
    VkSemaphoreCreateInfo semaphore_info{};
    semaphore_info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    render::vk_check(vkCreateSemaphore(dev, &semaphore_info, nullptr, &m.acquired[size_t(k)]), "vkCreateSemaphore");
  }
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8}};
  VkDescriptorPoolCreateInfo descriptor_info{};
  descriptor_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  descriptor_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  descriptor_info.maxSets = 8;
  descriptor_info.poolSizeCount = 1;
  descriptor_info.pPoolSizes = sizes;
  render::vk_check(vkCreateDescriptorPool(dev, &descriptor_info, nullptr, &m.pool), "vkCreateDescriptorPool");

  IMGUI_CHECKVERSION();
  m.context = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // nothing written beside the show
  ImGui::StyleColorsDark();
  if (m.format == VK_FORMAT_B8G8R8A8_SRGB || m.format == VK_FORMAT_R8G8B8A8_SRGB) {
    // ImGui's colours are sRGB codes; an sRGB image encodes what it is given, so give it linear.
    for (ImVec4& c : ImGui::GetStyle().Colors) c = ImVec4(linear_of_srgb(c.x), linear_of_srgb(c.y), linear_of_srgb(c.z), c.w);
  }
  // Ours first: ImGui's callbacks, installed after, call it on.
  glfwSetWindowUserPointer(m.window, &m);
  glfwSetKeyCallback(m.window, [](GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_PRESS) static_cast<Impl*>(glfwGetWindowUserPointer(window))->keys_pressed.push_back(key);
  });
  m.imgui_glfw = ImGui_ImplGlfw_InitForVulkan(m.window, true);
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = device.instance();
  init.PhysicalDevice = device.physical_device();
  init.Device = dev;
  init.QueueFamily = device.queue_family();
  init.Queue = device.queue();
  init.DescriptorPool = m.pool;
  init.MinImageCount = 2;
  init.ImageCount = uint32_t(m.images.size());
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui_vk;
  m.imgui_vulkan = ImGui_ImplVulkan_Init(&init, m.pass);
  if (!m.imgui_glfw || !m.imgui_vulkan) throw std::runtime_error("console: ImGui's GLFW or Vulkan backend would not start");
  device.submit_and_wait([](VkCommandBuffer cb) { ImGui_ImplVulkan_CreateFontsTexture(cb); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Console::~Console() = default;

uint32_t Console::program_width_px() const { return uint32_t(Layout{float(impl_->extent.width), float(impl_->extent.height)}.program_w()) & ~1u; }
uint32_t Console::program_height_px() const { return uint32_t(Layout{float(impl_->extent.width), float(impl_->extent.height)}.program_h()) & ~1u; }
uint32_t Console::preview_width_px() const { return 240; }
uint32_t Console::preview_height_px() const { return 135; }
bool Console::closed() const { return impl_->window == nullptr || glfwWindowShouldClose(impl_->window); }
uint64_t Console::frames_shown() const { return impl_->shown; }
const std::string& Console::last_error() const { return impl_->error; }

namespace {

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

std::vector<ConsoleAction> Console::frame(const render::OffscreenTarget& program, std::span<const ConsolePreview> previews,
                                          int selected, const ConsoleStatus& status) {
  std::vector<ConsoleAction> actions;
  Impl& m = *impl_;
  if (closed()) return actions;
  glfwPollEvents();
  try {
    VkDevice dev = m.device.device();
    const VkFence fence = m.fences[size_t(m.slot)];
    if (vkWaitForFences(dev, 1, &fence, VK_TRUE, kWaitNs) != VK_SUCCESS) return actions;  // the last frame is not done yet
    if (m.needs_new_swapchain) {
      vkDeviceWaitIdle(dev);
      m.destroy_swapchain();
      m.make_swapchain();
    }
    uint32_t index = 0;
    const VkResult got = vkAcquireNextImageKHR(dev, m.swapchain, kWaitNs, m.acquired[size_t(m.slot)], VK_NULL_HANDLE, &index);
    if (got == VK_ERROR_OUT_OF_DATE_KHR) {
      m.needs_new_swapchain = true;
      return actions;
    }
    if (got == VK_TIMEOUT || got == VK_NOT_READY) return actions;
    if (got != VK_SUCCESS && got != VK_SUBOPTIMAL_KHR) {
      m.fail(std::string("console: vkAcquireNextImageKHR: ") + render::result_name(got));
      return actions;
    }
    vkResetFences(dev, 1, &fence);

    const Layout layout{float(m.extent.width), float(m.extent.height)};
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_panels(layout, previews, selected, status, m.keys_pressed, actions);
    m.keys_pressed.clear();
    ImGui::Render();

    VkCommandBuffer cb = m.commands[size_t(m.slot)];
    vkResetCommandBuffer(cb, 0);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cb, &begin);
    VkImage image = m.images[index];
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
    blit(cb, program, image, kGap, kGap, layout.program_w(), layout.program_h());
    const int count = int(previews.size());
    for (int i = 0; i < count; ++i)
      if (previews[size_t(i)].target)
        blit(cb, *previews[size_t(i)].target, image, kGap + float(i) * (layout.preview_w(count) + kGap), layout.previews_y(),
             layout.preview_w(count), layout.preview_h(count));
    image_barrier(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderPassBeginInfo pass_begin{};
    pass_begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    pass_begin.renderPass = m.pass;
    pass_begin.framebuffer = m.framebuffers[index];
    pass_begin.renderArea.extent = m.extent;
    vkCmdBeginRenderPass(cb, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cb);
    vkCmdEndRenderPass(cb);
    vkEndCommandBuffer(cb);

    VkSemaphoreSubmitInfo wait{};

    wait.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    wait.semaphore = m.acquired[size_t(m.slot)];
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSemaphoreSubmitInfo signal{};
    signal.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO;
    signal.semaphore = m.rendered[index];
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
    if (const VkResult r = m.device.submit(submit, fence); r != VK_SUCCESS) {
      m.fail(std::string("console: vkQueueSubmit2: ") + render::result_name(r));
      return actions;
    }
    VkPresentInfoKHR present{};
    present.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &m.rendered[index];
    present.swapchainCount = 1;
    present.pSwapchains = &m.swapchain;
    present.pImageIndices = &index;
    VkResult presented;
    {
      const std::lock_guard lock(m.device.queue_mutex());
      presented = vkQueuePresentKHR(m.device.queue(), &present);
    }
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) m.needs_new_swapchain = true;
    else if (presented != VK_SUCCESS) m.fail(std::string("console: vkQueuePresentKHR: ") + render::result_name(presented));
    else ++m.shown;
    m.slot = (m.slot + 1) % kFramesInFlight;
  } catch (const std::exception& e) {
    m.fail(std::string("console: ") + e.what());
  }
  return actions;
}

}  // namespace mesen::ui
