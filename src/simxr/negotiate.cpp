// The runtime's only exported symbol, xrNegotiateLoaderRuntimeInterface (loader spec, "Runtime
// Interface Negotiation"), and the xrGetInstanceProcAddr it hands the loader.
#include <cstring>

#include "api.hpp"
#include "loader_negotiation.hpp"

namespace mesen::simxr {
namespace {

struct NamedFunction {
  const char* name;
  PFN_xrVoidFunction function;
  const char* extension;  // nullptr for core; else callable only with the extension enabled
};

template <typename F>
PFN_xrVoidFunction as_void(F f) {
  return reinterpret_cast<PFN_xrVoidFunction>(f);
}

const NamedFunction functions[] = {
    {"xrEnumerateInstanceExtensionProperties", as_void(enumerate_instance_extension_properties), nullptr},
    {"xrCreateInstance", as_void(create_instance), nullptr},
    {"xrDestroyInstance", as_void(destroy_instance), nullptr},
    {"xrGetInstanceProperties", as_void(get_instance_properties), nullptr},
    {"xrGetSystem", as_void(get_system), nullptr},
    {"xrGetSystemProperties", as_void(get_system_properties), nullptr},
    {"xrEnumerateViewConfigurations", as_void(enumerate_view_configurations), nullptr},
    {"xrGetViewConfigurationProperties", as_void(get_view_configuration_properties), nullptr},
    {"xrEnumerateViewConfigurationViews", as_void(enumerate_view_configuration_views), nullptr},
    {"xrEnumerateEnvironmentBlendModes", as_void(enumerate_environment_blend_modes), nullptr},
    {"xrStringToPath", as_void(string_to_path), nullptr},
    {"xrPathToString", as_void(path_to_string), nullptr},
    {"xrResultToString", as_void(result_to_string), nullptr},
    {"xrStructureTypeToString", as_void(structure_type_to_string), nullptr},
    {"xrPollEvent", as_void(poll_event), nullptr},
    {"xrCreateSession", as_void(create_session), nullptr},
    {"xrDestroySession", as_void(destroy_session), nullptr},
    {"xrBeginSession", as_void(begin_session), nullptr},
    {"xrEndSession", as_void(end_session), nullptr},
    {"xrRequestExitSession", as_void(request_exit_session), nullptr},
    {"xrWaitFrame", as_void(wait_frame), nullptr},
    {"xrBeginFrame", as_void(begin_frame), nullptr},
    {"xrEndFrame", as_void(end_frame), nullptr},
    {"xrEnumerateReferenceSpaces", as_void(enumerate_reference_spaces), nullptr},
    {"xrCreateReferenceSpace", as_void(create_reference_space), nullptr},
    {"xrGetReferenceSpaceBoundsRect", as_void(get_reference_space_bounds_rect), nullptr},
    {"xrDestroySpace", as_void(destroy_space), nullptr},
    {"xrLocateSpace", as_void(locate_space), nullptr},
    {"xrLocateViews", as_void(locate_views), nullptr},
    {"xrEnumerateSwapchainFormats", as_void(enumerate_swapchain_formats), nullptr},
    {"xrCreateSwapchain", as_void(create_swapchain), nullptr},
    {"xrDestroySwapchain", as_void(destroy_swapchain), nullptr},
    {"xrEnumerateSwapchainImages", as_void(enumerate_swapchain_images), nullptr},
    {"xrAcquireSwapchainImage", as_void(acquire_swapchain_image), nullptr},
    {"xrWaitSwapchainImage", as_void(wait_swapchain_image), nullptr},
    {"xrReleaseSwapchainImage", as_void(release_swapchain_image), nullptr},
    {"xrGetVulkanGraphicsRequirements2KHR", as_void(get_vulkan_graphics_requirements), XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
    {"xrCreateVulkanInstanceKHR", as_void(create_vulkan_instance), XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
    {"xrGetVulkanGraphicsDevice2KHR", as_void(get_vulkan_graphics_device2), XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
    {"xrCreateVulkanDeviceKHR", as_void(create_vulkan_device), XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME},
    {"xrGetVulkanGraphicsRequirementsKHR", as_void(get_vulkan_graphics_requirements), XR_KHR_VULKAN_ENABLE_EXTENSION_NAME},
    {"xrGetVulkanGraphicsDeviceKHR", as_void(get_vulkan_graphics_device), XR_KHR_VULKAN_ENABLE_EXTENSION_NAME},
    {"xrGetVulkanInstanceExtensionsKHR", as_void(get_vulkan_instance_extensions), XR_KHR_VULKAN_ENABLE_EXTENSION_NAME},
    {"xrGetVulkanDeviceExtensionsKHR", as_void(get_vulkan_device_extensions), XR_KHR_VULKAN_ENABLE_EXTENSION_NAME},
    {"xrCreateActionSet", as_void(create_action_set), nullptr},
    {"xrDestroyActionSet", as_void(destroy_action_set), nullptr},
    {"xrCreateAction", as_void(create_action), nullptr},
    {"xrDestroyAction", as_void(destroy_action), nullptr},
    {"xrSuggestInteractionProfileBindings", as_void(suggest_interaction_profile_bindings), nullptr},
    {"xrAttachSessionActionSets", as_void(attach_session_action_sets), nullptr},
    {"xrGetCurrentInteractionProfile", as_void(get_current_interaction_profile), nullptr},
    {"xrSyncActions", as_void(sync_actions), nullptr},
    {"xrGetActionStateBoolean", as_void(get_action_state_boolean), nullptr},
    {"xrGetActionStateFloat", as_void(get_action_state_float), nullptr},
    {"xrGetActionStateVector2f", as_void(get_action_state_vector2f), nullptr},
    {"xrGetActionStatePose", as_void(get_action_state_pose), nullptr},
    {"xrCreateActionSpace", as_void(create_action_space), nullptr},
    {"xrApplyHapticFeedback", as_void(apply_haptic_feedback), nullptr},
    {"xrStopHapticFeedback", as_void(stop_haptic_feedback), nullptr},
    {"xrEnumerateBoundSourcesForAction", as_void(enumerate_bound_sources_for_action), nullptr},
    {"xrGetInputSourceLocalizedName", as_void(get_input_source_localized_name), nullptr},
    // Runtime-private, for tests: the last haptic vibration that reached a simulated device.
    {"xrGetLastHapticFeedbackMESEN", as_void(get_last_haptic_feedback), nullptr},
    {"xrEnumerateViveTrackerPathsHTCX", as_void(enumerate_vive_tracker_paths), XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME},
    {"xrSetInputDeviceActiveEXT", as_void(set_input_device_active), XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME},
    {"xrSetInputDeviceStateBoolEXT", as_void(set_input_device_state_bool), XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME},
    {"xrSetInputDeviceStateFloatEXT", as_void(set_input_device_state_float), XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME},
    {"xrSetInputDeviceStateVector2fEXT", as_void(set_input_device_state_vector2f), XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME},
    {"xrSetInputDeviceLocationEXT", as_void(set_input_device_location), XR_EXT_CONFORMANCE_AUTOMATION_EXTENSION_NAME},
    {"xrGetVisibilityMaskKHR", as_void(get_visibility_mask), XR_KHR_VISIBILITY_MASK_EXTENSION_NAME},
    {"xrConvertTimespecTimeToTimeKHR", as_void(convert_timespec_time_to_time), XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME},
    {"xrConvertTimeToTimespecTimeKHR", as_void(convert_time_to_timespec_time), XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME},
};

bool extension_enabled(const XrInstance_T& instance, const char* name) {
  for (const auto& e : instance.enabled_extensions)
    if (e == name) return true;
  return false;
}

// Spec "xrGetInstanceProcAddr": with a null instance only the three pre-instance functions.
XRAPI_ATTR XrResult XRAPI_CALL get_instance_proc_addr(XrInstance instance, const char* name,
                                                     PFN_xrVoidFunction* function) {
  if (name == nullptr || function == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  *function = nullptr;
  if (std::strcmp(name, "xrGetInstanceProcAddr") == 0) {
    *function = as_void(get_instance_proc_addr);
    return XR_SUCCESS;
  }
  std::lock_guard lock(registry().mutex);
  if (instance == XR_NULL_HANDLE) {
    const bool pre_instance = std::strcmp(name, "xrEnumerateInstanceExtensionProperties") == 0 ||
                              std::strcmp(name, "xrCreateInstance") == 0;
    if (std::strcmp(name, "xrEnumerateApiLayerProperties") == 0) return XR_ERROR_FUNCTION_UNSUPPORTED;
    if (!pre_instance) return XR_ERROR_HANDLE_INVALID;
  } else if (!valid(instance)) {
    return XR_ERROR_HANDLE_INVALID;
  }
  for (const auto& f : functions) {
    if (std::strcmp(f.name, name) != 0) continue;
    if (f.extension != nullptr && (instance == XR_NULL_HANDLE || !extension_enabled(*instance, f.extension)))
      return XR_ERROR_FUNCTION_UNSUPPORTED;
    *function = f.function;
    return XR_SUCCESS;
  }
  return XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace
}  // namespace mesen::simxr

extern "C" __attribute__((visibility("default"))) XrResult XRAPI_CALL
xrNegotiateLoaderRuntimeInterface(const mesen::simxr::NegotiateLoaderInfo* loader_info,
                                  mesen::simxr::NegotiateRuntimeRequest* runtime_request) {
  using namespace mesen::simxr;
  if (loader_info == nullptr || runtime_request == nullptr) return XR_ERROR_INITIALIZATION_FAILED;
  if (loader_info->structType != LoaderInterfaceStruct::loader_info ||
      loader_info->structVersion != loader_info_struct_version ||
      loader_info->structSize != sizeof(NegotiateLoaderInfo))
    return XR_ERROR_INITIALIZATION_FAILED;
  if (runtime_request->structType != LoaderInterfaceStruct::runtime_request ||
      runtime_request->structVersion != runtime_info_struct_version ||
      runtime_request->structSize != sizeof(NegotiateRuntimeRequest))
    return XR_ERROR_INITIALIZATION_FAILED;
  // This runtime speaks interface version 1 and API 1.0.
  if (loader_info->minInterfaceVersion > current_loader_runtime_version ||
      loader_info->maxInterfaceVersion < current_loader_runtime_version)
    return XR_ERROR_INITIALIZATION_FAILED;
  const XrVersion api_1_0 = XR_MAKE_VERSION(1, 0, 0);
  const auto major_minor = [](XrVersion v) { return v & ~XrVersion{0xffffffffULL}; };
  if (major_minor(loader_info->minApiVersion) > api_1_0 || major_minor(loader_info->maxApiVersion) < api_1_0)
    return XR_ERROR_INITIALIZATION_FAILED;
  runtime_request->runtimeInterfaceVersion = current_loader_runtime_version;
  runtime_request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  runtime_request->getInstanceProcAddr = get_instance_proc_addr;
  return XR_SUCCESS;
}
