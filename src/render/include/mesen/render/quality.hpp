// How much of the picture's cost the renderer spends: `full` is the reference picture (4× MSAA,
// a 2048² shadow map looked up with 3×3 taps); `fast` drops what costs most on a CPU rasteriser
// (lavapipe) and least to the eye: no MSAA, a 1024² shadow map and one tap (a bilinear 2×2
// comparison). `fast` is the default on a software device (choose_quality). Measured against
// `full` by tests/render/quality_test.cpp (PSNR) and by `mesen render-bench`.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>

namespace mesen::render {

enum class Quality { full, fast };

struct QualitySettings {
  VkSampleCountFlagBits samples;  // for the targets the views draw into
  uint32_t shadow_map_px;
  int shadow_kernel_radius;  // light.glsl: 1 = 3×3 taps, 0 = one
  // An avatar is drawn from its coarser level (GpuPrimitive::coarse_*) in a view or shadow map
  // where that level's error comes to at most this many pixels; 0: never.
  float coarse_error_px;
};

QualitySettings quality_settings(Quality quality);
const char* quality_name(Quality quality);
// "full" or "fast"; nullopt for anything else.
std::optional<Quality> parse_quality(const std::string& text);
// What a command uses: the one asked for, else fast on a software device and full elsewhere.
Quality choose_quality(std::optional<Quality> asked, bool software_device);

}  // namespace mesen::render
