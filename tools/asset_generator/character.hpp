// What makes the host and the guest different: proportions, hair, clothes, colours.
// Everything else (the skeleton, the meshes, the VRM data) follows from these.
#pragma once

#include <array>
#include <string>

#include <glm/glm.hpp>

#include "mesh.hpp"

namespace mesen::assets {

// Material slots every avatar has, in file order.
enum class Slot : int {
  skin, hair, top, top_trim, shirt, tie, bottom, shoes, sole,
  eye_white, iris, pupil, catchlight, mouth, teeth, lash, count
};
constexpr int kSlotCount = static_cast<int>(Slot::count);
constexpr int slot_index(Slot s) { return static_cast<int>(s); }

enum class HairStyle { short_side_part, bob_with_ponytail };
enum class TopStyle { suit_jacket, hoodie };

struct CharacterSpec {
  std::string id;           // file stem and node prefix: "host"
  std::string title;        // VRM meta name
  float scale = 1.0F;       // uniform size; 1 is the host's 1.55 m frame
  float head_radius_m = 0.135F;  // at scale 1; bigger reads younger and friendlier
  float eye_size = 0.17F;        // eyeball radius in head radii
  float shoulder_width = 1.0F;   // multipliers on the host's measures
  float torso_girth = 1.0F;
  float hip_width = 1.0F;
  float limb_girth = 1.0F;
  HairStyle hair = HairStyle::short_side_part;
  TopStyle top = TopStyle::suit_jacket;
  std::array<MaterialSpec, kSlotCount> materials;
};

CharacterSpec host_spec();
CharacterSpec guest_spec();
CharacterSpec panelist_spec();  // the third seat's

}  // namespace mesen::assets
