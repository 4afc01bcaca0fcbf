// The composition layers of xrEndFrame, checked the way a compositor would need them (spec
// §10.5 "Frame Submission" and the layer structs' valid usage).
#pragma once

#include "runtime.hpp"

namespace mesen::simxr {

inline constexpr uint32_t stereo_view_count = 2;

// XR_SUCCESS, or the spec's code for the first bad layer (lock held).
XrResult check_layers(const XrSession_T& session, const XrFrameEndInfo& info);

// The first projection layer of a frame, or null.
const XrCompositionLayerProjection* first_projection_layer(const XrFrameEndInfo& info);

}  // namespace mesen::simxr
