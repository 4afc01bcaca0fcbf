// Reference spaces VIEW, LOCAL and STAGE (spec §7 "Spaces"), located against each other
// (xrLocateSpace) and the two eyes (xrLocateViews) at the time asked: the head moves as the
// scenario's hmd does, LOCAL is where the head was at the session's start (gravity aligned),
// STAGE is the scenario's own frame.
#include <algorithm>
#include <cmath>

#include "api.hpp"
#include "eye_fov.hpp"
#include "input.hpp"
#include "pose_math.hpp"

namespace mesen::simxr {
namespace {

constexpr float ipd_m = 0.063f;
constexpr float stage_width_m = 3.0f;
constexpr float stage_depth_m = 3.0f;

bool is_supported_type(XrReferenceSpaceType t) {
  return t == XR_REFERENCE_SPACE_TYPE_VIEW || t == XR_REFERENCE_SPACE_TYPE_LOCAL || t == XR_REFERENCE_SPACE_TYPE_STAGE;
}

// The scenario's t: seconds since the session's clock origin.
DevicePose head_in_stage(const XrSession_T& session, XrTime time) {
  return session.instance->scenario.pose("hmd", static_cast<double>(time - session.clock_origin) * 1e-9);
}

}  // namespace

XrPosef local_at_head(const Scenario& scenario, double t_s) {
  const XrPosef head = scenario.pose("hmd", t_s).stage_from_device;
  const XrVector3f forward = rotate(head.orientation, {0.0f, 0.0f, -1.0f});
  const float yaw_rad = std::atan2(-forward.x, -forward.z);
  return {{0.0f, std::sin(0.5f * yaw_rad), 0.0f, std::cos(0.5f * yaw_rad)}, head.position};
}

void recenter_if_due(XrSession_T& session, XrTime display_time) {
  const auto& at_s = session.instance->scenario.recenter_at_s;
  const double t_s = static_cast<double>(display_time - session.clock_origin) * 1e-9;
  if (!at_s || session.recentered || t_s < *at_s) return;
  session.recentered = true;
  session.previous_stage_from_local = session.stage_from_local;
  session.stage_from_local = local_at_head(session.instance->scenario, t_s);
  session.local_changed_at = display_time;
  push_event(*session.instance,
             XrEventDataReferenceSpaceChangePending{
                 XR_TYPE_EVENT_DATA_REFERENCE_SPACE_CHANGE_PENDING, nullptr, &session, XR_REFERENCE_SPACE_TYPE_LOCAL,
                 display_time, XR_TRUE,
                 compose(invert(session.previous_stage_from_local), session.stage_from_local)});
}

DevicePose reference_space_in_stage(const XrSpace_T& space, XrTime time) {
  DevicePose stage_from_reference;  // STAGE: the identity, at rest
  if (space.type == XR_REFERENCE_SPACE_TYPE_VIEW) stage_from_reference = head_in_stage(*space.session, time);
  if (space.type == XR_REFERENCE_SPACE_TYPE_LOCAL) {
    // A recentre takes effect at its changeTime: times before it see the previous LOCAL.
    const XrSession_T& session = *space.session;
    stage_from_reference.stage_from_device =
        session.recentered && time < session.local_changed_at ? session.previous_stage_from_local
                                                              : session.stage_from_local;
  }
  // The space's offset is fixed in the reference frame: it turns with it, so a point there moves
  // at v + ω × (its offset in stage axes).
  DevicePose out = stage_from_reference;
  out.stage_from_device = compose(stage_from_reference.stage_from_device, space.ref_from_space);
  const XrVector3f arm = rotate(stage_from_reference.stage_from_device.orientation, space.ref_from_space.position);
  out.linear_velocity_mps = add(stage_from_reference.linear_velocity_mps, cross(stage_from_reference.angular_velocity_radps, arm));
  return out;
}

XrPosef stage_from_reference_space(const XrSpace_T& space, XrTime time) {
  return reference_space_in_stage(space, time).stage_from_device;
}

void locate_relative(const DevicePose& stage_from_space, const DevicePose& stage_from_base, XrSpaceLocation& location) {
  const XrPosef base_from_stage = invert(stage_from_base.stage_from_device);
  location.pose = compose(base_from_stage, stage_from_space.stage_from_device);
  location.locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                           XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  for (auto* next = static_cast<XrBaseOutStructure*>(location.next); next != nullptr; next = next->next) {
    if (next->type != XR_TYPE_SPACE_VELOCITY) continue;
    // Relative to the base's frame, in the base's axes (spec §7.4 XrSpaceVelocity):
    // v = R_baseᵀ (v_space − v_base − ω_base × (p_space − p_base)), ω = R_baseᵀ (ω_space − ω_base).
    auto* velocity = reinterpret_cast<XrSpaceVelocity*>(next);
    const XrVector3f offset = sub(stage_from_space.stage_from_device.position, stage_from_base.stage_from_device.position);
    const XrVector3f v_stage = sub(sub(stage_from_space.linear_velocity_mps, stage_from_base.linear_velocity_mps),
                                   cross(stage_from_base.angular_velocity_radps, offset));
    const XrVector3f w_stage = sub(stage_from_space.angular_velocity_radps, stage_from_base.angular_velocity_radps);
    velocity->linearVelocity = rotate(base_from_stage.orientation, v_stage);
    velocity->angularVelocity = rotate(base_from_stage.orientation, w_stage);
    velocity->velocityFlags = XR_SPACE_VELOCITY_LINEAR_VALID_BIT | XR_SPACE_VELOCITY_ANGULAR_VALID_BIT;
  }
}

XrResult enumerate_reference_spaces(XrSession session, uint32_t capacity, uint32_t* count,
                                    XrReferenceSpaceType* spaces) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  return fill_array(capacity, count, spaces,
                    std::vector{XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                XR_REFERENCE_SPACE_TYPE_STAGE});
}

XrResult create_reference_space(XrSession session, const XrReferenceSpaceCreateInfo* info, XrSpace* space) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || space == nullptr || info->type != XR_TYPE_REFERENCE_SPACE_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (!is_supported_type(info->referenceSpaceType)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  if (!is_unit(info->poseInReferenceSpace.orientation)) return XR_ERROR_POSE_INVALID;
  auto created = std::make_unique<XrSpace_T>();
  created->session = session;
  created->type = info->referenceSpaceType;
  created->ref_from_space = info->poseInReferenceSpace;
  XrSpace_T* s = created.release();
  registry().spaces.insert(s);
  session->spaces.push_back(s);
  *space = s;
  return XR_SUCCESS;
}

XrResult get_reference_space_bounds_rect(XrSession session, XrReferenceSpaceType type, XrExtent2Df* bounds) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (bounds == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (!is_supported_type(type)) return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
    *bounds = {0.0f, 0.0f};
    return XR_SPACE_BOUNDS_UNAVAILABLE;
  }
  *bounds = {stage_width_m, stage_depth_m};
  return XR_SUCCESS;
}

XrResult destroy_space(XrSpace space) {
  std::lock_guard lock(registry().mutex);
  if (!valid(space)) return XR_ERROR_HANDLE_INVALID;
  auto& owned = space->session->spaces;
  owned.erase(std::find(owned.begin(), owned.end(), space));
  registry().spaces.erase(space);
  delete space;  // owned by the session since xrCreateReferenceSpace
  return XR_SUCCESS;
}

XrResult locate_space(XrSpace space, XrSpace base, XrTime time, XrSpaceLocation* location) {
  std::lock_guard lock(registry().mutex);
  if (!valid(space) || !valid(base)) return XR_ERROR_HANDLE_INVALID;
  if (location == nullptr || location->type != XR_TYPE_SPACE_LOCATION) return XR_ERROR_VALIDATION_FAILURE;
  if (time <= 0) return XR_ERROR_TIME_INVALID;
  if (space->session->lost || base->session->lost) return XR_ERROR_SESSION_LOST;
  if (space->action != nullptr || base->action != nullptr) return locate_with_action_spaces(*space, *base, time, location);
  locate_relative(reference_space_in_stage(*space, time), reference_space_in_stage(*base, time), *location);
  return XR_SUCCESS;
}

XrResult locate_views(XrSession session, const XrViewLocateInfo* info, XrViewState* state, uint32_t capacity,
                      uint32_t* count, XrView* views) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || info->type != XR_TYPE_VIEW_LOCATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
  if (state == nullptr || state->type != XR_TYPE_VIEW_STATE || count == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (!valid(info->space) || info->space->session != session) return XR_ERROR_HANDLE_INVALID;
  if (info->viewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  if (info->displayTime <= 0) return XR_ERROR_TIME_INVALID;
  constexpr uint32_t eye_count = 2;
  *count = eye_count;
  if (capacity == 0) return XR_SUCCESS;
  if (views == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (capacity < eye_count) return XR_ERROR_SIZE_INSUFFICIENT;
  // The base may be an action space, which is not located while its controller is off.
  const std::optional<DevicePose> base_in_stage = locate_in_stage(*info->space, info->displayTime);
  if (!base_in_stage) {
    state->viewStateFlags = 0;
    return XR_SUCCESS;
  }
  const XrPosef base_from_head = compose(invert(base_in_stage->stage_from_device),
                                         head_in_stage(*session, info->displayTime).stage_from_device);
  const XrFovf fov = eye_fov(session->instance->scenario);
  for (uint32_t eye = 0; eye < eye_count; ++eye) {
    if (views[eye].type != XR_TYPE_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    const float x_m = (eye == 0 ? -0.5f : 0.5f) * ipd_m;  // eye 0 is the left eye
    const XrPosef head_from_eye{{0.0f, 0.0f, 0.0f, 1.0f}, {x_m, 0.0f, 0.0f}};
    views[eye].pose = compose(base_from_head, head_from_eye);
    views[eye].fov = fov;
  }
  state->viewStateFlags = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                          XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
