#include "mesen/xr/runtime.hpp"

#include <algorithm>
#include <cstring>

#include <vulkan/vulkan.h>  // before openxr_platform.h
#include <openxr/openxr_platform.h>

#include "mesen/xr/xr_result.hpp"

namespace mesen::xr {
namespace {

constexpr const char* kWhatToDo =
    "install SteamVR or Monado and make it the active OpenXR runtime, or point XR_RUNTIME_JSON at a runtime's "
    "manifest (XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) gives the simulated headset)";

std::vector<std::string> runtime_extensions() {
  uint32_t count = 0;
  const XrResult r = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
  if (r == XR_ERROR_RUNTIME_UNAVAILABLE || r == XR_ERROR_RUNTIME_FAILURE || r == XR_ERROR_INSTANCE_LOST)
    throw MissingRuntime(std::string("no OpenXR runtime (xrEnumerateInstanceExtensionProperties: ") + result_name(r) +
                         "): " + kWhatToDo);
  check(r, "xrEnumerateInstanceExtensionProperties");
  std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES});
  check(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data()), "xrEnumerateInstanceExtensionProperties");
  std::vector<std::string> names;
  for (const XrExtensionProperties& p : props) names.emplace_back(p.extensionName);
  return names;
}

}  // namespace

Runtime::Runtime(const RuntimeOptions& options) {
  const std::vector<std::string> offered = runtime_extensions();
  const auto has = [&](const char* name) { return std::find(offered.begin(), offered.end(), name) != offered.end(); };
  std::vector<const char*> enabled;
  const bool want2 = options.vulkan != VulkanExtension::enable1, want1 = options.vulkan != VulkanExtension::enable2;
  if (want2 && has(XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME)) {
    vulkan_ = VulkanExtension::enable2;
    enabled.push_back(XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME);
  } else if (want1 && has(XR_KHR_VULKAN_ENABLE_EXTENSION_NAME)) {
    vulkan_ = VulkanExtension::enable1;
    enabled.push_back(XR_KHR_VULKAN_ENABLE_EXTENSION_NAME);
  } else {
    const std::string missing = !options.vulkan ? "neither XR_KHR_vulkan_enable2 nor XR_KHR_vulkan_enable"
                                : want2         ? "no XR_KHR_vulkan_enable2"
                                                : "no XR_KHR_vulkan_enable";
    throw MissingRuntime("the OpenXR runtime offers " + missing + ", and mesen draws with Vulkan: " + std::string(kWhatToDo));
  }
  depth_layers_ = has(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  vive_trackers_ = has(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
  const bool eye_gaze_offered = has(XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME);
  if (depth_layers_) enabled.push_back(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
  if (vive_trackers_) enabled.push_back(XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
  if (eye_gaze_offered) enabled.push_back(XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME);

  std::vector<const char*> layers;
  for (const std::string& l : options.api_layers) layers.push_back(l.c_str());
  XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
  std::strncpy(info.applicationInfo.applicationName, options.app_name.c_str(), XR_MAX_APPLICATION_NAME_SIZE - 1);
  info.applicationInfo.applicationVersion = 1;
  std::strncpy(info.applicationInfo.engineName, "mesen", XR_MAX_ENGINE_NAME_SIZE - 1);
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
  info.enabledExtensionCount = uint32_t(enabled.size());
  info.enabledExtensionNames = enabled.data();
  info.enabledApiLayerCount = uint32_t(layers.size());
  info.enabledApiLayerNames = layers.data();
  const XrResult created = xrCreateInstance(&info, &instance_);
  if (created == XR_ERROR_RUNTIME_UNAVAILABLE)
    throw MissingRuntime(std::string("no OpenXR runtime (xrCreateInstance: XR_ERROR_RUNTIME_UNAVAILABLE): ") + kWhatToDo);
  if (created == XR_ERROR_API_LAYER_NOT_PRESENT)
    throw MissingRuntime("an API layer asked for is not installed (xrCreateInstance: XR_ERROR_API_LAYER_NOT_PRESENT); "
                         "the core validation layer comes with Debian's openxr-layer-corevalidation");
  check(created, "xrCreateInstance");
  try {
    XrInstanceProperties instance_props{XR_TYPE_INSTANCE_PROPERTIES};
    check(xrGetInstanceProperties(instance_, &instance_props), "xrGetInstanceProperties");
    runtime_name_ = instance_props.runtimeName;

    XrSystemGetInfo system_info{XR_TYPE_SYSTEM_GET_INFO};
    system_info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    const XrResult got = xrGetSystem(instance_, &system_info, &system_);
    if (got == XR_ERROR_FORM_FACTOR_UNAVAILABLE)
      throw MissingRuntime("OpenXR runtime '" + runtime_name_ +
                           "' has no headset now (xrGetSystem: XR_ERROR_FORM_FACTOR_UNAVAILABLE): connect it and start the "
                           "runtime (SteamVR: the headset's light green), then run again");
    check(got, "xrGetSystem");

    XrSystemEyeGazeInteractionPropertiesEXT eye_props{XR_TYPE_SYSTEM_EYE_GAZE_INTERACTION_PROPERTIES_EXT};
    XrSystemProperties system_props{XR_TYPE_SYSTEM_PROPERTIES};
    if (eye_gaze_offered) system_props.next = &eye_props;
    check(xrGetSystemProperties(instance_, system_, &system_props), "xrGetSystemProperties");
    system_name_ = system_props.systemName;
    eye_gaze_ = eye_gaze_offered && eye_props.supportsEyeGazeInteraction == XR_TRUE;

    uint32_t count = 0;
    check(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count, nullptr),
          "xrEnumerateViewConfigurationViews");
    if (count != 2)
      throw MissingRuntime("OpenXR runtime '" + runtime_name_ + "' gives " + std::to_string(count) +
                           " views for PRIMARY_STEREO; a headset has 2");
    std::array<XrViewConfigurationView, 2> views{};
    for (auto& v : views) v.type = XR_TYPE_VIEW_CONFIGURATION_VIEW;
    check(xrEnumerateViewConfigurationViews(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, count, &count,
                                            views.data()),
          "xrEnumerateViewConfigurationViews");
    for (size_t i = 0; i < 2; ++i)
      eye_views_[i] = {views[i].recommendedImageRectWidth, views[i].recommendedImageRectHeight, views[i].maxImageRectWidth,
                       views[i].maxImageRectHeight, views[i].recommendedSwapchainSampleCount};

    check(xrEnumerateEnvironmentBlendModes(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &count, nullptr),
          "xrEnumerateEnvironmentBlendModes");
    std::vector<XrEnvironmentBlendMode> modes(count);
    check(xrEnumerateEnvironmentBlendModes(instance_, system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, count, &count,
                                           modes.data()),
          "xrEnumerateEnvironmentBlendModes");
    // A talk show is drawn opaque; the runtime's first mode otherwise.
    if (!modes.empty() && std::find(modes.begin(), modes.end(), XR_ENVIRONMENT_BLEND_MODE_OPAQUE) == modes.end())
      blend_mode_ = modes.front();
  } catch (...) {
    xrDestroyInstance(instance_);
    throw;
  }
}

Runtime::~Runtime() {
  if (instance_ != XR_NULL_HANDLE) xrDestroyInstance(instance_);
}

XrPath Runtime::path(const char* text) const {
  XrPath p = XR_NULL_PATH;
  check(xrStringToPath(instance_, text, &p), std::string("xrStringToPath(\"") + text + "\")");
  return p;
}

PFN_xrVoidFunction Runtime::function(const char* name) const {
  PFN_xrVoidFunction f = nullptr;
  check(xrGetInstanceProcAddr(instance_, name, &f), std::string("xrGetInstanceProcAddr(") + name + ")");
  return f;
}

}  // namespace mesen::xr
