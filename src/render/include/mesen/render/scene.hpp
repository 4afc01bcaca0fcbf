// What the renderer draws: plain data (value semantics), no Vulkan. glTF's frame: right-handed,
// +Y up, metres; colours linear. Meshes are geometry in their own frame; instances place them.
// Avatars are skinned and morphed on the GPU: the renderer holds their models (Renderer::add_avatar)
// and a scene places and poses them with src/avatar's AvatarPose, the one thing of the show the
// renderer consumes (DESIGN.md).
#pragma once

#include "mesen/avatar/pose.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace mesen::render {

struct Mesh {
  std::vector<glm::vec3> positions_object;  // metres
  std::vector<glm::vec3> normals_object;    // unit length, one per position
  std::vector<glm::vec4> colors;            // linear RGBA per vertex; empty means white
  std::vector<uint32_t> indices;            // triangle list, counter-clockwise front faces (glTF)
};

struct Material {
  glm::vec4 base_color{1.0f};  // linear RGBA, multiplies the vertex colours
};

struct MeshInstance {
  uint32_t mesh = 0;      // into Scene::meshes
  uint32_t material = 0;  // into Scene::materials
  glm::mat4 world_from_object{1.0f};
};

// An avatar the renderer holds, placed and posed for this frame.
struct AvatarInstance {
  uint32_t avatar = 0;      // a handle from Renderer::add_avatar
  avatar::AvatarPose pose;  // pose.world_from_model places the avatar's root in the world
  // Static geometry (the set): it does not move from frame to frame, so the renderer draws its
  // rigid, unmorphed surfaces' depth first in every view and keeps their shadow map, drawing it
  // again only when they, the light or the map's fit change (Renderer::set_static_shadow_cache).
  bool fixed = false;
  // Seen by its wearer from inside its head (the participant's own avatar): what its VRM
  // firstPerson annotations (or, without them, its geometry) hide from the wearer is not drawn
  // (avatar/first_person.hpp), nor its shadow; firstPersonOnly meshes are drawn only then.
  bool first_person = false;
};

struct DirectionalLight {
  glm::vec3 direction_world{0.0f, -1.0f, 0.0f};  // the way the light travels (unit length)
  glm::vec3 color{1.0f};                         // linear, at a surface facing the light
  glm::vec3 ambient{0.1f};                       // linear, added everywhere
  // Through a shadow map fitted round the scene's meshes and avatars: what something hides
  // from the light gets the ambient only (MToon: its shade colour).
  bool casts_shadows = true;
};

// A point light or a spot (glTF KHR_lights_punctual's model), its light falling off with the
// inverse square of the distance. A spot may cast the scene's shadows instead of the directional
// light: at most one light of a scene casts shadows (the renderer has one shadow map).
struct PunctualLight {
  glm::vec3 position_world{0.0f};
  glm::vec3 color_at_1m{1.0f};  // linear: what a white Lambert surface facing it 1 m away shows
  float range_m = 0.0f;         // 0: unlimited; else KHR_lights_punctual's smooth window to 0 there
  bool spot = false;
  glm::vec3 beam_world{0.0f, 0.0f, -1.0f};  // a spot's axis, the way its light goes (unit length)
  float inner_cone_rad = 0.0f;              // a spot: full light inside this angle from the beam,
  float outer_cone_rad = 0.785398f;         // none outside this one (≤ π/2), smooth in between
  // Spots only, through a perspective shadow map; nothing within 25 cm of the light casts (a
  // spot sits inside its own housing). The directional light's casts_shadows must then be false.
  bool casts_shadows = false;
};
inline constexpr size_t max_punctual_lights = 8;

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<MeshInstance> instances;
  std::vector<AvatarInstance> avatars;
  DirectionalLight light;
  std::vector<PunctualLight> punctual_lights;  // at most max_punctual_lights
  glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA behind everything
};

}  // namespace mesen::render
