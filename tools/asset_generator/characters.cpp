// The default characters. The host: a neat dark side part, navy suit jacket over a white shirt
// and red tie, charcoal trousers, brown shoes. The guest: a little smaller with a bigger head, an
// auburn bob with a ponytail, a mustard hoodie, jeans and white trainers. The panelist (the third
// seat of a three-seat show): silver hair in a side part, a forest-green jacket over a pale blue
// shirt and a plum tie, stone trousers, black shoes.
#include "character.hpp"

namespace mesen::assets {
namespace {

MaterialSpec mat(const char* name, glm::vec3 srgb, float shade = 0.72F, float emissive = 0.0F) {
  MaterialSpec m;
  m.name = name;
  m.color_srgb = srgb;
  // A shade a little darker and bluer than the lit colour, as toon artists paint shadows.
  m.shade_srgb = glm::clamp(srgb * shade * glm::vec3(0.95F, 0.95F, 1.08F), 0.0F, 1.0F);
  m.emissive = emissive;
  return m;
}

void common_face(CharacterSpec& c) {
  c.materials[slot_index(Slot::eye_white)] = mat("eye_white", {0.97F, 0.97F, 0.98F}, 0.85F);
  c.materials[slot_index(Slot::pupil)] = mat("pupil", {0.06F, 0.05F, 0.07F}, 1.0F);
  c.materials[slot_index(Slot::catchlight)] = mat("catchlight", {1.0F, 1.0F, 1.0F}, 1.0F, 1.0F);
  c.materials[slot_index(Slot::mouth)] = mat("mouth", {0.48F, 0.16F, 0.18F}, 0.8F);
  c.materials[slot_index(Slot::teeth)] = mat("teeth", {0.98F, 0.97F, 0.95F}, 0.85F);
}

}  // namespace

CharacterSpec host_spec() {
  CharacterSpec c;
  c.id = "host";
  c.title = "mesen host";
  c.scale = 1.0F;
  c.head_radius_m = 0.135F;
  c.shoulder_width = 1.06F;
  c.torso_girth = 1.0F;
  c.hip_width = 0.95F;
  c.limb_girth = 1.0F;
  c.hair = HairStyle::short_side_part;
  c.top = TopStyle::suit_jacket;
  common_face(c);
  c.materials[slot_index(Slot::skin)] = mat("skin", {0.97F, 0.82F, 0.71F}, 0.80F);
  c.materials[slot_index(Slot::hair)] = mat("hair", {0.16F, 0.13F, 0.20F}, 0.60F);
  c.materials[slot_index(Slot::top)] = mat("jacket", {0.17F, 0.24F, 0.42F}, 0.65F);
  c.materials[slot_index(Slot::top_trim)] = mat("jacket_lapel", {0.12F, 0.17F, 0.31F}, 0.65F);
  c.materials[slot_index(Slot::shirt)] = mat("shirt", {0.95F, 0.95F, 0.93F}, 0.80F);
  c.materials[slot_index(Slot::tie)] = mat("tie", {0.78F, 0.17F, 0.20F}, 0.70F);
  c.materials[slot_index(Slot::bottom)] = mat("trousers", {0.21F, 0.21F, 0.26F}, 0.65F);
  c.materials[slot_index(Slot::shoes)] = mat("shoes", {0.38F, 0.22F, 0.13F}, 0.65F);
  c.materials[slot_index(Slot::sole)] = mat("sole", {0.16F, 0.11F, 0.08F}, 0.70F);
  c.materials[slot_index(Slot::iris)] = mat("iris", {0.42F, 0.26F, 0.14F}, 0.70F);
  c.materials[slot_index(Slot::lash)] = mat("lash", {0.10F, 0.08F, 0.12F}, 1.0F);
  return c;
}

CharacterSpec guest_spec() {
  CharacterSpec c;
  c.id = "guest";
  c.title = "mesen guest";
  c.scale = 0.95F;
  c.head_radius_m = 0.142F;
  c.eye_size = 0.185F;
  c.shoulder_width = 0.92F;
  c.torso_girth = 1.08F;  // a loose hoodie
  c.hip_width = 1.02F;
  c.limb_girth = 0.96F;
  c.hair = HairStyle::bob_with_ponytail;
  c.top = TopStyle::hoodie;
  common_face(c);
  c.materials[slot_index(Slot::skin)] = mat("skin", {0.94F, 0.76F, 0.64F}, 0.80F);
  c.materials[slot_index(Slot::hair)] = mat("hair", {0.74F, 0.31F, 0.20F}, 0.65F);
  c.materials[slot_index(Slot::top)] = mat("hoodie", {0.95F, 0.69F, 0.22F}, 0.72F);
  c.materials[slot_index(Slot::top_trim)] = mat("hoodie_rib", {0.82F, 0.55F, 0.14F}, 0.72F);
  c.materials[slot_index(Slot::shirt)] = mat("drawstring", {0.97F, 0.96F, 0.92F}, 0.80F);
  c.materials[slot_index(Slot::tie)] = mat("hair_clip", {0.30F, 0.72F, 0.66F}, 0.70F);
  c.materials[slot_index(Slot::bottom)] = mat("jeans", {0.25F, 0.38F, 0.60F}, 0.65F);
  c.materials[slot_index(Slot::shoes)] = mat("trainers", {0.95F, 0.95F, 0.95F}, 0.78F);
  c.materials[slot_index(Slot::sole)] = mat("trainer_sole", {0.78F, 0.40F, 0.30F}, 0.70F);
  c.materials[slot_index(Slot::iris)] = mat("iris", {0.18F, 0.52F, 0.44F}, 0.70F);
  c.materials[slot_index(Slot::lash)] = mat("lash", {0.30F, 0.12F, 0.09F}, 1.0F);
  return c;
}

CharacterSpec panelist_spec() {
  CharacterSpec c;
  c.id = "panelist";
  c.title = "mesen panelist";
  c.scale = 0.98F;
  c.head_radius_m = 0.138F;
  c.shoulder_width = 1.0F;
  c.torso_girth = 1.04F;
  c.hip_width = 0.98F;
  c.limb_girth = 1.0F;
  c.hair = HairStyle::short_side_part;
  c.top = TopStyle::suit_jacket;
  common_face(c);
  c.materials[slot_index(Slot::skin)] = mat("skin", {0.62F, 0.44F, 0.33F}, 0.80F);
  c.materials[slot_index(Slot::hair)] = mat("hair", {0.78F, 0.78F, 0.80F}, 0.70F);
  c.materials[slot_index(Slot::top)] = mat("jacket", {0.16F, 0.36F, 0.25F}, 0.65F);
  c.materials[slot_index(Slot::top_trim)] = mat("jacket_lapel", {0.11F, 0.27F, 0.18F}, 0.65F);
  c.materials[slot_index(Slot::shirt)] = mat("shirt", {0.78F, 0.86F, 0.95F}, 0.80F);
  c.materials[slot_index(Slot::tie)] = mat("tie", {0.45F, 0.18F, 0.40F}, 0.70F);
  c.materials[slot_index(Slot::bottom)] = mat("trousers", {0.66F, 0.62F, 0.54F}, 0.65F);
  c.materials[slot_index(Slot::shoes)] = mat("shoes", {0.08F, 0.08F, 0.09F}, 0.65F);
  c.materials[slot_index(Slot::sole)] = mat("sole", {0.12F, 0.10F, 0.09F}, 0.70F);
  c.materials[slot_index(Slot::iris)] = mat("iris", {0.25F, 0.17F, 0.10F}, 0.70F);
  c.materials[slot_index(Slot::lash)] = mat("lash", {0.20F, 0.18F, 0.20F}, 1.0F);
  return c;
}

}  // namespace mesen::assets
