// Instance, system and view configuration: what the simulated headset is (a stereo HMD at the
// scenario's rate and image size, 90 Hz and 1512×1680 per eye by default, opaque display) as the
// core 1.0 queries report it.
#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "api.hpp"

namespace mesen::simxr {
namespace {

const XrExtensionProperties supported_extensions[] = {
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_vulkan_enable2_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_VULKAN_ENABLE_EXTENSION_NAME, XR_KHR_vulkan_enable_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_MND_HEADLESS_EXTENSION_NAME, XR_MND_headless_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME,
     XR_KHR_convert_timespec_time_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME,
     XR_HTCX_vive_tracker_interaction_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_EXT_EYE_GAZE_INTERACTION_EXTENSION_NAME,
     XR_EXT_eye_gaze_interaction_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME,
     XR_KHR_composition_layer_depth_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_KHR_VISIBILITY_MASK_EXTENSION_NAME, XR_KHR_visibility_mask_SPEC_VERSION},
    {XR_TYPE_EXTENSION_PROPERTIES, nullptr, XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME,
     XR_EXT_conformance_automation_SPEC_VERSION},
};

bool is_supported_extension(std::string_view name) {
  return std::any_of(std::begin(supported_extensions), std::end(supported_extensions),
                     [&](const XrExtensionProperties& e) { return name == e.extensionName; });
}

bool is_known_view_configuration(XrViewConfigurationType t) {
  return t == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO || t == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO ||
         t == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_QUAD_VARJO ||
         t == XR_VIEW_CONFIGURATION_TYPE_SECONDARY_MONO_FIRST_PERSON_OBSERVER_MSFT;
}

// Common checks of the per-system queries: instance, system id, then view configuration type.
XrResult check_system(XrInstance instance, XrSystemId system) {
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (system != hmd_system_id) return XR_ERROR_SYSTEM_INVALID;
  return XR_SUCCESS;
}

XrResult check_view_configuration(XrViewConfigurationType type) {
  if (type == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_SUCCESS;
  return is_known_view_configuration(type) ? XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED
                                           : XR_ERROR_VALIDATION_FAILURE;
}

}  // namespace

XrResult enumerate_instance_extension_properties(const char* layer_name, uint32_t capacity, uint32_t* count,
                                                 XrExtensionProperties* props) {
  if (layer_name != nullptr && layer_name[0] != '\0') return XR_ERROR_API_LAYER_NOT_PRESENT;
  if (count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const uint32_t n = static_cast<uint32_t>(std::size(supported_extensions));
  *count = n;
  if (capacity == 0) return XR_SUCCESS;
  if (props == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < n) return XR_ERROR_SIZE_INSUFFICIENT;
  for (uint32_t i = 0; i < n; ++i) {
    if (props[i].type != XR_TYPE_EXTENSION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
    copy_name(props[i].extensionName, supported_extensions[i].extensionName);
    props[i].extensionVersion = supported_extensions[i].extensionVersion;
  }
  return XR_SUCCESS;
}

XrResult create_instance(const XrInstanceCreateInfo* info, XrInstance* instance) {
  if (info == nullptr || instance == nullptr || info->type != XR_TYPE_INSTANCE_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  const XrVersion requested = info->applicationInfo.apiVersion;
  if (XR_VERSION_MAJOR(requested) != 1 || XR_VERSION_MINOR(requested) != 0) return XR_ERROR_API_VERSION_UNSUPPORTED;
  if (info->applicationInfo.applicationName[0] == '\0') return XR_ERROR_NAME_INVALID;
  // enabledApiLayerNames is the loader's business: it has already inserted the layers and passes
  // the create info on unchanged, so a runtime ignores the list (spec §2.7, loader design).
  auto created = std::make_unique<XrInstance_T>();
  std::string scenario_error;
  auto scenario = Scenario::from_environment(scenario_error);
  if (!scenario) {
    std::fprintf(stderr, "mesen simxr: %s\n", scenario_error.c_str());
    return XR_ERROR_RUNTIME_FAILURE;
  }
  created->scenario = std::move(*scenario);
  for (uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
    const char* name = info->enabledExtensionNames[i];
    if (name == nullptr || !is_supported_extension(name)) return XR_ERROR_EXTENSION_NOT_PRESENT;
    created->enabled_extensions.emplace_back(name);
    if (std::string_view(name) == XR_MND_HEADLESS_EXTENSION_NAME) created->headless = true;
    if (std::string_view(name) == XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME) created->convert_timespec = true;
    if (std::string_view(name) == XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME ||
        std::string_view(name) == XR_KHR_VULKAN_ENABLE_EXTENSION_NAME)
      created->vulkan_enabled = true;
  }
  init_input(*created);  // trackers connected from the start send their events first
  std::lock_guard lock(registry().mutex);
  *instance = created.get();
  registry().instances.insert(created.release());
  return XR_SUCCESS;
}

XrResult destroy_instance(XrInstance instance) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (instance->session != nullptr) destroy_session_locked(instance->session);  // children go with it
  registry().instances.erase(instance);
  delete instance;  // owned by the registry since xrCreateInstance
  return XR_SUCCESS;
}

XrResult get_instance_properties(XrInstance instance, XrInstanceProperties* props) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (props == nullptr || props->type != XR_TYPE_INSTANCE_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  props->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  copy_name(props->runtimeName, "mesen simxr (simulated headset)");
  return XR_SUCCESS;
}

XrResult get_system(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* system) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || system == nullptr || info->type != XR_TYPE_SYSTEM_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
  // Any form factor but the HMD, known or not, is one this runtime does not offer (as the
  // conformance suite expects of out-of-range values too).
  if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
  instance->system_fetched = true;
  *system = hmd_system_id;
  return XR_SUCCESS;
}

XrResult get_system_properties(XrInstance instance, XrSystemId system, XrSystemProperties* props) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  if (props == nullptr || props->type != XR_TYPE_SYSTEM_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  props->systemId = hmd_system_id;
  props->vendorId = 0;
  copy_name(props->systemName, "mesen simulated headset");
  props->graphicsProperties.maxSwapchainImageWidth = max_image_side_px;
  props->graphicsProperties.maxSwapchainImageHeight = max_image_side_px;
  props->graphicsProperties.maxLayerCount = XR_MIN_COMPOSITION_LAYERS_SUPPORTED;
  props->trackingProperties.orientationTracking = XR_TRUE;
  props->trackingProperties.positionTracking = XR_TRUE;
  fill_input_system_properties(*instance, *props);
  return XR_SUCCESS;
}

XrResult enumerate_view_configurations(XrInstance instance, XrSystemId system, uint32_t capacity, uint32_t* count,
                                       XrViewConfigurationType* types) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  return fill_array(capacity, count, types, std::vector{XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO});
}

XrResult get_view_configuration_properties(XrInstance instance, XrSystemId system, XrViewConfigurationType type,
                                           XrViewConfigurationProperties* props) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  if (props == nullptr || props->type != XR_TYPE_VIEW_CONFIGURATION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
  if (const XrResult r = check_view_configuration(type); r != XR_SUCCESS) return r;
  props->viewConfigurationType = type;
  props->fovMutable = XR_TRUE;
  return XR_SUCCESS;
}

XrResult enumerate_view_configuration_views(XrInstance instance, XrSystemId system, XrViewConfigurationType type,
                                            uint32_t capacity, uint32_t* count, XrViewConfigurationView* views) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  if (const XrResult r = check_view_configuration(type); r != XR_SUCCESS) return r;
  if (count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  constexpr uint32_t eye_count = 2;
  *count = eye_count;
  if (capacity == 0) return XR_SUCCESS;
  if (views == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < eye_count) return XR_ERROR_SIZE_INSUFFICIENT;
  for (uint32_t eye = 0; eye < eye_count; ++eye) {
    if (views[eye].type != XR_TYPE_VIEW_CONFIGURATION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    views[eye].recommendedImageRectWidth = instance->scenario.eye_width_px;
    views[eye].recommendedImageRectHeight = instance->scenario.eye_height_px;
    views[eye].maxImageRectWidth = max_image_side_px;
    views[eye].maxImageRectHeight = max_image_side_px;
    views[eye].recommendedSwapchainSampleCount = 1;
    views[eye].maxSwapchainSampleCount = 1;
  }
  return XR_SUCCESS;
}

XrResult enumerate_environment_blend_modes(XrInstance instance, XrSystemId system, XrViewConfigurationType type,
                                           uint32_t capacity, uint32_t* count, XrEnvironmentBlendMode* modes) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_system(instance, system); r != XR_SUCCESS) return r;
  if (const XrResult r = check_view_configuration(type); r != XR_SUCCESS) return r;
  return fill_array(capacity, count, modes, std::vector{XR_ENVIRONMENT_BLEND_MODE_OPAQUE});
}

}  // namespace mesen::simxr
