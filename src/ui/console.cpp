#include "mesen/ui/console.hpp"

#include <cmath>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "console_panels.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/vk_check.hpp"
#include "mesen/ui/present_window.hpp"

namespace mesen::ui {
namespace {

float linear_of_srgb(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

void check_imgui_vk(VkResult result) {
  if (result != VK_SUCCESS) throw render::VulkanError("ImGui's Vulkan backend", result);
}

}  // namespace

struct Console::Impl {
  render::Device& device;
  PresentWindow window;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  ImGuiContext* context = nullptr;
  bool imgui_vulkan = false, imgui_glfw = false;
  // Keys pressed since the last frame: ImGui 1.86 keeps only whether a key is down, so a press
  // and release between two frames (the console draws a few times a second on lavapipe) would
  // be lost.
  std::vector<int> keys_pressed;
  std::vector<PresentWindow::Picture> pictures;
  ConsoleFly fly;

  Impl(render::Device& d, const ConsoleOptions& o) : device(d), window(d, o.width_px, o.height_px, o.title) {}
  ~Impl() {
    device.wait_idle();
    if (imgui_vulkan) ImGui_ImplVulkan_Shutdown();
    if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
    if (context) ImGui::DestroyContext(context);
    if (pool) vkDestroyDescriptorPool(device.device(), pool, nullptr);
  }
};

Console::Console(render::Device& device, ConsoleOptions options) : impl_(std::make_unique<Impl>(device, options)) {
  Impl& m = *impl_;
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8}};
  VkDescriptorPoolCreateInfo descriptor_info{};
  descriptor_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  descriptor_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  descriptor_info.maxSets = 8;
  descriptor_info.poolSizeCount = 1;
  descriptor_info.pPoolSizes = sizes;
  render::vk_check(vkCreateDescriptorPool(device.device(), &descriptor_info, nullptr, &m.pool), "vkCreateDescriptorPool");

  IMGUI_CHECKVERSION();
  m.context = ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // nothing written beside the show
  ImGui::StyleColorsDark();
  if (m.window.is_srgb()) {
    // ImGui's colours are sRGB codes; an sRGB image encodes what it is given, so give it linear.
    for (ImVec4& c : ImGui::GetStyle().Colors) c = ImVec4(linear_of_srgb(c.x), linear_of_srgb(c.y), linear_of_srgb(c.z), c.w);
  }
  // Ours first: ImGui's callbacks, installed after, call it on.
  glfwSetWindowUserPointer(m.window.glfw(), &m);
  glfwSetKeyCallback(m.window.glfw(), [](GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_PRESS) static_cast<Impl*>(glfwGetWindowUserPointer(window))->keys_pressed.push_back(key);
  });
  m.imgui_glfw = ImGui_ImplGlfw_InitForVulkan(m.window.glfw(), true);
  ImGui_ImplVulkan_InitInfo init{};
  init.Instance = device.instance();
  init.PhysicalDevice = device.physical_device();
  init.Device = device.device();
  init.QueueFamily = device.queue_family();
  init.Queue = device.queue();
  init.DescriptorPool = m.pool;
  init.MinImageCount = 2;
  init.ImageCount = m.window.image_count();
  init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  init.CheckVkResultFn = check_imgui_vk;
  m.imgui_vulkan = ImGui_ImplVulkan_Init(&init, m.window.render_pass());
  if (!m.imgui_glfw || !m.imgui_vulkan) throw std::runtime_error("console: ImGui's GLFW or Vulkan backend would not start");
  device.submit_and_wait([](VkCommandBuffer cb) { ImGui_ImplVulkan_CreateFontsTexture(cb); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Console::~Console() = default;

uint32_t Console::preview_width_px() const { return 240; }
uint32_t Console::preview_height_px() const { return 135; }
bool Console::closed() const { return impl_->window.closed(); }
const ConsoleFly& Console::fly() const { return impl_->fly; }
uint64_t Console::frames_shown() const { return impl_->window.frames_shown(); }
const std::string& Console::last_error() const { return impl_->window.last_error(); }

std::vector<ConsoleAction> Console::frame(const render::OffscreenTarget& program, std::span<const ConsolePreview> previews,
                                          int selected, const ConsoleStatus& status) {
  std::vector<ConsoleAction> actions;
  Impl& m = *impl_;
  if (closed()) return actions;
  glfwPollEvents();
  const Layout layout{float(m.window.width_px()), float(m.window.height_px())};
  try {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_panels(layout, previews, selected, status, m.keys_pressed, actions);
    m.fly = read_fly();
    m.keys_pressed.clear();
    ImGui::Render();
  } catch (const std::exception&) {
    return actions;  // ImGui's own trouble: this frame is not shown
  }
  m.pictures.clear();
  m.pictures.push_back({&program, kGap, kGap, layout.program_w(), layout.program_h()});
  const int count = int(previews.size());
  for (int i = 0; i < count; ++i)
    m.pictures.push_back({previews[size_t(i)].target, kGap + float(i) * (layout.preview_w(count) + kGap), layout.previews_y(),
                          layout.preview_w(count), layout.preview_h(count)});
  m.window.show(m.pictures, [](VkCommandBuffer cb) { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cb); });
  return actions;
}

}  // namespace mesen::ui
