// The session lifecycle (spec §9.3 "Session Lifecycle"): IDLE → READY on creation, running from
// xrBeginSession, STOPPING on request (the app's or the scenario's stop_after_frames), then
// xrEndSession → IDLE → EXITING; LOSS_PENDING when the scenario loses it. Frames drive
// SYNCHRONIZED → VISIBLE → FOCUSED (frame_loop.cpp).
#include <algorithm>
#include <string>

#include "api.hpp"
#include "frame_clock.hpp"
#include "swapchain.hpp"

namespace mesen::simxr {
namespace {

// The session an event is about, or null.
XrSession event_session(const XrEventDataBuffer& e) {
  switch (e.type) {
    case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED:
      return reinterpret_cast<const XrEventDataSessionStateChanged&>(e).session;
    case XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED:
      return reinterpret_cast<const XrEventDataInteractionProfileChanged&>(e).session;
    case XR_TYPE_EVENT_DATA_VISIBILITY_MASK_CHANGED_KHR:
      return reinterpret_cast<const XrEventDataVisibilityMaskChangedKHR&>(e).session;
    case XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING:
      return reinterpret_cast<const XrEventDataReferenceSpaceChangePending&>(e).session;
    default:
      return XR_NULL_HANDLE;
  }
}

}  // namespace

XrTime virtual_now(const XrSession_T& session) {
  return session.clock_origin + session.display_index * session.instance->scenario.display_period_ns();
}

void lose_session(XrSession_T& session) {
  session.lost = true;
  session.instance->session_lost = true;
  push_session_state(session, XR_SESSION_STATE_LOSS_PENDING, virtual_now(session));
  registry().frame_changed.notify_all();  // a blocked xrWaitFrame returns SESSION_LOST
}

void request_stop(XrSession_T& session) {
  const XrTime now = virtual_now(session);
  session.exit_requested = true;
  // Down the ladder one state at a time (spec: FOCUSED → VISIBLE → SYNCHRONIZED → STOPPING).
  if (session.state == XR_SESSION_STATE_FOCUSED) push_session_state(session, XR_SESSION_STATE_VISIBLE, now);
  if (session.state == XR_SESSION_STATE_VISIBLE || session.state == XR_SESSION_STATE_READY)
    push_session_state(session, XR_SESSION_STATE_SYNCHRONIZED, now);
  push_session_state(session, XR_SESSION_STATE_STOPPING, now);
}

XrResult create_session(XrInstance instance, const XrSessionCreateInfo* info, XrSession* session) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (info == nullptr || session == nullptr || info->type != XR_TYPE_SESSION_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
  if (info->systemId != hmd_system_id || !instance->system_fetched) return XR_ERROR_SYSTEM_INVALID;
  if (instance->session != nullptr) return XR_ERROR_LIMIT_REACHED;
  auto created = std::make_unique<XrSession_T>();
  // A Vulkan graphics binding, or none with XR_MND_headless.
  if (const XrResult r = open_graphics_binding(*instance, *info, created->vulkan); r != XR_SUCCESS) return r;
  created->exit_after_frames = instance->scenario.stop_after_frames;  // MESEN_SIMXR_EXIT_AFTER_FRAMES merged in
  created->stage_from_local = local_at_head(instance->scenario, 0.0);  // LOCAL: where the session starts
  created->instance = instance;
  created->clock_origin = monotonic_now();
  XrSession_T* s = created.release();
  registry().sessions.insert(s);
  instance->session = s;
  push_session_state(*s, XR_SESSION_STATE_IDLE, virtual_now(*s));
  push_session_state(*s, XR_SESSION_STATE_READY, virtual_now(*s));
  *session = s;
  return XR_SUCCESS;
}

void destroy_session_locked(XrSession_T* session) {
  while (!session->swapchains.empty()) destroy_swapchain_locked(session->swapchains.back());
  for (XrSpace_T* space : session->spaces) {
    registry().spaces.erase(space);
    delete space;  // owned by the session since xrCreateReferenceSpace
  }
  // Events about a destroyed session would hand the app a dangling handle.
  auto& events = session->instance->events;
  events.erase(std::remove_if(events.begin(), events.end(),
                              [&](const XrEventDataBuffer& e) { return event_session(e) == session; }),
               events.end());
  session->instance->session = nullptr;
  registry().sessions.erase(session);
  delete session;  // owned by the registry since xrCreateSession
  registry().frame_changed.notify_all();  // a blocked xrWaitFrame returns HANDLE_INVALID
}

XrResult destroy_session(XrSession session) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
  destroy_session_locked(session);
  return XR_SUCCESS;
}

XrResult begin_session(XrSession session, const XrSessionBeginInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_SESSION_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (session->running) return XR_ERROR_SESSION_RUNNING;
  if (session->state != XR_SESSION_STATE_READY) return XR_ERROR_SESSION_NOT_READY;
  if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return info->primaryViewConfigurationType == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO
               ? XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED
               : XR_ERROR_VALIDATION_FAILURE;
  session->running = true;
  session->wait_in_progress = false;
  session->wait_pending = false;
  session->frame_in_progress = false;
  return XR_SUCCESS;
}

XrResult end_session(XrSession session) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->state != XR_SESSION_STATE_STOPPING) return XR_ERROR_SESSION_NOT_STOPPING;
  session->running = false;
  session->wait_pending = false;
  session->frame_in_progress = false;
  registry().frame_changed.notify_all();  // a blocked xrWaitFrame returns SESSION_NOT_RUNNING
  const XrTime now = virtual_now(*session);
  push_session_state(*session, XR_SESSION_STATE_IDLE, now);
  if (session->exit_requested) push_session_state(*session, XR_SESSION_STATE_EXITING, now);
  return XR_SUCCESS;
}

XrResult request_exit_session(XrSession session) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (session->state != XR_SESSION_STATE_STOPPING) request_stop(*session);
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
