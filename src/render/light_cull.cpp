// Cone and range tests of punctual lights against a box's bounding sphere (light_cull.hpp).
#include "light_cull.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace mesen::render {
namespace {

// The margin on every test, in metres: the shader's own rounding must never light what the CPU
// called dark.
constexpr float margin_m = 0.01f;

}  // namespace

DrawLights every_light(size_t light_count) {
  DrawLights out;
  for (size_t i = 0; i < light_count && i < max_punctual_lights; ++i) {
    out.packed |= uint32_t(i) << (4 * out.count);
    ++out.count;
  }
  return out;
}

bool light_reaches(const PunctualLight& light, const WorldBounds& bounds_world) {
  if (bounds_world.empty()) return true;
  const glm::vec3 centre = 0.5f * (bounds_world.min_m + bounds_world.max_m);
  const float radius = 0.5f * glm::length(bounds_world.max_m - bounds_world.min_m) * 1.01f + margin_m;
  const glm::vec3 to_centre = centre - light.position_world;
  const float distance = glm::length(to_centre);
  // KHR_lights_punctual's window is 0 from the range on.
  if (light.range_m > 0.0f && distance - radius > light.range_m) return false;
  if (!light.spot || distance <= radius) return true;
  // The sphere lies wholly outside the outer cone when its centre's angle from the beam, less
  // the angle the sphere spans from the apex, is over the outer cone's half angle.
  const float beam_length = glm::length(light.beam_world);
  if (!(beam_length > 0.0f)) return true;
  const float cos_to_centre = glm::dot(to_centre, light.beam_world) / (distance * beam_length);
  const float angle_to_centre = std::acos(std::clamp(cos_to_centre, -1.0f, 1.0f));
  const float angle_of_sphere = std::asin(std::min(radius / distance, 1.0f));
  return angle_to_centre - angle_of_sphere <= light.outer_cone_rad + 1e-3f;
}

DrawLights lights_reaching(std::span<const PunctualLight> lights, const WorldBounds& bounds_world) {
  DrawLights out;
  for (size_t i = 0; i < lights.size() && i < max_punctual_lights; ++i) {
    if (!light_reaches(lights[i], bounds_world)) continue;
    out.packed |= uint32_t(i) << (4 * out.count);
    ++out.count;
  }
  return out;
}

}  // namespace mesen::render
