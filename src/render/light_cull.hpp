// Which punctual lights can reach a draw: the ones whose range and cone touch its bounds. The
// shaders loop over a draw's own list (light.glsl, sum_lights) instead of every light of the
// scene, which on a CPU rasteriser is most of a fragment's cost. Conservative: a light that is
// left out brings exactly nothing anywhere in the bounds (its spot falloff or range window is 0
// there), so culling changes no pixel. Pure CPU (unit tested).
#pragma once

#include "mesen/render/scene.hpp"
#include "shadow_fit.hpp"

#include <cstdint>
#include <span>

namespace mesen::render {

// light_cull's answer, as avatar_interface.glsl's push constants take it: `count` indices, 4 bits
// each in `packed`, the first in the low bits.
struct DrawLights {
  uint32_t count = 0;
  uint32_t packed = 0;
};

// Every light, in order (the lit meshes' list, and what an empty bounds gets).
DrawLights every_light(size_t light_count);

// False only where no point of the box can receive light from it.
bool light_reaches(const PunctualLight& light, const WorldBounds& bounds_world);

// The lights (at most max_punctual_lights) that reach the bounds, in the scene's order.
DrawLights lights_reaching(std::span<const PunctualLight> lights, const WorldBounds& bounds_world);

}  // namespace mesen::render
