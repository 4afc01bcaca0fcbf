// The avatar as the renderer and the pose code need it: plain CPU-side data, already checked
// (every index in range, every joint below its skin's joint count) and in VRM 1.0 conventions
// (glTF axes, the avatar faces +Z, metres), whatever the file's format was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesen/avatar/expressions.hpp"
#include "mesen/avatar/humanoid.hpp"

namespace mesen::avatar {

enum class AvatarFormat { gltf, vrm0, vrm1 };
const char* format_name(AvatarFormat format);  // "glTF 2.0", "VRM 0.x", "VRM 1.0"

// Whether a mesh is seen from its own wearer's eyes (VRM 1.0 firstPerson.meshAnnotations' type;
// VRM 0.x firstPersonFlag): auto (the default, and plain glTF) leaves it to the geometry: what
// is skinned mostly to the head is hidden from inside (first_person_hidden in pose.hpp).
enum class FirstPerson { automatic, both, third_person_only, first_person_only };

struct Node {
  std::string name;
  int parent = -1;  // -1: a scene root (its parent frame is the model frame)
  std::vector<int> children;
  // parent_from_node = T * R * S (glTF 2.0 §5.25); a node given as a matrix is decomposed.
  glm::vec3 translation_m{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  int mesh = -1;
  int skin = -1;
  std::vector<float> morph_weights;  // this instance's rest weights (node.weights, else mesh.weights)
  FirstPerson first_person = FirstPerson::automatic;  // a mesh node's annotation
};

struct MorphTarget {
  std::vector<glm::vec3> position_deltas_m;  // empty when the target moves no positions
  std::vector<glm::vec3> normal_deltas;      // empty when absent
};

// glTF primitive modes (glTF 2.0 §5.24.4), same numbering.
enum class PrimitiveMode { points = 0, lines, line_loop, line_strip, triangles, triangle_strip, triangle_fan };

struct Primitive {
  PrimitiveMode mode = PrimitiveMode::triangles;
  std::vector<glm::vec3> positions_m;  // mesh frame
  std::vector<glm::vec3> normals;      // empty when the file has none
  std::vector<glm::vec4> tangents;
  std::vector<glm::vec2> uv0, uv1;
  std::vector<glm::vec4> colors;  // COLOR_0 as linear RGBA
  // JOINTS_n / WEIGHTS_n, one entry per set (n = 0, 1, …): more than four influences per
  // vertex are kept; `four_strongest_influences` folds them for a 4-weight shader.
  std::vector<std::vector<glm::u16vec4>> joint_sets;
  std::vector<std::vector<glm::vec4>> weight_sets;
  std::vector<std::uint32_t> indices;  // empty: the vertices in order
  std::vector<MorphTarget> morph_targets;
  int material = -1;  // -1: glTF's default material
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  // Every primitive has this many targets (glTF 2.0 §3.7.2.2), so a target index means the same
  // on all of them: VRM binds name a target once for the whole mesh.
  int morph_target_count = 0;
  std::vector<std::string> target_names;  // extras.targetNames, when given
};

struct TextureRef {
  int texture = -1;  // -1: none
  int uv_set = 0;    // TEXCOORD_<uv_set> (KHR_texture_transform's texCoord, when given, is here)
  float scale = 1.0f;  // normalTexture.scale, occlusionTexture.strength
  // KHR_texture_transform: uv' = T(offset) · R(rotation) · S(uv_scale) · uv, its matrices
  // (rotation counter-clockwise in UV space, which runs down the image).
  glm::vec2 offset{0.0f};
  float rotation_rad = 0.0f;
  glm::vec2 uv_scale{1.0f};
};

enum class AlphaMode { opaque, mask, blend };

// VRMC_materials_mtoon 1.0 (or VRM 0.x's MToon properties, approximately: 0.x's shading
// parameters are mapped as three-vrm's migration does, which is not exact).
struct MToon {
  glm::vec3 shade_color_factor{0.0f};
  TextureRef shade_multiply_texture;
  float shading_shift_factor = 0.0f;
  TextureRef shading_shift_texture;
  float shading_toony_factor = 0.9f;
  float gi_equalization_factor = 0.9f;
  glm::vec3 matcap_factor{1.0f};
  TextureRef matcap_texture;
  glm::vec3 parametric_rim_color_factor{0.0f};
  float parametric_rim_fresnel_power_factor = 5.0f;
  float parametric_rim_lift_factor = 0.0f;
  TextureRef rim_multiply_texture;
  float rim_lighting_mix_factor = 1.0f;
  enum class OutlineWidthMode { none, world_coordinates, screen_coordinates };
  OutlineWidthMode outline_width_mode = OutlineWidthMode::none;
  float outline_width_factor = 0.0f;  // metres (world) or a share of the screen height (screen)
  TextureRef outline_width_multiply_texture;
  glm::vec3 outline_color_factor{0.0f};
  float outline_lighting_mix_factor = 1.0f;
  bool transparent_with_z_write = false;
  int render_queue_offset = 0;
};

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear
  TextureRef base_color_texture;      // sRGB
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  TextureRef metallic_roughness_texture;
  TextureRef normal_texture;
  TextureRef occlusion_texture;
  glm::vec3 emissive_factor{0.0f};
  TextureRef emissive_texture;
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  bool unlit = false;  // KHR_materials_unlit
  std::optional<MToon> mtoon;
};

struct Texture {
  int image = -1;  // -1: none (the renderer uses white)
  // glTF sampler codes (glTF 2.0 §5.26); -1 filter: implementation's choice.
  int mag_filter = -1;
  int min_filter = -1;
  int wrap_s = 10497;  // REPEAT
  int wrap_t = 10497;
};

struct Image {
  std::string name;
  std::string mime_type;              // "image/png", "image/jpeg", … ("" when unknown)
  std::vector<std::uint8_t> encoded;  // the file's bytes (PNG, JPEG, …)
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // decoded, width*height*4, row 0 on top; empty if not decoded
};

struct Skin {
  std::string name;
  std::vector<int> joints;               // node per joint; any number of joints
  std::vector<glm::mat4> joint_from_bind;  // inverse bind matrices (identity when the file has none)
  int skeleton = -1;
};

// VRM 1.0 lookAt (VRMC_vrm §lookAt). A range map turns a look angle into an eye rotation (bone
// type, degrees) or an expression weight (expression type): |angle| clipped to input_max_deg,
// scaled linearly to output_scale.
struct RangeMap {
  float input_max_deg = 90.0f;
  float output_scale = 10.0f;
  float map(float abs_angle_deg) const;
};

enum class LookAtType { bone, expression };

struct LookAt {
  LookAtType type = LookAtType::bone;
  glm::vec3 offset_from_head_bone_m{0.0f};  // the eyes' midpoint in the head bone's frame
  RangeMap horizontal_inner, horizontal_outer, vertical_down, vertical_up;
};

struct AvatarMeta {
  std::string name;  // VRM 1.0 meta.name / 0.x meta.title / the asset's generator for glTF
  std::vector<std::string> authors;
  std::string license;  // VRM 1.0 licenseUrl, 0.x licenseName
};

struct AvatarModel {
  std::string source;  // the file's name, as errors and messages name it
  AvatarFormat format = AvatarFormat::gltf;
  std::string vrm_spec_version;  // VRMC_vrm.specVersion, or VRM.specVersion / exporterVersion for 0.x
  AvatarMeta meta;

  std::vector<Node> nodes;
  std::vector<int> scene_roots;
  std::vector<int> node_order;  // every node, each after its parent (for one pass over the tree)
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Image> images;
  std::vector<Skin> skins;

  Humanoid humanoid;
  std::vector<Expression> expressions;
  std::optional<LookAt> look_at;  // nullopt: no eyes to move (the gaze turns the head only)
  // VRM 0.x faces −Z: the loader turns its scene roots 180° about +Y so it faces +Z like 1.0.
  bool turned_to_face_plus_z = false;

  std::vector<std::string> warnings;  // what was dropped or guessed, for the user to see

  int find_expression(std::string_view name) const;  // index, or -1
};

}  // namespace mesen::avatar
