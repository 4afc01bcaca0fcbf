// The OpenXR functions this runtime implements, one group per source file; negotiate.cpp hands
// them to the loader through xrGetInstanceProcAddr.
#pragma once

#include "runtime.hpp"

namespace mesen::simxr {

// instance.cpp
XRAPI_ATTR XrResult XRAPI_CALL enumerate_instance_extension_properties(const char* layer_name, uint32_t capacity,
                                                                       uint32_t* count, XrExtensionProperties* props);
XRAPI_ATTR XrResult XRAPI_CALL create_instance(const XrInstanceCreateInfo* info, XrInstance* instance);
XRAPI_ATTR XrResult XRAPI_CALL destroy_instance(XrInstance instance);
XRAPI_ATTR XrResult XRAPI_CALL get_instance_properties(XrInstance instance, XrInstanceProperties* props);
XRAPI_ATTR XrResult XRAPI_CALL get_system(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* system);
XRAPI_ATTR XrResult XRAPI_CALL get_system_properties(XrInstance instance, XrSystemId system,
                                                     XrSystemProperties* props);
XRAPI_ATTR XrResult XRAPI_CALL enumerate_view_configurations(XrInstance instance, XrSystemId system,
                                                             uint32_t capacity, uint32_t* count,
                                                             XrViewConfigurationType* types);
XRAPI_ATTR XrResult XRAPI_CALL get_view_configuration_properties(XrInstance instance, XrSystemId system,
                                                                 XrViewConfigurationType type,
                                                                 XrViewConfigurationProperties* props);
XRAPI_ATTR XrResult XRAPI_CALL enumerate_view_configuration_views(XrInstance instance, XrSystemId system,
                                                                  XrViewConfigurationType type, uint32_t capacity,
                                                                  uint32_t* count, XrViewConfigurationView* views);
XRAPI_ATTR XrResult XRAPI_CALL enumerate_environment_blend_modes(XrInstance instance, XrSystemId system,
                                                                 XrViewConfigurationType type, uint32_t capacity,
                                                                 uint32_t* count, XrEnvironmentBlendMode* modes);

// paths_and_strings.cpp
XRAPI_ATTR XrResult XRAPI_CALL string_to_path(XrInstance instance, const char* text, XrPath* path);
XRAPI_ATTR XrResult XRAPI_CALL path_to_string(XrInstance instance, XrPath path, uint32_t capacity,
                                              uint32_t* count, char* buffer);
XRAPI_ATTR XrResult XRAPI_CALL result_to_string(XrInstance instance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]);
XRAPI_ATTR XrResult XRAPI_CALL structure_type_to_string(XrInstance instance, XrStructureType value,
                                                        char buffer[XR_MAX_STRUCTURE_NAME_SIZE]);
XRAPI_ATTR XrResult XRAPI_CALL convert_timespec_time_to_time(XrInstance instance, const struct timespec* timespec_time,
                                                             XrTime* time);
XRAPI_ATTR XrResult XRAPI_CALL convert_time_to_timespec_time(XrInstance instance, XrTime time,
                                                             struct timespec* timespec_time);

// events.cpp
XRAPI_ATTR XrResult XRAPI_CALL poll_event(XrInstance instance, XrEventDataBuffer* event);

// session.cpp
XRAPI_ATTR XrResult XRAPI_CALL create_session(XrInstance instance, const XrSessionCreateInfo* info, XrSession* session);
XRAPI_ATTR XrResult XRAPI_CALL destroy_session(XrSession session);
XRAPI_ATTR XrResult XRAPI_CALL begin_session(XrSession session, const XrSessionBeginInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL end_session(XrSession session);
XRAPI_ATTR XrResult XRAPI_CALL request_exit_session(XrSession session);

// frame_loop.cpp
XRAPI_ATTR XrResult XRAPI_CALL wait_frame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state);
XRAPI_ATTR XrResult XRAPI_CALL begin_frame(XrSession session, const XrFrameBeginInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL end_frame(XrSession session, const XrFrameEndInfo* info);

// spaces.cpp
XRAPI_ATTR XrResult XRAPI_CALL enumerate_reference_spaces(XrSession session, uint32_t capacity, uint32_t* count,
                                                          XrReferenceSpaceType* spaces);
XRAPI_ATTR XrResult XRAPI_CALL create_reference_space(XrSession session, const XrReferenceSpaceCreateInfo* info,
                                                      XrSpace* space);
XRAPI_ATTR XrResult XRAPI_CALL get_reference_space_bounds_rect(XrSession session, XrReferenceSpaceType type,
                                                               XrExtent2Df* bounds);
XRAPI_ATTR XrResult XRAPI_CALL destroy_space(XrSpace space);
XRAPI_ATTR XrResult XRAPI_CALL locate_space(XrSpace space, XrSpace base, XrTime time, XrSpaceLocation* location);
XRAPI_ATTR XrResult XRAPI_CALL locate_views(XrSession session, const XrViewLocateInfo* info, XrViewState* state,
                                            uint32_t capacity, uint32_t* count, XrView* views);

// vulkan_enable.cpp (XR_KHR_vulkan_enable2 and XR_KHR_vulkan_enable)
XRAPI_ATTR XrResult XRAPI_CALL get_vulkan_graphics_requirements(XrInstance instance, XrSystemId system,
                                                                XrGraphicsRequirementsVulkanKHR* requirements);
XRAPI_ATTR XrResult XRAPI_CALL create_vulkan_instance(XrInstance instance, const XrVulkanInstanceCreateInfoKHR* info,
                                                      VkInstance* vulkan_instance, VkResult* vulkan_result);
XRAPI_ATTR XrResult XRAPI_CALL get_vulkan_graphics_device2(XrInstance instance,
                                                           const XrVulkanGraphicsDeviceGetInfoKHR* info,
                                                           VkPhysicalDevice* physical_device);
XRAPI_ATTR XrResult XRAPI_CALL get_vulkan_graphics_device(XrInstance instance, XrSystemId system,
                                                          VkInstance vk_instance, VkPhysicalDevice* physical_device);
XRAPI_ATTR XrResult XRAPI_CALL create_vulkan_device(XrInstance instance, const XrVulkanDeviceCreateInfoKHR* info,
                                                    VkDevice* vulkan_device, VkResult* vulkan_result);
XRAPI_ATTR XrResult XRAPI_CALL get_vulkan_instance_extensions(XrInstance instance, XrSystemId system,
                                                              uint32_t capacity, uint32_t* count, char* buffer);
XRAPI_ATTR XrResult XRAPI_CALL get_vulkan_device_extensions(XrInstance instance, XrSystemId system,
                                                            uint32_t capacity, uint32_t* count, char* buffer);
// The session's Vulkan device from the create info's graphics binding; none (headless) is fine
// only with XR_MND_headless (lock held).
XrResult open_graphics_binding(XrInstance_T& instance, const XrSessionCreateInfo& info,
                               std::unique_ptr<VulkanDevice>& device);

// swapchain.cpp
XRAPI_ATTR XrResult XRAPI_CALL enumerate_swapchain_formats(XrSession session, uint32_t capacity, uint32_t* count,
                                                           int64_t* formats);
XRAPI_ATTR XrResult XRAPI_CALL create_swapchain(XrSession session, const XrSwapchainCreateInfo* info,
                                                XrSwapchain* swapchain);
XRAPI_ATTR XrResult XRAPI_CALL destroy_swapchain(XrSwapchain swapchain);
XRAPI_ATTR XrResult XRAPI_CALL enumerate_swapchain_images(XrSwapchain swapchain, uint32_t capacity, uint32_t* count,
                                                          XrSwapchainImageBaseHeader* images);
XRAPI_ATTR XrResult XRAPI_CALL acquire_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info,
                                                       uint32_t* index);
XRAPI_ATTR XrResult XRAPI_CALL wait_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL release_swapchain_image(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info);

// actions.cpp, bindings.cpp (input: action sets, actions, suggested bindings, attaching)
XRAPI_ATTR XrResult XRAPI_CALL create_action_set(XrInstance instance, const XrActionSetCreateInfo* info,
                                                 XrActionSet* action_set);
XRAPI_ATTR XrResult XRAPI_CALL destroy_action_set(XrActionSet action_set);
XRAPI_ATTR XrResult XRAPI_CALL create_action(XrActionSet action_set, const XrActionCreateInfo* info, XrAction* action);
XRAPI_ATTR XrResult XRAPI_CALL destroy_action(XrAction action);
XRAPI_ATTR XrResult XRAPI_CALL suggest_interaction_profile_bindings(XrInstance instance,
                                                                    const XrInteractionProfileSuggestedBinding* info);
XRAPI_ATTR XrResult XRAPI_CALL attach_session_action_sets(XrSession session, const XrSessionActionSetsAttachInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL get_current_interaction_profile(XrSession session, XrPath top_level_user_path,
                                                               XrInteractionProfileState* state);
// action_state.cpp
XRAPI_ATTR XrResult XRAPI_CALL sync_actions(XrSession session, const XrActionsSyncInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL get_action_state_boolean(XrSession session, const XrActionStateGetInfo* info,
                                                        XrActionStateBoolean* state);
XRAPI_ATTR XrResult XRAPI_CALL get_action_state_float(XrSession session, const XrActionStateGetInfo* info,
                                                      XrActionStateFloat* state);
XRAPI_ATTR XrResult XRAPI_CALL get_action_state_vector2f(XrSession session, const XrActionStateGetInfo* info,
                                                         XrActionStateVector2f* state);
XRAPI_ATTR XrResult XRAPI_CALL get_action_state_pose(XrSession session, const XrActionStateGetInfo* info,
                                                     XrActionStatePose* state);
// haptics.cpp; get_last_haptic_feedback is xrGetLastHapticFeedbackMESEN, for tests
XRAPI_ATTR XrResult XRAPI_CALL apply_haptic_feedback(XrSession session, const XrHapticActionInfo* info,
                                                     const XrHapticBaseHeader* feedback);
XRAPI_ATTR XrResult XRAPI_CALL stop_haptic_feedback(XrSession session, const XrHapticActionInfo* info);
XRAPI_ATTR XrResult XRAPI_CALL get_last_haptic_feedback(XrSession session, XrHapticVibration* vibration,
                                                        XrBool32* stopped, int64_t* count);
// input_sources.cpp
XRAPI_ATTR XrResult XRAPI_CALL enumerate_bound_sources_for_action(XrSession session,
                                                                  const XrBoundSourcesForActionEnumerateInfo* info,
                                                                  uint32_t capacity, uint32_t* count, XrPath* sources);
XRAPI_ATTR XrResult XRAPI_CALL get_input_source_localized_name(XrSession session,
                                                               const XrInputSourceLocalizedNameGetInfo* info,
                                                               uint32_t capacity, uint32_t* count, char* buffer);
// action_spaces.cpp; locate_space hands pairs with an action space to locate_with_action_spaces
XRAPI_ATTR XrResult XRAPI_CALL create_action_space(XrSession session, const XrActionSpaceCreateInfo* info,
                                                   XrSpace* space);
XrResult locate_with_action_spaces(const XrSpace_T& space, const XrSpace_T& base, XrTime time,
                                   XrSpaceLocation* location);
// spaces.cpp: LOCAL as the head at t would set it (gravity aligned: its position and yaw only).
XrPosef local_at_head(const Scenario& scenario, double t_s);
// The scenario's recentre at the first frame displayed from its t on: LOCAL moves to the head
// there, with XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING (lock held).
void recenter_if_due(XrSession_T& session, XrTime display_time);
// spaces.cpp: a reference space in stage at time (lock held): its pose, and with its velocities
// (the head's motion for VIEW; LOCAL and STAGE are at rest in stage).
XrPosef stage_from_reference_space(const XrSpace_T& space, XrTime time);
DevicePose reference_space_in_stage(const XrSpace_T& space, XrTime time);
// space located in base from both in stage: pose, flags, and any XrSpaceVelocity in the chain
// (relative velocities in base's axes, spec §7.4).
void locate_relative(const DevicePose& stage_from_space, const DevicePose& stage_from_base, XrSpaceLocation& location);
// vive_trackers.cpp (XR_HTCX_vive_tracker_interaction)
XRAPI_ATTR XrResult XRAPI_CALL enumerate_vive_tracker_paths(XrInstance instance, uint32_t capacity, uint32_t* count,
                                                            XrViveTrackerPathsHTCX* paths);
// visibility_mask.cpp (XR_KHR_visibility_mask)
XRAPI_ATTR XrResult XRAPI_CALL get_visibility_mask(XrSession session, XrViewConfigurationType view_configuration,
                                                   uint32_t view_index, XrVisibilityMaskTypeKHR type,
                                                   XrVisibilityMaskKHR* mask);
// The scenario's mask change, at the first frame displayed from its t on (lock held).
void change_visibility_mask_if_due(XrSession_T& session, double t_s);
// conformance_automation.cpp (XR_EXT_conformance_automation)
XRAPI_ATTR XrResult XRAPI_CALL set_input_device_active(XrSession session, XrPath interaction_profile,
                                                       XrPath top_level_path, XrBool32 is_active);
XRAPI_ATTR XrResult XRAPI_CALL set_input_device_state_bool(XrSession session, XrPath top_level_path,
                                                           XrPath input_source_path, XrBool32 state);
XRAPI_ATTR XrResult XRAPI_CALL set_input_device_state_float(XrSession session, XrPath top_level_path,
                                                            XrPath input_source_path, float state);
XRAPI_ATTR XrResult XRAPI_CALL set_input_device_state_vector2f(XrSession session, XrPath top_level_path,
                                                               XrPath input_source_path, XrVector2f state);
XRAPI_ATTR XrResult XRAPI_CALL set_input_device_location(XrSession session, XrPath top_level_path,
                                                         XrPath input_source_path, XrSpace space, XrPosef pose);
// Input hooks (lock held): trackers at xrCreateInstance, the eye gaze system property, and
// tracker connections at every xrEndFrame.
void init_input(XrInstance_T& instance);
void fill_input_system_properties(const XrInstance_T& instance, XrSystemProperties& props);
void update_input_devices(XrSession_T& session);

// Session teardown shared by xrDestroySession and xrDestroyInstance (lock held).
void destroy_session_locked(XrSession_T* session);
// Sends the session down to STOPPING and marks it for EXITING after xrEndSession (lock held).
void request_stop(XrSession_T& session);
// The scenario's session loss: LOSS_PENDING now, XR_ERROR_SESSION_LOST from then on (lock held).
void lose_session(XrSession_T& session);

}  // namespace mesen::simxr
