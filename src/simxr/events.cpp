// The event queue of an instance (spec §2.22 "Event Polling"): session state changes in the order
// they happen, handed out one per xrPollEvent.
#include "api.hpp"

namespace mesen::simxr {

Registry& registry() {
  static Registry instance;
  return instance;
}

void push_session_state(XrSession_T& session, XrSessionState state, XrTime time) {
  session.state = state;
  push_event(*session.instance,
             XrEventDataSessionStateChanged{XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED, nullptr, &session, state, time});
}

XrResult poll_event(XrInstance instance, XrEventDataBuffer* event) {
  std::lock_guard lock(registry().mutex);
  if (!valid(instance)) return XR_ERROR_HANDLE_INVALID;
  if (event == nullptr || event->type != XR_TYPE_EVENT_DATA_BUFFER) return XR_ERROR_VALIDATION_FAILURE;
  if (instance->events.empty()) return XR_EVENT_UNAVAILABLE;
  *event = instance->events.front();
  instance->events.pop_front();
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
