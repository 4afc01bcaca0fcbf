// Evaluating a body's implicit parts: each alone, and all of them smoothly united.
#include "body.hpp"

#include <algorithm>
#include <limits>

#include "sdf.hpp"

namespace mesen::assets {

Shape sphere(glm::vec3 center_m, float radius_m) {
  Shape s;
  s.kind = Shape::Kind::sphere;
  s.a_m = center_m;
  s.radius_a_m = radius_m;
  return s;
}

Shape cone(glm::vec3 a_m, glm::vec3 b_m, float radius_a_m, float radius_b_m) {
  Shape s;
  s.kind = Shape::Kind::round_cone;
  s.a_m = a_m;
  s.b_m = b_m;
  s.radius_a_m = radius_a_m;
  s.radius_b_m = radius_b_m;
  return s;
}

Shape ellipsoid(glm::vec3 center_m, glm::vec3 radii_m) {
  Shape s;
  s.kind = Shape::Kind::ellipsoid;
  s.a_m = center_m;
  s.radii_m = radii_m;
  return s;
}

Shape round_box(glm::vec3 center_m, glm::vec3 half_m, float round_m) {
  Shape s;
  s.kind = Shape::Kind::round_box;
  s.a_m = center_m;
  s.radii_m = half_m;
  s.radius_a_m = round_m;
  return s;
}

float Shape::distance(glm::vec3 p) const {
  switch (kind) {
    case Kind::sphere: return sdf::sphere(p, a_m, radius_a_m);
    case Kind::round_cone: return sdf::round_cone(p, a_m, b_m, radius_a_m, radius_b_m);
    case Kind::ellipsoid: return sdf::ellipsoid(p, a_m, radii_m);
    case Kind::round_box: return sdf::round_box(p, a_m, radii_m, radius_a_m);
  }
  return std::numeric_limits<float>::max();
}

float Part::distance(glm::vec3 p) const {
  float d = shape.distance(p);
  if (cut) d = sdf::smooth_subtract(d, cut->distance(p), 0.01F);
  if (clip) d = std::max(d, glm::dot(p - clip->point_m, clip->normal) / glm::length(clip->normal));
  return d;
}

float Body::distance(glm::vec3 p) const {
  float d = std::numeric_limits<float>::max();
  for (const Part& part : parts) {
    const float dp = part.distance(p);
    d = part.carve ? sdf::smooth_subtract(d, dp, part.blend_m) : sdf::smooth_union(d, dp, part.blend_m);
  }
  return d;
}

int Body::nearest_part(glm::vec3 p) const {
  int best = 0;
  float best_d = std::numeric_limits<float>::max();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].carve) continue;
    const float d = parts[k].distance(p);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

}  // namespace mesen::assets
