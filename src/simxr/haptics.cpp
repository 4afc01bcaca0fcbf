// Haptic output (spec §11.7 "Output Actions and Haptics"): vibrations are checked and accepted;
// the simulated hands feel nothing, so the runtime keeps the last one for tests to read through
// xrGetLastHapticFeedbackMESEN (a runtime-private function, not an extension).
#include "api.hpp"
#include "input.hpp"

namespace mesen::simxr {
namespace {

XrResult check_haptic(XrSession session, const XrHapticActionInfo* info) {
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_HAPTIC_ACTION_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!valid(info->action)) return XR_ERROR_HANDLE_INVALID;
  return check_action_query(*session, *info->action, XR_ACTION_TYPE_VIBRATION_OUTPUT, info->subactionPath);
}

// Whether a device would feel it: some source of the action active at the last xrSyncActions.
bool reaches_a_device(const XrSession_T& session, const XrHapticActionInfo& info) {
  for (const auto& source : session.input->bound)
    if (source.action == info.action && source.active && serves(*session.instance, source, info.subactionPath))
      return true;
  return false;
}

}  // namespace

XrResult apply_haptic_feedback(XrSession session, const XrHapticActionInfo* info, const XrHapticBaseHeader* feedback) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_haptic(session, info); r != XR_SUCCESS) return r;
  if (feedback == nullptr || feedback->type != XR_TYPE_HAPTIC_VIBRATION) return XR_ERROR_VALIDATION_FAILURE;
  const auto& vibration = *reinterpret_cast<const XrHapticVibration*>(feedback);
  if (vibration.amplitude < 0.0f || vibration.amplitude > 1.0f || vibration.frequency < 0.0f)
    return XR_ERROR_VALIDATION_FAILURE;
  if (session->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;  // ignored (spec §11.7)
  if (!reaches_a_device(*session, *info)) return XR_SUCCESS;
  HapticRecord& record = session->input->last_haptic;
  record.action = info->action;
  record.subaction_path = info->subactionPath;
  record.vibration = vibration;
  record.vibration.next = nullptr;
  record.stopped = false;
  record.count += 1;
  return XR_SUCCESS;
}

XrResult stop_haptic_feedback(XrSession session, const XrHapticActionInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_haptic(session, info); r != XR_SUCCESS) return r;
  if (session->state != XR_SESSION_STATE_FOCUSED) return XR_SESSION_NOT_FOCUSED;
  HapticRecord& record = session->input->last_haptic;
  if (record.action == info->action && (info->subactionPath == XR_NULL_PATH || info->subactionPath == record.subaction_path))
    record.stopped = true;
  return XR_SUCCESS;
}

XrResult get_last_haptic_feedback(XrSession session, XrHapticVibration* vibration, XrBool32* stopped, int64_t* count) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (vibration == nullptr || stopped == nullptr || count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  const HapticRecord record = session->input ? session->input->last_haptic : HapticRecord{};
  *vibration = record.vibration;
  *stopped = record.stopped ? XR_TRUE : XR_FALSE;
  *count = record.count;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
