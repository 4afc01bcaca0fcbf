// Action spaces (spec §7.3 "Action Spaces", §11.6.4 xrCreateActionSpace): a space that follows
// the device pose bound to a pose action, valid only while that action was active at the last
// xrSyncActions. Located in xrLocateSpace against reference spaces or other action spaces.
#include <algorithm>

#include "api.hpp"
#include "input.hpp"
#include "pose_math.hpp"

namespace mesen::simxr {
namespace {

// Where an action space is in stage at time, with its velocities; nullopt while its pose
// action has no active source (unbound, inactive or its device gone).
std::optional<DevicePose> stage_from_action_space(const XrSpace_T& space, XrTime time) {
  const SessionInput* input = space.session->input.get();
  if (input == nullptr) return std::nullopt;
  for (const auto& source : input->bound) {
    if (source.action != space.action || !source.active) continue;
    if (!serves(*space.session->instance, source, space.subaction_path)) continue;
    const double t_s = scenario_time_s(*space.session, time);
    auto pose = read_pose(*input, source.source.top_level, source.source.subpath, t_s);
    if (!pose) return std::nullopt;
    // The offset poseInActionSpace rides on the device: v + ω × r.
    const XrVector3f r = rotate(pose->stage_from_device.orientation, space.ref_from_space.position);
    pose->linear_velocity_mps = add(pose->linear_velocity_mps, cross(pose->angular_velocity_radps, r));
    pose->stage_from_device = compose(pose->stage_from_device, space.ref_from_space);
    return pose;
  }
  return std::nullopt;
}

}  // namespace

std::optional<DevicePose> locate_in_stage(const XrSpace_T& space, XrTime time) {
  if (space.action != nullptr) return stage_from_action_space(space, time);
  return reference_space_in_stage(space, time);
}

XrResult create_action_space(XrSession session, const XrActionSpaceCreateInfo* info, XrSpace* space) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (info == nullptr || space == nullptr || info->type != XR_TYPE_ACTION_SPACE_CREATE_INFO)
    return XR_ERROR_VALIDATION_FAILURE;
  if (!valid(info->action) || info->action->set->instance != session->instance) return XR_ERROR_HANDLE_INVALID;
  if (info->action->type != XR_ACTION_TYPE_POSE_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  if (info->subactionPath != XR_NULL_PATH) {
    if (path_text(*session->instance, info->subactionPath) == nullptr) return XR_ERROR_PATH_INVALID;
    const auto& paths = info->action->subaction_paths;
    if (std::find(paths.begin(), paths.end(), info->subactionPath) == paths.end()) return XR_ERROR_PATH_UNSUPPORTED;
  }
  if (!is_unit(info->poseInActionSpace.orientation)) return XR_ERROR_POSE_INVALID;
  auto created = std::make_unique<XrSpace_T>();
  created->session = session;
  created->action = info->action;
  created->subaction_path = info->subactionPath;
  created->ref_from_space = info->poseInActionSpace;
  XrSpace_T* s = created.release();
  registry().spaces.insert(s);
  session->spaces.push_back(s);  // freed with the session, like reference spaces
  *space = s;
  return XR_SUCCESS;
}

XrResult locate_with_action_spaces(const XrSpace_T& space, const XrSpace_T& base, XrTime time,
                                   XrSpaceLocation* location) {
  const auto stage_from_space = locate_in_stage(space, time);
  const auto stage_from_base = locate_in_stage(base, time);
  if (stage_from_space && stage_from_base) {
    locate_relative(*stage_from_space, *stage_from_base, *location);
    return XR_SUCCESS;
  }
  location->locationFlags = 0;
  location->pose = identity_pose;
  for (auto* next = static_cast<XrBaseOutStructure*>(location->next); next != nullptr; next = next->next)
    if (next->type == XR_TYPE_SPACE_VELOCITY) reinterpret_cast<XrSpaceVelocity*>(next)->velocityFlags = 0;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
