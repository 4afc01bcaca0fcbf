// VRM expressions (VRMC_vrm §expressions): named face states bound to morph targets and
// material colours, with VRM 1.0's binary and override rules. VRM 0.x blend shape groups are
// converted to these on load.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace mesen::avatar {

// The 18 VRM 1.0 preset names: happy angry sad relaxed surprised, aa ih ou ee oh, blink blinkLeft
// blinkRight, lookUp lookDown lookLeft lookRight, neutral.
const std::vector<std::string_view>& preset_expression_names();
bool is_preset_expression(std::string_view name);
bool is_blink_expression(std::string_view name);    // blink blinkLeft blinkRight
bool is_look_at_expression(std::string_view name);  // lookUp lookDown lookLeft lookRight
bool is_mouth_expression(std::string_view name);    // aa ih ou ee oh

enum class ExpressionOverride { none, block, blend };

struct MorphTargetBind {
  int node = -1;  // a node with a mesh (VRM 0.x binds name a mesh: one bind per node using it)
  int index = -1;  // morph target of that mesh
  float weight = 1.0f;  // 0…1 (VRM 0.x's 0…100 divided by 100)
};

enum class MaterialColorType { color, emission_color, shade_color, matcap_color, rim_color, outline_color };

struct MaterialColorBind {
  int material = -1;
  MaterialColorType type = MaterialColorType::color;
  glm::vec4 target_value{0.0f};
};

struct TextureTransformBind {
  int material = -1;
  glm::vec2 scale{1.0f};
  glm::vec2 offset{0.0f};
};

struct Expression {
  std::string name;  // a preset's VRM 1.0 name, or the custom name
  bool is_preset = false;
  bool is_binary = false;  // weights snap: > 0.5 is 1, else 0
  ExpressionOverride override_blink = ExpressionOverride::none;
  ExpressionOverride override_look_at = ExpressionOverride::none;
  ExpressionOverride override_mouth = ExpressionOverride::none;
  std::vector<MorphTargetBind> morph_target_binds;
  std::vector<MaterialColorBind> material_color_binds;
  std::vector<TextureTransformBind> texture_transform_binds;
};

}  // namespace mesen::avatar
