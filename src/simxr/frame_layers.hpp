// The composition layers of xrEndFrame, checked the way a compositor would need them (spec
// §10.5 "Frame Submission" and the layer structs' valid usage).
#pragma once

#include "runtime.hpp"

namespace mesen::simxr {

inline constexpr uint32_t stereo_view_count = 2;

// XR_SUCCESS, or the spec's code for the first bad layer (lock held).
XrResult check_layers(const XrSession_T& session, const XrFrameEndInfo& info);

// The depth info chained to a projection view, or null: only with XR_KHR_composition_layer_depth
// enabled (a runtime ignores the structs of extensions not enabled).
const XrCompositionLayerDepthInfoKHR* depth_info_of(const XrInstance_T& instance,
                                                    const XrCompositionLayerProjectionView& view);

// The first projection layer of a frame, or null.
const XrCompositionLayerProjection* first_projection_layer(const XrFrameEndInfo& info);

}  // namespace mesen::simxr
