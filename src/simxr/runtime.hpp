// The runtime's objects behind the OpenXR handles, the one lock every entry point takes, and the
// small helpers every entry point uses (handle checks, the two-call idiom, events).
#pragma once

#include <time.h>  // struct timespec, before openxr_platform.h (XR_USE_TIMESPEC)
#include <vulkan/vulkan.h>  // before openxr_platform.h (XR_USE_GRAPHICS_API_VULKAN)

#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <cstdint>
#include <cstring>
#include <deque>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_set>
#include <vector>

#include "scenario.hpp"
#include "vulkan_device.hpp"

namespace mesen::simxr {

inline constexpr XrSystemId hmd_system_id = 1;
// Display rate and recommended image size are the scenario's (instance->scenario).
inline constexpr uint32_t max_image_side_px = 4096;

// The input system's state (input.hpp), freed with its instance or session.
struct InstanceInput;
struct SessionInput;
struct InputDeleter {
  void operator()(InstanceInput* input) const;
  void operator()(SessionInput* input) const;
};

}  // namespace mesen::simxr

// The handle types of openxr.h are pointers to these incomplete structs; the runtime completes them.
struct XrInstance_T {
  mesen::simxr::Scenario scenario;  // read at xrCreateInstance
  mesen::simxr::VulkanInstanceState vulkan;  // XR_KHR_vulkan_enable(2) calls made so far
  std::vector<std::string> enabled_extensions;
  bool headless = false;
  bool convert_timespec = false;
  bool vulkan_enabled = false;  // XR_KHR_vulkan_enable or XR_KHR_vulkan_enable2
  bool system_fetched = false;  // xrGetSystem succeeded (xrCreateSession needs it)
  bool session_lost = false;    // the scenario's session loss happened (to the first session only)
  std::deque<XrEventDataBuffer> events;
  std::vector<std::string> paths;  // XrPath p names paths[p - 1]
  XrSession_T* session = nullptr;  // one session per instance
  std::unique_ptr<mesen::simxr::InstanceInput, mesen::simxr::InputDeleter> input;  // action sets, trackers
};

struct XrSession_T {
  XrInstance_T* instance = nullptr;
  XrSessionState state = XR_SESSION_STATE_UNKNOWN;
  bool running = false;         // between xrBeginSession and xrEndSession
  bool exit_requested = false;  // STOPPING was sent to end the session for good (then EXITING)
  // Frame loop (frame_clock.hpp): xrWaitFrame predicts clock_origin + display_index · period,
  // display_index + 1 on the virtual clock (no sleeping in tests), the next period boundary of
  // CLOCK_MONOTONIC on the real one; "now" is the last predicted time. The scenario's t is
  // seconds since clock_origin.
  XrTime clock_origin = 0;
  int64_t display_index = 0;
  // Frames in flight (spec §10.4): at most one waited and not yet begun, and one begun and not
  // yet ended; a second xrWaitFrame blocks (on Registry::frame_changed) until the first is begun.
  int64_t frames_waited = 0;
  int64_t frames_begun = 0;
  int64_t frames_ended = 0;
  bool wait_in_progress = false;   // an xrWaitFrame is between its checks and its return
  bool wait_pending = false;       // xrWaitFrame returned, xrBeginFrame not yet called
  bool frame_in_progress = false;  // between xrBeginFrame and xrEndFrame
  bool visibility_mask_changed = false;  // the scenario's visibility_mask_change_at_s has passed
  int64_t exit_after_frames = -1;  // the scenario's stop_after_frames (or MESEN_SIMXR_EXIT_AFTER_FRAMES), or -1
  // The scenario lost this session (XR_SESSION_STATE_LOSS_PENDING sent): its calls return
  // XR_ERROR_SESSION_LOST until it is destroyed (check_session).
  bool lost = false;
  XrPosef stage_from_local{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};  // the head at t = 0, yaw only
  // The scenario's recentre (XrEventDataReferenceSpaceChangePending for LOCAL): LOCAL was
  // previous_stage_from_local before local_changed_at, stage_from_local from then on.
  bool recentered = false;
  XrPosef previous_stage_from_local{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};
  XrTime local_changed_at = 0;
  std::vector<XrSpace_T*> spaces;
  std::unique_ptr<mesen::simxr::SessionInput, mesen::simxr::InputDeleter> input;  // attached actions, bindings
  // The app's Vulkan device (a session with a Vulkan graphics binding), else null (headless).
  std::unique_ptr<mesen::simxr::VulkanDevice> vulkan;
  std::vector<XrSwapchain_T*> swapchains;
  int64_t frames_captured = 0;
};

struct XrSpace_T {
  XrSession_T* session = nullptr;
  XrReferenceSpaceType type = XR_REFERENCE_SPACE_TYPE_VIEW;
  XrPosef ref_from_space{};  // the reference space's frame from this space's frame
  // An action space (action_spaces.cpp) when set: ref_from_space is then action_from_space.
  XrAction_T* action = nullptr;
  XrPath subaction_path = XR_NULL_PATH;
};

namespace mesen::simxr {

// All live objects, so that a stale or made-up handle is XR_ERROR_HANDLE_INVALID, never a crash.
struct Registry {
  std::mutex mutex;
  // Notified whenever a blocked xrWaitFrame may go on: a frame begun, a wait returned, a session
  // ended, lost or destroyed.
  std::condition_variable frame_changed;
  std::unordered_set<XrInstance_T*> instances;
  std::unordered_set<XrSession_T*> sessions;
  std::unordered_set<XrSpace_T*> spaces;
  std::unordered_set<XrActionSet_T*> action_sets;
  std::unordered_set<XrAction_T*> actions;
  std::unordered_set<XrSwapchain_T*> swapchains;
};
Registry& registry();

inline bool valid(XrInstance_T* p) { return p != nullptr && registry().instances.count(p) != 0; }
inline bool valid(XrSession_T* p) { return p != nullptr && registry().sessions.count(p) != 0; }
inline bool valid(XrSpace_T* p) { return p != nullptr && registry().spaces.count(p) != 0; }
inline bool valid(XrActionSet_T* p) { return p != nullptr && registry().action_sets.count(p) != 0; }
inline bool valid(XrAction_T* p) { return p != nullptr && registry().actions.count(p) != 0; }
inline bool valid(XrSwapchain_T* p) { return p != nullptr && registry().swapchains.count(p) != 0; }

// Two-call idiom (spec §2.11): count first, then fill; a short buffer is SIZE_INSUFFICIENT.
template <typename T>
XrResult fill_array(uint32_t capacity, uint32_t* count_out, T* out, const std::vector<T>& items) {
  if (count_out == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  *count_out = static_cast<uint32_t>(items.size());
  if (capacity == 0) return XR_SUCCESS;
  if (out == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < items.size()) return XR_ERROR_SIZE_INSUFFICIENT;
  for (size_t i = 0; i < items.size(); ++i) out[i] = items[i];
  return XR_SUCCESS;
}

// Two-call idiom for strings: the count includes the terminating NUL.
XrResult fill_string(uint32_t capacity, uint32_t* count_out, char* out, const std::string& text);

// Copies text into a fixed char array of the API's structs (capacity_chars with the NUL),
// cut short if need be and always terminated.
inline void copy_text(char* dst, size_t capacity_chars, const std::string& text) {
  const size_t n = text.size() < capacity_chars - 1 ? text.size() : capacity_chars - 1;
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
}
template <size_t N>
void copy_name(char (&dst)[N], const std::string& text) {
  copy_text(dst, N, text);
}

// Events: queued per instance, handed out by xrPollEvent in order. push_event queues one of the
// API's event structs (its type and fields set; next is cleared) as the buffer xrPollEvent fills.
template <typename Event>
void push_event(XrInstance_T& instance, Event event) {
  static_assert(sizeof(Event) <= sizeof(XrEventDataBuffer));
  event.next = nullptr;
  XrEventDataBuffer buffer{};
  std::memcpy(&buffer, &event, sizeof event);
  instance.events.push_back(buffer);
}
void push_session_state(XrSession_T& session, XrSessionState state, XrTime time);
XrTime virtual_now(const XrSession_T& session);

// The common first check of a call on a session: a live handle, and not lost (spec §9.3: after
// XR_SESSION_STATE_LOSS_PENDING the session's functions return XR_ERROR_SESSION_LOST).
inline XrResult check_session(XrSession_T* session) {
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
  return session->lost ? XR_ERROR_SESSION_LOST : XR_SUCCESS;
}

}  // namespace mesen::simxr
