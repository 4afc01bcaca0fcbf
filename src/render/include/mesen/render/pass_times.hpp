// GPU time per pass of a frame, from Vulkan timestamp queries (Renderer::set_pass_timing): what
// `mesen render-bench` prints, so that each change to the renderer is judged by its own pass.
#pragma once

#include <array>
#include <cstddef>

namespace mesen::render {

// The passes of a frame, in the order they run: skinning (every avatar's vertices, once); the
// shadow map; then per view the opaque surfaces (the set, the avatars, with the set's depth
// pre-pass), MToon's outlines, the blended surfaces, and the end of rendering (MSAA resolve,
// layout changes, a stereo layer's copy).
enum class RenderPass { skinning, shadow, colour, outline, blend, resolve };
inline constexpr size_t render_pass_count = 6;
const char* render_pass_name(RenderPass pass);

struct PassTimes {
  std::array<double, render_pass_count> ms{};  // by RenderPass, summed over the frame's views
  bool measured = false;                       // false: no frame timed yet, or no timestamps here
  double total_ms() const {
    double sum = 0.0;
    for (const double t : ms) sum += t;
    return sum;
  }
};

}  // namespace mesen::render
