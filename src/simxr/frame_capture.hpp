// Frame capture: the two eyes of a submitted projection layer, read back from the app's
// swapchain images and written side by side (left eye first) to one PNG, and their depth images
// beside it when asked, for tests to look at.
#pragma once

#include <string>

#include "runtime.hpp"

namespace mesen::simxr {

struct CaptureSettings {
  std::string dir;         // "" = capture off
  int64_t every_frames = 0;  // capture frames n·every_frames (n ≥ 1)
  bool depth = false;        // MESEN_SIMXR_CAPTURE_DEPTH=1: the depth layers' images too
};

// MESEN_SIMXR_CAPTURE_DIR over the scenario's capture.dir; with a directory but no frame count,
// every display-rate frames (one a second).
CaptureSettings capture_settings(const XrInstance_T& instance);

// Writes frame_<frame, 6 digits>.png into settings.dir, and with settings.depth the views' depth
// images (XR_KHR_composition_layer_depth) as depth_<frame>.png, 16-bit grey, depth 0..1 as
// 0..65535. False with a message on failure (lock held).
bool capture_projection(XrSession_T& session, const XrCompositionLayerProjection& layer, int64_t frame,
                        const CaptureSettings& settings, std::string& error);

}  // namespace mesen::simxr
