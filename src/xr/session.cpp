#include "mesen/xr/session.hpp"

#include "mesen/xr/xr_result.hpp"

namespace mesen::xr {
namespace {

XrSpace reference_space(XrSession session, XrReferenceSpaceType type, const char* what) {
  XrReferenceSpaceCreateInfo info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  info.referenceSpaceType = type;
  info.poseInReferenceSpace.orientation.w = 1.0f;
  XrSpace space = XR_NULL_HANDLE;
  check(xrCreateReferenceSpace(session, &info, &space), what);
  return space;
}

}  // namespace

SessionAction action_for(XrSessionState state) {
  switch (state) {
    case XR_SESSION_STATE_READY: return SessionAction::begin;
    case XR_SESSION_STATE_STOPPING: return SessionAction::end;
    case XR_SESSION_STATE_LOSS_PENDING: return SessionAction::recreate;
    case XR_SESSION_STATE_EXITING: return SessionAction::exit;
    default: return SessionAction::none;
  }
}

const char* state_name(XrSessionState state) {
  switch (state) {
    case XR_SESSION_STATE_IDLE: return "IDLE";
    case XR_SESSION_STATE_READY: return "READY";
    case XR_SESSION_STATE_SYNCHRONIZED: return "SYNCHRONIZED";
    case XR_SESSION_STATE_VISIBLE: return "VISIBLE";
    case XR_SESSION_STATE_FOCUSED: return "FOCUSED";
    case XR_SESSION_STATE_STOPPING: return "STOPPING";
    case XR_SESSION_STATE_LOSS_PENDING: return "LOSS_PENDING";
    case XR_SESSION_STATE_EXITING: return "EXITING";
    default: return "UNKNOWN";
  }
}

Session::Session(const Runtime& runtime, const VulkanBinding& binding, BaseSpace base) : runtime_(runtime), base_kind_(base) {
  XrSessionCreateInfo info{XR_TYPE_SESSION_CREATE_INFO};
  info.next = &binding.binding();
  info.systemId = runtime.system();
  check(xrCreateSession(runtime.instance(), &info, &session_), "xrCreateSession");
  try {
    view_space_ = reference_space(session_, XR_REFERENCE_SPACE_TYPE_VIEW, "xrCreateReferenceSpace(VIEW)");
    base_space_ = base == BaseSpace::stage ? reference_space(session_, XR_REFERENCE_SPACE_TYPE_STAGE, "xrCreateReferenceSpace(STAGE)")
                                           : reference_space(session_, XR_REFERENCE_SPACE_TYPE_LOCAL, "xrCreateReferenceSpace(LOCAL)");
  } catch (...) {
    xrDestroySession(session_);
    throw;
  }
}

Session::~Session() {
  if (base_space_ != XR_NULL_HANDLE) xrDestroySpace(base_space_);
  if (view_space_ != XR_NULL_HANDLE) xrDestroySpace(view_space_);
  if (session_ != XR_NULL_HANDLE) xrDestroySession(session_);
}

Events Session::drain_events() {
  Events seen;
  for (;;) {
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    const XrResult r = xrPollEvent(runtime_.instance(), &event);
    if (r != XR_SUCCESS) break;  // XR_EVENT_UNAVAILABLE, or a failure: nothing more to read now
    switch (event.type) {
      case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
        const auto& e = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
        if (e.session == session_) {
          state_ = e.state;
          seen.states.push_back(e.state);
        }
        break;
      }
      case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING: seen.instance_loss_pending = true; break;
      case XR_TYPE_EVENT_DATA_INTERACTION_PROFILE_CHANGED: seen.interaction_profile_changed = true; break;
      case XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX: seen.trackers_changed = true; break;
      case XR_TYPE_EVENT_DATA_VISIBILITY_MASK_CHANGED_KHR: ++seen.visibility_mask_changes; break;
      case XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING: {
        const auto& e = reinterpret_cast<const XrEventDataReferenceSpaceChangePending&>(event);
        const XrReferenceSpaceType ours = base_kind_ == BaseSpace::stage ? XR_REFERENCE_SPACE_TYPE_STAGE : XR_REFERENCE_SPACE_TYPE_LOCAL;
        if (e.session == session_ && e.referenceSpaceType == ours) {
          seen.base_space_moved = e.poseValid ? e.poseInPreviousSpace : XrPosef{{0, 0, 0, 1}, {0, 0, 0}};
          seen.base_space_change_time = e.changeTime;
        }
        break;
      }
      default: break;  // events the show does not use (events lost, perf settings, …)
    }
  }
  return seen;
}

XrResult Session::begin() {
  XrSessionBeginInfo info{XR_TYPE_SESSION_BEGIN_INFO};
  info.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  const XrResult r = xrBeginSession(session_, &info);
  if (XR_SUCCEEDED(r)) running_ = true;
  return r;
}

XrResult Session::end() {
  const XrResult r = xrEndSession(session_);
  running_ = false;
  return r;
}

XrResult Session::request_exit() { return xrRequestExitSession(session_); }

XrResult Session::wait_frame(XrFrameState& state) {
  XrFrameWaitInfo info{XR_TYPE_FRAME_WAIT_INFO};
  state = {XR_TYPE_FRAME_STATE};
  return xrWaitFrame(session_, &info, &state);
}

XrResult Session::begin_frame() {
  XrFrameBeginInfo info{XR_TYPE_FRAME_BEGIN_INFO};
  return xrBeginFrame(session_, &info);
}

XrResult Session::locate_views(XrTime time, EyeViews& out) const {
  XrViewLocateInfo info{XR_TYPE_VIEW_LOCATE_INFO};
  info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  info.displayTime = time;
  info.space = base_space_;
  XrViewState state{XR_TYPE_VIEW_STATE};
  for (XrView& v : out.views) v = {XR_TYPE_VIEW};
  uint32_t count = 0;
  const XrResult r = xrLocateViews(session_, &info, &state, 2, &count, out.views.data());
  out.position_valid = XR_SUCCEEDED(r) && (state.viewStateFlags & XR_VIEW_STATE_POSITION_VALID_BIT) != 0;
  out.orientation_valid = XR_SUCCEEDED(r) && (state.viewStateFlags & XR_VIEW_STATE_ORIENTATION_VALID_BIT) != 0;
  return r;
}

XrResult Session::end_frame(XrTime time, XrEnvironmentBlendMode blend, const EyeViews* views, XrSwapchain swapchain,
                            XrExtent2Di eye_size, const DepthRange& depth) {
  std::array<XrCompositionLayerProjectionView, 2> projection_views{};
  std::array<XrCompositionLayerDepthInfoKHR, 2> depth_infos{};
  XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  const XrCompositionLayerBaseHeader* layers[1] = {reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
  XrFrameEndInfo info{XR_TYPE_FRAME_END_INFO};
  info.displayTime = time;
  info.environmentBlendMode = blend;
  if (views != nullptr && swapchain != XR_NULL_HANDLE) {
    for (uint32_t i = 0; i < 2; ++i) {
      XrCompositionLayerProjectionView& v = projection_views[i];
      v = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
      v.pose = views->views[i].pose;
      v.fov = views->views[i].fov;
      v.subImage.swapchain = swapchain;
      v.subImage.imageRect = {{0, 0}, eye_size};
      v.subImage.imageArrayIndex = i;
      if (depth.swapchain != XR_NULL_HANDLE) {
        XrCompositionLayerDepthInfoKHR& d = depth_infos[i];
        d = {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR};
        d.subImage = v.subImage;
        d.subImage.swapchain = depth.swapchain;
        d.minDepth = 0.0f;
        d.maxDepth = 1.0f;
        d.nearZ = depth.near_m;
        d.farZ = depth.far_m;
        v.next = &d;
      }
    }
    layer.space = base_space_;
    layer.viewCount = 2;
    layer.views = projection_views.data();
    info.layerCount = 1;
    info.layers = layers;
  }
  return xrEndFrame(session_, &info);
}

}  // namespace mesen::xr
