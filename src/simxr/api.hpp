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

// Session teardown shared by xrDestroySession and xrDestroyInstance (lock held).
void destroy_session_locked(XrSession_T* session);
// Sends the session down to STOPPING and marks it for EXITING after xrEndSession (lock held).
void request_stop(XrSession_T& session);

}  // namespace mesen::simxr
