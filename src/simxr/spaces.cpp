// Reference spaces VIEW, LOCAL and STAGE for a still headset (spec §7 "Spaces"), located
// against each other (xrLocateSpace) and the two eyes (xrLocateViews). The head stands still
// 1.6 m above the stage origin; LOCAL starts at the head, gravity aligned.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "api.hpp"
#include "pose_math.hpp"

namespace mesen::simxr {
namespace {

constexpr float head_height_m = 1.6f;
constexpr float ipd_m = 0.063f;
constexpr float stage_width_m = 3.0f;
constexpr float stage_depth_m = 3.0f;
// Per eye: ±45° vertically, and horizontally the angle whose tangent keeps square pixels at
// 1512×1680 (tan = 1512/1680 · tan 45°).
const float fov_half_vertical_rad = std::numbers::pi_v<float> / 4.0f;
const float fov_half_horizontal_rad =
    std::atan(static_cast<float>(recommended_width_px) / static_cast<float>(recommended_height_px));

bool is_supported_type(XrReferenceSpaceType t) {
  return t == XR_REFERENCE_SPACE_TYPE_VIEW || t == XR_REFERENCE_SPACE_TYPE_LOCAL || t == XR_REFERENCE_SPACE_TYPE_STAGE;
}

XrPosef stage_from_head() { return {{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, head_height_m, 0.0f}}; }

XrPosef stage_from_reference(XrReferenceSpaceType t) {
  switch (t) {
    case XR_REFERENCE_SPACE_TYPE_VIEW:
      return stage_from_head();
    case XR_REFERENCE_SPACE_TYPE_LOCAL:
      return {{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, head_height_m, 0.0f}};
    default:
      return identity_pose;
  }
}

XrPosef stage_from_space(const XrSpace_T& space) { return compose(stage_from_reference(space.type), space.ref_from_space); }

}  // namespace

XrPosef stage_from_reference_space(const XrSpace_T& space, XrTime) { return stage_from_space(space); }

XrResult enumerate_reference_spaces(XrSession session, uint32_t capacity, uint32_t* count,
                                    XrReferenceSpaceType* spaces) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
  return fill_array(capacity, count, spaces,
                    std::vector{XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                XR_REFERENCE_SPACE_TYPE_STAGE});
}

XrResult create_reference_space(XrSession session, const XrReferenceSpaceCreateInfo* info, XrSpace* space) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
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
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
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
  if (space->action != nullptr || base->action != nullptr) return locate_with_action_spaces(*space, *base, time, location);
  location->pose = compose(invert(stage_from_space(*base)), stage_from_space(*space));
  location->locationFlags = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
                            XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
  // A still headset: every space is at rest relative to every other.
  for (auto* next = static_cast<XrBaseOutStructure*>(location->next); next != nullptr; next = next->next) {
    if (next->type != XR_TYPE_SPACE_VELOCITY) continue;
    auto* velocity = reinterpret_cast<XrSpaceVelocity*>(next);
    velocity->linearVelocity = {0.0f, 0.0f, 0.0f};
    velocity->angularVelocity = {0.0f, 0.0f, 0.0f};
    velocity->velocityFlags = XR_SPACE_VELOCITY_LINEAR_VALID_BIT | XR_SPACE_VELOCITY_ANGULAR_VALID_BIT;
  }
  return XR_SUCCESS;
}

XrResult locate_views(XrSession session, const XrViewLocateInfo* info, XrViewState* state, uint32_t capacity,
                      uint32_t* count, XrView* views) {
  std::lock_guard lock(registry().mutex);
  if (!valid(session)) return XR_ERROR_HANDLE_INVALID;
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
  const XrPosef base_from_head = compose(invert(stage_from_space(*info->space)), stage_from_head());
  for (uint32_t eye = 0; eye < eye_count; ++eye) {
    if (views[eye].type != XR_TYPE_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    const float x_m = (eye == 0 ? -0.5f : 0.5f) * ipd_m;  // eye 0 is the left eye
    const XrPosef head_from_eye{{0.0f, 0.0f, 0.0f, 1.0f}, {x_m, 0.0f, 0.0f}};
    views[eye].pose = compose(base_from_head, head_from_eye);
    views[eye].fov = {-fov_half_horizontal_rad, fov_half_horizontal_rad, fov_half_vertical_rad,
                      -fov_half_vertical_rad};
  }
  state->viewStateFlags = XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                          XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT;
  return XR_SUCCESS;
}

}  // namespace mesen::simxr
