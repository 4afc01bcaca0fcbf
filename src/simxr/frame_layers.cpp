#include "frame_layers.hpp"

#include <cmath>

#include "input.hpp"
#include "pose_math.hpp"
#include "swapchain.hpp"

namespace mesen::simxr {
namespace {

constexpr XrCompositionLayerFlags known_layer_flags = XR_COMPOSITION_LAYER_CORRECT_CHROMATIC_ABERRATION_BIT |
                                                      XR_COMPOSITION_LAYER_BLEND_TEXTURE_SOURCE_ALPHA_BIT |
                                                      XR_COMPOSITION_LAYER_UNPREMULTIPLIED_ALPHA_BIT;

XrResult check_space(const XrSession_T& session, XrSpace space) {
  return valid(space) && space->session == &session ? XR_SUCCESS : XR_ERROR_HANDLE_INVALID;
}

XrResult check_sub_image(const XrSession_T& session, const XrSwapchainSubImage& sub) {
  XrSwapchain_T* swapchain = sub.swapchain;
  if (!valid(swapchain) || swapchain->session != &session) return XR_ERROR_HANDLE_INVALID;
  // The compositor shows the last released image; a swapchain never released has nothing to show.
  if (swapchain->last_released < 0) return XR_ERROR_LAYER_INVALID;
  const XrRect2Di& rect = sub.imageRect;
  if (rect.offset.x < 0 || rect.offset.y < 0 || rect.extent.width <= 0 || rect.extent.height <= 0 ||
      static_cast<int64_t>(rect.offset.x) + rect.extent.width > swapchain->info.width ||
      static_cast<int64_t>(rect.offset.y) + rect.extent.height > swapchain->info.height)
    return XR_ERROR_SWAPCHAIN_RECT_INVALID;
  if (sub.imageArrayIndex >= swapchain->info.arraySize) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

// XR_KHR_composition_layer_depth: a sub-image of a depth swapchain of this session, of one face;
// "minDepth must be less than maxDepth", both in [0, 1]; "nearZ and farZ must not be equal",
// both in (0, +infinity] (farZ < nearZ is reversed depth).
XrResult check_depth_info(const XrSession_T& session, const XrCompositionLayerDepthInfoKHR& depth) {
  if (const XrResult r = check_sub_image(session, depth.subImage); r != XR_SUCCESS) return r;
  if (!depth.subImage.swapchain->depth || depth.subImage.swapchain->info.faceCount != 1)
    return XR_ERROR_VALIDATION_FAILURE;
  const auto unit = [](float v) { return v >= 0.0f && v <= 1.0f; };  // false for NaN
  if (!unit(depth.minDepth) || !unit(depth.maxDepth) || !(depth.minDepth < depth.maxDepth))
    return XR_ERROR_VALIDATION_FAILURE;
  const auto distance = [](float v) { return v > 0.0f; };  // +infinity allowed, NaN not
  if (!distance(depth.nearZ) || !distance(depth.farZ) || depth.nearZ == depth.farZ) return XR_ERROR_VALIDATION_FAILURE;
  return XR_SUCCESS;
}

XrResult check_projection(const XrSession_T& session, const XrCompositionLayerProjection& layer) {
  if (const XrResult r = check_space(session, layer.space); r != XR_SUCCESS) return r;
  if (layer.viewCount != stereo_view_count || layer.views == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrCompositionLayerProjectionView& view = layer.views[v];
    if (view.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    if (!is_unit(view.pose.orientation)) return XR_ERROR_POSE_INVALID;
    if (const XrResult r = check_sub_image(session, view.subImage); r != XR_SUCCESS) return r;
    if (view.subImage.swapchain->depth) return XR_ERROR_VALIDATION_FAILURE;  // colour goes in a colour swapchain
    if (const XrCompositionLayerDepthInfoKHR* depth = depth_info_of(*session.instance, view))
      if (const XrResult r = check_depth_info(session, *depth); r != XR_SUCCESS) return r;
  }
  return XR_SUCCESS;
}

XrResult check_quad(const XrSession_T& session, const XrCompositionLayerQuad& layer) {
  if (const XrResult r = check_space(session, layer.space); r != XR_SUCCESS) return r;
  if (layer.eyeVisibility > XR_EYE_VISIBILITY_RIGHT) return XR_ERROR_VALIDATION_FAILURE;
  if (!is_unit(layer.pose.orientation)) return XR_ERROR_POSE_INVALID;
  return check_sub_image(session, layer.subImage);
}

}  // namespace

XrResult check_layers(const XrSession_T& session, const XrFrameEndInfo& info) {
  for (uint32_t i = 0; i < info.layerCount; ++i) {
    const XrCompositionLayerBaseHeader* layer = info.layers[i];
    if (layer == nullptr) return XR_ERROR_LAYER_INVALID;  // xrEndFrame's code for a null entry
    if ((layer->layerFlags & ~known_layer_flags) != 0) return XR_ERROR_VALIDATION_FAILURE;
    XrResult r = XR_ERROR_LAYER_INVALID;  // a layer type of an extension this runtime lacks
    if (layer->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      r = check_projection(session, *reinterpret_cast<const XrCompositionLayerProjection*>(layer));
    else if (layer->type == XR_TYPE_COMPOSITION_LAYER_QUAD)
      r = check_quad(session, *reinterpret_cast<const XrCompositionLayerQuad*>(layer));
    if (r != XR_SUCCESS) return r;
  }
  return XR_SUCCESS;
}

const XrCompositionLayerDepthInfoKHR* depth_info_of(const XrInstance_T& instance,
                                                    const XrCompositionLayerProjectionView& view) {
  if (!extension_on(instance, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME)) return nullptr;
  for (auto* s = static_cast<const XrBaseInStructure*>(view.next); s != nullptr; s = s->next)
    if (s->type == XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR)
      return reinterpret_cast<const XrCompositionLayerDepthInfoKHR*>(s);
  return nullptr;
}

const XrCompositionLayerProjection* first_projection_layer(const XrFrameEndInfo& info) {
  for (uint32_t i = 0; i < info.layerCount; ++i)
    if (info.layers[i]->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      return reinterpret_cast<const XrCompositionLayerProjection*>(info.layers[i]);
  return nullptr;
}

}  // namespace mesen::simxr
