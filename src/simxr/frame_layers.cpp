#include "frame_layers.hpp"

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

XrResult check_projection(const XrSession_T& session, const XrCompositionLayerProjection& layer) {
  if (const XrResult r = check_space(session, layer.space); r != XR_SUCCESS) return r;
  if (layer.viewCount != stereo_view_count || layer.views == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  for (uint32_t v = 0; v < layer.viewCount; ++v) {
    const XrCompositionLayerProjectionView& view = layer.views[v];
    if (view.type != XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW) return XR_ERROR_VALIDATION_FAILURE;
    if (!is_unit(view.pose.orientation)) return XR_ERROR_POSE_INVALID;
    if (const XrResult r = check_sub_image(session, view.subImage); r != XR_SUCCESS) return r;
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

const XrCompositionLayerProjection* first_projection_layer(const XrFrameEndInfo& info) {
  for (uint32_t i = 0; i < info.layerCount; ++i)
    if (info.layers[i]->type == XR_TYPE_COMPOSITION_LAYER_PROJECTION)
      return reinterpret_cast<const XrCompositionLayerProjection*>(info.layers[i]);
  return nullptr;
}

}  // namespace mesen::simxr
