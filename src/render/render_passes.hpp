// The frame's views grouped into render passes: a one-layer target takes one view per pass; a
// stereo target takes one view per layer (View::target_layer), drawn together in one multiview
// pass. Pure CPU, so the grouping rules are unit-tested without a GPU.
#pragma once

#include "mesen/render/renderer.hpp"

#include <array>
#include <span>
#include <vector>

namespace mesen::render {

struct RenderPassViews {
  const OffscreenTarget* target = nullptr;
  std::array<View, 2> views{};  // by layer; views[0] only for a one-layer target
  uint32_t view_count = 1;
  int layer = -1;  // −1: all the target's layers (multiview when two); else this layer alone
  uint32_t filled = 0;  // while grouping: a bit per layer given a view
};

// Into `passes` (replaced; its capacity reused, so a frame allocates nothing here once grown),
// in the order the targets first appear; with layer_by_layer each stereo pass as one pass per
// layer, its view as views[0] (StereoMode::layer_by_layer). Throws std::invalid_argument naming
// the view when one has no target, names a layer its target lacks, repeats a layer, or leaves a
// layer without one.
void group_into_passes(std::span<const ViewTarget> views, bool layer_by_layer, std::vector<RenderPassViews>& passes);

}  // namespace mesen::render
