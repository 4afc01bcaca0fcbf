// The frame loop (spec §10.4 "Frame Synchronization", §10.5 "Frame Submission"): xrWaitFrame
// on the scenario's clock (virtual: no sleeping, display times one period apart; real: the next
// CLOCK_MONOTONIC period boundary), a second xrWaitFrame blocked until the first one's frame is
// begun (so an app may wait on one thread and begin and end on another), xrBeginFrame/xrEndFrame
// order checks, and the frame-driven
// state changes (SYNCHRONIZED → VISIBLE → FOCUSED, STOPPING after the scenario's
// stop_after_frames or MESEN_SIMXR_EXIT_AFTER_FRAMES, LOSS_PENDING at its lose_at_s).
#include <chrono>
#include <cstdio>
#include <string>

#include "api.hpp"
#include "frame_capture.hpp"
#include "frame_clock.hpp"
#include "frame_layers.hpp"

namespace mesen::simxr {
namespace {

// Every Nth ended frame with a projection layer goes to a PNG; a failed capture is reported and
// the frame still counts (the app did nothing wrong).
void capture_if_due(XrSession_T& session, const XrFrameEndInfo& info) {
  const CaptureSettings settings = capture_settings(*session.instance);
  if (settings.dir.empty() || session.frames_ended % settings.every_frames != 0) return;
  const XrCompositionLayerProjection* layer = first_projection_layer(info);
  if (layer == nullptr) return;
  std::string error;
  if (capture_projection(session, *layer, session.frames_ended, settings, error))
    session.frames_captured += 1;
  else
    std::fprintf(stderr, "mesen simxr: frame capture %lld: %s\n", static_cast<long long>(session.frames_ended),
                 error.c_str());
}

bool is_known_blend_mode(XrEnvironmentBlendMode m) {
  return m == XR_ENVIRONMENT_BLEND_MODE_OPAQUE || m == XR_ENVIRONMENT_BLEND_MODE_ADDITIVE ||
         m == XR_ENVIRONMENT_BLEND_MODE_ALPHA_BLEND;
}

bool visible(XrSessionState s) { return s == XR_SESSION_STATE_VISIBLE || s == XR_SESSION_STATE_FOCUSED; }

// How long a second xrWaitFrame waits for the first one's xrBeginFrame. A real runtime would block
// for ever; a test runtime that hung would hide the bug it should show (an app that waits twice on
// one thread), so after this it says so and fails.
constexpr std::chrono::seconds wait_frame_block_limit{10};

// Spec §10.4: "A subsequent xrWaitFrame call must block until the previous frame has been begun
// with xrBeginFrame", and until any other thread's xrWaitFrame has returned. The lock is given up
// while blocked; the session is looked up again after every wake-up (it may be gone).
XrResult wait_for_previous_frame_begun(std::unique_lock<std::mutex>& lock, XrSession_T* session) {
  const auto deadline = std::chrono::steady_clock::now() + wait_frame_block_limit;
  bool timed_out = false;
  for (;;) {
    if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
    if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
    if (!session->wait_pending && !session->wait_in_progress) return XR_SUCCESS;
    if (timed_out) {
      std::fprintf(stderr,
                   "mesen simxr: xrWaitFrame blocked %lld s for the previous frame's xrBeginFrame, which never "
                   "came (waiting twice on one thread without xrBeginFrame between deadlocks on any runtime)\n",
                   static_cast<long long>(wait_frame_block_limit.count()));
      return XR_ERROR_RUNTIME_FAILURE;
    }
    timed_out = registry().frame_changed.wait_until(lock, deadline) == std::cv_status::timeout;
  }
}

}  // namespace

XrResult wait_frame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state) {
  std::unique_lock lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info != nullptr && info->type != XR_TYPE_FRAME_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (state == nullptr || state->type != XR_TYPE_FRAME_STATE) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (const XrResult r = wait_for_previous_frame_begun(lock, session); r != XR_SUCCESS) return r;
  const Scenario& scenario = session->instance->scenario;
  const XrDuration period = scenario.display_period_ns();
  const bool real = scenario.clock == Clock::real_time;
  const int64_t index = next_display_index(session->clock_origin, period, session->display_index,
                                           real ? std::optional<XrTime>(monotonic_now()) : std::nullopt);
  const XrTime predicted = session->clock_origin + index * period;
  // The scenario loses the instance's first session at the first frame displayed from lose_at_s on.
  const auto lose_at_s = scenario.session_loss_at_s();
  const double t_s = static_cast<double>(predicted - session->clock_origin) * 1e-9;
  if (lose_at_s && !session->instance->session_lost && t_s >= *lose_at_s) {
    lose_session(*session);
    return XR_ERROR_SESSION_LOST;
  }
  session->display_index = index;
  change_visibility_mask_if_due(*session, t_s);
  recenter_if_due(*session, predicted);
  if (real) {
    // Until the period boundary the frame starts at, without the lock: other threads go on
    // (locating spaces, syncing actions, ending the previous frame). The session may be gone, or
    // ended, when the lock is taken again.
    session->wait_in_progress = true;
    lock.unlock();
    sleep_until_monotonic(predicted - period);
    lock.lock();
    if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
    session->wait_in_progress = false;
    registry().frame_changed.notify_all();
    if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  }
  session->frames_waited += 1;
  session->wait_pending = true;
  if (session->state == XR_SESSION_STATE_READY)
    push_session_state(*session, XR_SESSION_STATE_SYNCHRONIZED, virtual_now(*session));
  state->predictedDisplayTime = predicted;
  state->predictedDisplayPeriod = period;
  state->shouldRender = visible(session->state) ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XrResult begin_frame(XrSession session, const XrFrameBeginInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info != nullptr && info->type != XR_TYPE_FRAME_BEGIN_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!session->wait_pending) return XR_ERROR_CALL_ORDER_INVALID;
  session->wait_pending = false;
  session->frames_begun += 1;
  registry().frame_changed.notify_all();  // the next xrWaitFrame may return now
  // A frame begun but never ended is discarded by the next xrBeginFrame (spec: XR_FRAME_DISCARDED).
  const bool discarded = session->frame_in_progress;
  session->frame_in_progress = true;
  return discarded ? XR_FRAME_DISCARDED : XR_SUCCESS;
}

XrResult end_frame(XrSession session, const XrFrameEndInfo* info) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_FRAME_END_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (!session->running) return XR_ERROR_SESSION_NOT_RUNNING;
  if (!session->frame_in_progress) return XR_ERROR_CALL_ORDER_INVALID;
  if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
  if (!is_known_blend_mode(info->environmentBlendMode)) return XR_ERROR_VALIDATION_FAILURE;
  if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE) return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
  if (info->layerCount > XR_MIN_COMPOSITION_LAYERS_SUPPORTED) return XR_ERROR_LAYER_LIMIT_EXCEEDED;
  if (info->layerCount > 0 && info->layers == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (const XrResult r = check_layers(*session, *info); r != XR_SUCCESS) return r;
  session->frame_in_progress = false;
  session->frames_ended += 1;
  update_input_devices(*session);  // trackers come and go with the scenario's time
  capture_if_due(*session, *info);
  const XrTime now = virtual_now(*session);
  if (session->state == XR_SESSION_STATE_SYNCHRONIZED && !session->exit_requested) {
    push_session_state(*session, XR_SESSION_STATE_VISIBLE, now);
    push_session_state(*session, XR_SESSION_STATE_FOCUSED, now);
  }
  if (session->exit_after_frames > 0 && session->frames_ended >= session->exit_after_frames &&
      !session->exit_requested)
    request_stop(*session);
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
