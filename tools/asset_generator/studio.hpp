// The talk-show set (studio.glb): stage, curved backdrop, two armchairs angled toward each other
// and the audience (three in studio_three.glb), a low table, light fixtures and KHR_lights_punctual lights, three rows of
// audience seats; anchor nodes for the seats and the broadcast cameras.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesh.hpp"

namespace mesen::assets {

struct SetPiece {
  std::string node_name;
  Mesh mesh;          // in the node's frame
  int parent = -1;    // index into StudioSet::anchors, or −1 for the scene root
};

struct Anchor {
  std::string name;
  glm::vec3 position_m{0.0F};
  glm::quat rotation{1.0F, 0.0F, 0.0F, 0.0F};  // maps the node's +z (seats) or −z (cameras, lights) into the set
  enum class Kind { seat, seat_hips, camera, light } kind = Kind::seat;
  int parent = -1;   // anchor index
  int light = -1;    // index into lights
  float yfov_rad = 0.0F;
};

struct StudioLight {
  std::string name;
  enum class Type { spot, point, directional } type = Type::spot;
  glm::vec3 color{1.0F};
  float intensity = 1.0F;  // candela (spot, point) or lux (directional), KHR_lights_punctual
  float range_m = 0.0F;    // 0: infinite
  float inner_cone_rad = 0.0F, outer_cone_rad = 0.0F;
};

struct StudioSet {
  std::vector<MaterialSpec> materials;
  std::vector<SetPiece> pieces;
  std::vector<Anchor> anchors;
  std::vector<StudioLight> lights;
};

// Seat geometry the tests check against: seat centres this far apart, each turned this far
// from facing its partner toward the audience (+z).
constexpr float kSeatSpacingM = 1.4F;
constexpr float kSeatTurnTowardAudienceDeg = 35.0F;
constexpr float kStageHeightM = 0.15F;
constexpr float kSeatHeightM = 0.44F;  // cushion top above the stage

constexpr float kThreeSeatTurnTowardAudienceDeg = 20.0F;  // studio_three.glb's outer seats

// The set for 2 seats (studio.glb) or 3 (studio_three.glb: seat_c behind the middle of a and b).
StudioSet make_studio(int seat_count = 2);
std::vector<std::uint8_t> studio_glb_bytes(const StudioSet& set);

}  // namespace mesen::assets
