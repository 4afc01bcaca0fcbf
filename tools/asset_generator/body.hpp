// A character's body as a list of implicit parts, smoothly united (sdf.hpp). Each part carries
// its material and the bones its skin may follow; the mesher meshes the union, and each
// triangle and vertex asks which part it is nearest to.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "character.hpp"
#include "skeleton.hpp"

namespace mesen::assets {

struct Shape {
  enum class Kind { sphere, round_cone, ellipsoid, round_box } kind = Kind::sphere;
  glm::vec3 a_m{0.0F};       // centre (or the cone's first end)
  glm::vec3 b_m{0.0F};       // the cone's second end
  glm::vec3 radii_m{0.0F};   // ellipsoid radii, or the box's half size
  float radius_a_m = 0.0F;   // sphere radius, cone radius at a, box rounding
  float radius_b_m = 0.0F;   // cone radius at b
  float distance(glm::vec3 p) const;
};

Shape sphere(glm::vec3 center_m, float radius_m);
Shape cone(glm::vec3 a_m, glm::vec3 b_m, float radius_a_m, float radius_b_m);
Shape ellipsoid(glm::vec3 center_m, glm::vec3 radii_m);
Shape round_box(glm::vec3 center_m, glm::vec3 half_m, float round_m);

// Points where dot(p − point, normal) > 0 are cut away (normal need not be unit length).
struct HalfSpace {
  glm::vec3 point_m{0.0F};
  glm::vec3 normal{0.0F, 1.0F, 0.0F};
};

struct Part {
  std::string name;
  Shape shape;
  Slot material = Slot::skin;
  float blend_m = 0.0F;        // smooth-union radius with the parts before it
  bool carve = false;          // subtracts from the parts before it (eye sockets)
  std::optional<Shape> cut;    // removed from this part alone (the face window in a bob)
  std::optional<HalfSpace> clip;
  std::vector<int> bones;      // skeleton indices the skin may follow

  float distance(glm::vec3 p) const;  // this part alone, cut and clip applied
};

struct Body {
  std::vector<Part> parts;
  float distance(glm::vec3 p) const;  // the union of all parts
  int nearest_part(glm::vec3 p) const;  // the additive part with the smallest distance
};

// The body, hair and face shapes of one character, built around its landmarks and skeleton.
Body make_body(const CharacterSpec& spec, const Landmarks& lm, const Skeleton& sk);

// The material of the surface near p: the nearest part's, refined by the character's clothing
// details (a shirt's V, a tie, cuffs, a hoodie's pocket and drawstrings, shoe soles).
Slot material_at(const CharacterSpec& spec, const Landmarks& lm, const Body& body, glm::vec3 p);

}  // namespace mesen::assets
