// The OpenXR instance and the headset's system: the runtime the loader finds (XR_RUNTIME_JSON, or
// the active runtime), with Vulkan (XR_KHR_vulkan_enable2, else XR_KHR_vulkan_enable) and what
// else the show uses where the runtime offers it: depth layers, Vive trackers, eye gaze.
#pragma once

#include <openxr/openxr.h>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mesen::xr {

// Nothing to run on: no runtime, a runtime without Vulkan, no headset. The message says what is
// missing and what to do; the app exits 2 with it.
class MissingRuntime : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class VulkanExtension { enable2, enable1 };

struct RuntimeOptions {
  std::string app_name = "mesen participant";
  std::vector<std::string> api_layers;  // enabled by name (the core validation layer, say)
  // The Vulkan extension to use; none: enable2 where offered, else enable (a runtime whose
  // enable2 misbehaves can be run with enable).
  std::optional<VulkanExtension> vulkan;
};

struct EyeView {
  uint32_t width_px = 0, height_px = 0;  // recommended
  uint32_t max_width_px = 0, max_height_px = 0;
  uint32_t samples = 1;  // recommended
};

class Runtime {
 public:
  // Throws MissingRuntime as above, XrCallError for any other failing call.
  explicit Runtime(const RuntimeOptions& options);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  XrInstance instance() const { return instance_; }
  XrSystemId system() const { return system_; }
  const std::string& runtime_name() const { return runtime_name_; }
  const std::string& system_name() const { return system_name_; }
  VulkanExtension vulkan() const { return vulkan_; }
  bool has_depth_layers() const { return depth_layers_; }
  bool has_vive_trackers() const { return vive_trackers_; }
  bool has_eye_gaze() const { return eye_gaze_; }
  const std::array<EyeView, 2>& eye_views() const { return eye_views_; }
  XrEnvironmentBlendMode blend_mode() const { return blend_mode_; }

  // xrStringToPath; throws XrCallError naming the path.
  XrPath path(const char* text) const;
  // Looks up an extension's function (xrGetInstanceProcAddr); throws XrCallError naming it.
  PFN_xrVoidFunction function(const char* name) const;

 private:
  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  std::string runtime_name_, system_name_;
  VulkanExtension vulkan_ = VulkanExtension::enable2;
  bool depth_layers_ = false, vive_trackers_ = false, eye_gaze_ = false;
  std::array<EyeView, 2> eye_views_{};
  XrEnvironmentBlendMode blend_mode_ = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
};

}  // namespace mesen::xr
