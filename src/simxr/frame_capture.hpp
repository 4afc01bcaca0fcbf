// Frame capture: the two eyes of a submitted projection layer, read back from the app's
// swapchain images and written side by side (left eye first) to one PNG, for tests to look at.
#pragma once

#include <string>

#include "runtime.hpp"

namespace mesen::simxr {

struct CaptureSettings {
  std::string dir;         // "" = capture off
  int64_t every_frames = 0;  // capture frames n·every_frames (n ≥ 1)
};

// MESEN_SIMXR_CAPTURE_DIR over the scenario's capture.dir; with a directory but no frame count,
// every display-rate frames (one a second).
CaptureSettings capture_settings(const XrInstance_T& instance);

// Writes frame_<frame, 6 digits>.png into dir. False with a message on failure (lock held).
bool capture_projection(XrSession_T& session, const XrCompositionLayerProjection& layer, int64_t frame,
                        const std::string& dir, std::string& error);

}  // namespace mesen::simxr
