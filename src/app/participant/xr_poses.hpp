// OpenXR's poses as the show's: XrPosef → gaze::Pose (the same axes: metres, +Y up), a frame's
// devices as a TrackingSample, and a located eye as the renderer's View in the show's world.
#pragma once

#include <openxr/openxr.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>

#include "mesen/render/view.hpp"
#include "mesen/show/tracking_sample.hpp"
#include "mesen/xr/controls.hpp"

namespace mesen::app {

gaze::Pose to_pose(const XrPosef& pose);
// head: the VIEW space located in the base space, if tracked.
show::TrackingSample tracking_sample(double time_s, const std::optional<XrPosef>& head, const xr::ControlsState& controls);
// An eye located in the base space, drawn into layer `layer` of a stereo target.
render::View eye_view(const XrView& eye, const glm::dmat4& world_from_stage, uint32_t layer);

}  // namespace mesen::app
