// The OpenXR session on the Vulkan binding, its reference spaces, its lifecycle and its frames.
// Lifecycle (OpenXR §9.3): READY → xrBeginSession; SYNCHRONIZED, VISIBLE, FOCUSED run frames;
// STOPPING → xrEndSession; LOSS_PENDING → destroy, and make a new session after a pause;
// EXITING → leave. Frame calls return their XrResult (a frame never throws); setup throws.
#pragma once

#include <vulkan/vulkan.h>
#include <openxr/openxr.h>

#include <array>
#include <optional>
#include <vector>

#include "mesen/xr/runtime.hpp"
#include "mesen/xr/vulkan_binding.hpp"

namespace mesen::xr {

enum class SessionAction { none, begin, end, recreate, exit };
// What the app does when the session enters state.
SessionAction action_for(XrSessionState state);
const char* state_name(XrSessionState state);

// LOCAL: seated, the origin where the headset was at the start (or the last recentre); STAGE:
// the room's floor, where the show file asks for it.
enum class BaseSpace { local, stage };

// What a drain of the event queue saw (every event the show handles).
struct Events {
  std::vector<XrSessionState> states;  // our session's state changes, in order
  bool instance_loss_pending = false;
  bool interaction_profile_changed = false;
  bool trackers_changed = false;  // XR_HTCX_vive_tracker_interaction: one connected or disconnected
  // A reference space change of the base space: the new origin in the old, from change_time on.
  std::optional<XrPosef> base_space_moved;
  XrTime base_space_change_time = 0;
  int visibility_mask_changes = 0;
};

// The depth submitted with a frame (XR_KHR_composition_layer_depth), or none (a null swapchain).
struct DepthRange {
  XrSwapchain swapchain = XR_NULL_HANDLE;
  float near_m = 0.05f, far_m = 100.0f;
};

struct EyeViews {
  std::array<XrView, 2> views{};
  bool position_valid = false, orientation_valid = false;
};

class Session {
 public:
  Session(const Runtime& runtime, const VulkanBinding& binding, BaseSpace base);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  XrSession handle() const { return session_; }
  XrSpace base_space() const { return base_space_; }
  XrSpace view_space() const { return view_space_; }
  BaseSpace base() const { return base_kind_; }
  XrSessionState state() const { return state_; }
  bool running() const { return running_; }  // begun and not yet ended

  // Polls every event of the instance; session state changes of this session are kept.
  Events drain_events();
  // xrBeginSession (PRIMARY_STEREO) / xrEndSession / xrRequestExitSession; the result.
  XrResult begin();
  XrResult end();
  XrResult request_exit();

  XrResult wait_frame(XrFrameState& state);
  XrResult begin_frame();
  XrResult locate_views(XrTime time, EyeViews& out) const;
  // One projection layer of both eyes from one 2-layer swapchain (sub image i: array index i),
  // or no layer at all when swapchain is null (shouldRender false, a frame not drawn). With a
  // depth swapchain, each view's XrCompositionLayerDepthInfoKHR (depth 0 at near_m … 1 at far_m).
  XrResult end_frame(XrTime time, XrEnvironmentBlendMode blend, const EyeViews* views, XrSwapchain swapchain,
                     XrExtent2Di eye_size, const DepthRange& depth = {});

 private:
  const Runtime& runtime_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace base_space_ = XR_NULL_HANDLE, view_space_ = XR_NULL_HANDLE;
  BaseSpace base_kind_;
  XrSessionState state_ = XR_SESSION_STATE_UNKNOWN;
  bool running_ = false;
};

}  // namespace mesen::xr
