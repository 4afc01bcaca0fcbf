// A cube of the world round a point, for the tests of culling and levels of detail.
#pragma once

#include "shadow_fit.hpp"

namespace mesen::render::test {

inline WorldBounds cube(const glm::vec3& centre_m, float half_side_m) {
  WorldBounds b;
  b.add(centre_m - glm::vec3(half_side_m));
  b.add(centre_m + glm::vec3(half_side_m));
  return b;
}

}  // namespace mesen::render::test
