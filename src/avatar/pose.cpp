// AvatarPose → node transforms, skinning matrices, morph weights and material colours.
// Bone rotations are normalised as three-vrm's humanoid rig does: a rotation q for a bone whose
// parent's rest rotation in the model frame is P becomes the local rotation P⁻¹·q·P·rest, so q
// turns the bone about model-frame axes carried by its parent, whatever axes the file's bones use.
#include "mesen/avatar/pose.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>

namespace mesen::avatar {
namespace {

glm::mat4 trs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
  glm::mat4 m = glm::mat4_cast(r);
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

glm::quat from_angles(float yaw_deg, float pitch_deg) {
  // Yaw about +Y (toward +X), then pitch about −X so positive pitch raises +Z toward +Y.
  return glm::angleAxis(glm::radians(yaw_deg), glm::vec3(0.0f, 1.0f, 0.0f)) *
         glm::angleAxis(glm::radians(-pitch_deg), glm::vec3(1.0f, 0.0f, 0.0f));
}

float signed_map(const RangeMap& positive, const RangeMap& negative, float angle_deg) {
  return angle_deg >= 0.0f ? positive.map(angle_deg) : -negative.map(-angle_deg);
}

float override_amount(ExpressionOverride o, float weight) {
  switch (o) {
    case ExpressionOverride::block: return weight > 0.0f ? 1.0f : 0.0f;
    case ExpressionOverride::blend: return weight;
    case ExpressionOverride::none: break;
  }
  return 0.0f;
}

MaterialColors base_colors(const Material& m) {
  MaterialColors c{};
  c.color = m.base_color_factor;
  c.emission_color = m.emissive_factor;
  if (m.mtoon) {
    c.shade_color = m.mtoon->shade_color_factor;
    c.matcap_color = m.mtoon->matcap_factor;
    c.rim_color = m.mtoon->parametric_rim_color_factor;
    c.outline_color = m.mtoon->outline_color_factor;
  }
  return c;
}

void blend_color(MaterialColors& c, const MaterialColors& base, const MaterialColorBind& bind, float w) {
  const glm::vec3 t(bind.target_value);
  switch (bind.type) {
    case MaterialColorType::color: c.color += (bind.target_value - base.color) * w; break;
    case MaterialColorType::emission_color: c.emission_color += (t - base.emission_color) * w; break;
    case MaterialColorType::shade_color: c.shade_color += (t - base.shade_color) * w; break;
    case MaterialColorType::matcap_color: c.matcap_color += (t - base.matcap_color) * w; break;
    case MaterialColorType::rim_color: c.rim_color += (t - base.rim_color) * w; break;
    case MaterialColorType::outline_color: c.outline_color += (t - base.outline_color) * w; break;
  }
}

// VRM 1.0 expressions.md: weights clamped, binary ones snapped, then each group (blink, lookAt,
// mouth) scaled by 1 − Σ of the other expressions' override amounts (block: 1 when active,
// blend: the weight), never below 0.
// An expression-type lookAt's weight for one of its four expressions, or nullopt for any other
// name (what look_at_expression_weights gives, without building a map).
std::optional<float> look_at_weight(const LookAt& la, const LookAngles& look, std::string_view name) {
  if (name == "lookLeft") return look.yaw_deg > 0.0f ? la.horizontal_outer.map(look.yaw_deg) : 0.0f;
  if (name == "lookRight") return look.yaw_deg < 0.0f ? la.horizontal_outer.map(-look.yaw_deg) : 0.0f;
  if (name == "lookUp") return look.pitch_deg > 0.0f ? la.vertical_up.map(look.pitch_deg) : 0.0f;
  if (name == "lookDown") return look.pitch_deg < 0.0f ? la.vertical_down.map(-look.pitch_deg) : 0.0f;
  return std::nullopt;
}

// Every expression's weight as applied, into w (its storage reused): the pose's, the lookAt's
// over them, clamped, binary ones rounded, then the override rules.
void expression_weights(const AvatarModel& model, const AvatarPose& pose, std::vector<float>& w) {
  const bool look_expressions = model.look_at && model.look_at->type == LookAtType::expression && pose.look;
  w.assign(model.expressions.size(), 0.0f);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Expression& e = model.expressions[i];
    std::optional<float> asked;
    if (look_expressions) asked = look_at_weight(*model.look_at, *pose.look, e.name);
    if (!asked) {
      const auto it = pose.expression_weights.find(e.name);
      if (it != pose.expression_weights.end()) asked = it->second;
    }
    if (!asked || !std::isfinite(*asked)) continue;
    w[i] = std::clamp(*asked, 0.0f, 1.0f);
    if (e.is_binary) w[i] = w[i] > 0.5f ? 1.0f : 0.0f;
  }
  float blink = 1.0f, look = 1.0f, mouth = 1.0f;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Expression& e = model.expressions[i];
    if (!is_blink_expression(e.name)) blink -= override_amount(e.override_blink, w[i]);
    if (!is_look_at_expression(e.name)) look -= override_amount(e.override_look_at, w[i]);
    if (!is_mouth_expression(e.name)) mouth -= override_amount(e.override_mouth, w[i]);
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string& name = model.expressions[i].name;
    if (is_blink_expression(name)) w[i] *= std::max(0.0f, blink);
    if (is_look_at_expression(name)) w[i] *= std::max(0.0f, look);
    if (is_mouth_expression(name)) w[i] *= std::max(0.0f, mouth);
  }
}

}  // namespace

std::array<glm::quat, 2> eye_rotations(const LookAt& la, const LookAngles& look) {
  // Looking toward +X (the avatar's left) turns the left eye outward and the right eye inward.
  const float left_yaw = signed_map(la.horizontal_outer, la.horizontal_inner, look.yaw_deg);
  const float right_yaw = signed_map(la.horizontal_inner, la.horizontal_outer, look.yaw_deg);
  const float pitch = signed_map(la.vertical_up, la.vertical_down, look.pitch_deg);
  return {from_angles(left_yaw, pitch), from_angles(right_yaw, pitch)};
}

std::map<std::string, float, std::less<>> look_at_expression_weights(const LookAt& la, const LookAngles& look) {
  // Expression type: the outer horizontal map serves both directions (VRMC_vrm lookAt.md).
  return {{"lookLeft", look.yaw_deg > 0.0f ? la.horizontal_outer.map(look.yaw_deg) : 0.0f},
          {"lookRight", look.yaw_deg < 0.0f ? la.horizontal_outer.map(-look.yaw_deg) : 0.0f},
          {"lookUp", look.pitch_deg > 0.0f ? la.vertical_up.map(look.pitch_deg) : 0.0f},
          {"lookDown", look.pitch_deg < 0.0f ? la.vertical_down.map(-look.pitch_deg) : 0.0f}};
}

std::vector<glm::mat4> rest_model_from_node(const AvatarModel& model) {
  std::vector<glm::mat4> out(model.nodes.size(), glm::mat4(1.0f));
  for (const int n : model.node_order) {
    const Node& node = model.nodes[static_cast<std::size_t>(n)];
    const glm::mat4 local = trs(node.translation_m, node.rotation, node.scale);
    out[static_cast<std::size_t>(n)] = node.parent < 0 ? local : out[static_cast<std::size_t>(node.parent)] * local;
  }
  return out;
}

EvaluatedPose evaluate_pose(const AvatarModel& model, const AvatarPose& pose) {
  EvaluatedPose out;
  PoseScratch scratch;
  evaluate_pose(model, pose, out, scratch);
  return out;
}

void evaluate_pose(const AvatarModel& model, const AvatarPose& pose, EvaluatedPose& out, PoseScratch& scratch) {
  const std::size_t n_nodes = model.nodes.size();
  // Rest rotations in the model frame (scale left out: a rotation frame, not a transform).
  std::vector<glm::quat>& rest_rotation = scratch.rest_rotation;
  std::vector<glm::quat>& local_rotation = scratch.local_rotation;
  rest_rotation.resize(n_nodes);
  local_rotation.resize(n_nodes);
  for (const int n : model.node_order) {
    const Node& node = model.nodes[static_cast<std::size_t>(n)];
    rest_rotation[static_cast<std::size_t>(n)] =
        node.parent < 0 ? node.rotation : rest_rotation[static_cast<std::size_t>(node.parent)] * node.rotation;
    local_rotation[static_cast<std::size_t>(n)] = node.rotation;
  }

  auto rotations = pose.bone_rotations;
  if (model.look_at && model.look_at->type == LookAtType::bone && pose.look) {
    const auto eyes = eye_rotations(*model.look_at, *pose.look);
    rotations[static_cast<int>(HumanoidBone::leftEye)] = eyes[0];
    rotations[static_cast<int>(HumanoidBone::rightEye)] = eyes[1];
  }
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const int n = model.humanoid.node_of_bone[static_cast<std::size_t>(b)];
    if (n < 0 || !rotations[static_cast<std::size_t>(b)]) continue;
    const Node& node = model.nodes[static_cast<std::size_t>(n)];
    const glm::quat parent = node.parent < 0 ? glm::quat(1.0f, 0.0f, 0.0f, 0.0f) : rest_rotation[static_cast<std::size_t>(node.parent)];
    const glm::quat q = glm::normalize(*rotations[static_cast<std::size_t>(b)]);
    local_rotation[static_cast<std::size_t>(n)] = glm::normalize(glm::inverse(parent) * q * parent * node.rotation);
  }

  out.model_from_node.assign(n_nodes, glm::mat4(1.0f));
  for (const int n : model.node_order) {
    const Node& node = model.nodes[static_cast<std::size_t>(n)];
    const glm::mat4 local = trs(node.translation_m, local_rotation[static_cast<std::size_t>(n)], node.scale);
    out.model_from_node[static_cast<std::size_t>(n)] =
        node.parent < 0 ? local : out.model_from_node[static_cast<std::size_t>(node.parent)] * local;
  }

  out.model_from_bind.resize(model.skins.size());
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    const Skin& skin = model.skins[s];
    out.model_from_bind[s].resize(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      out.model_from_bind[s][j] = out.model_from_node[static_cast<std::size_t>(skin.joints[j])] * skin.joint_from_bind[j];
  }

  expression_weights(model, pose, out.expression_weights);
  out.morph_weights_by_node.resize(n_nodes);
  for (std::size_t n = 0; n < n_nodes; ++n) out.morph_weights_by_node[n] = model.nodes[n].morph_weights;  // capacity kept
  std::vector<MaterialColors>& base = scratch.base_colors;
  base.resize(model.materials.size());
  for (std::size_t m = 0; m < model.materials.size(); ++m) base[m] = base_colors(model.materials[m]);
  out.material_colors = base;
  for (std::size_t e = 0; e < model.expressions.size(); ++e) {
    const float w = out.expression_weights[e];
    if (w == 0.0f) continue;
    for (const MorphTargetBind& bind : model.expressions[e].morph_target_binds)
      out.morph_weights_by_node[static_cast<std::size_t>(bind.node)][static_cast<std::size_t>(bind.index)] += w * bind.weight;
    for (const MaterialColorBind& bind : model.expressions[e].material_color_binds)
      blend_color(out.material_colors[static_cast<std::size_t>(bind.material)], base[static_cast<std::size_t>(bind.material)], bind, w);
  }
  for (auto& weights : out.morph_weights_by_node)
    for (float& w : weights) w = std::clamp(w, 0.0f, 1.0f);
}

}  // namespace mesen::avatar
