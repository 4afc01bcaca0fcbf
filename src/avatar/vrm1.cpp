// VRM 1.0 (the VRMC_vrm extension, specVersion 1.0): meta, humanoid, expressions, lookAt.
// Field types are checked (vrm_json.hpp); an expression bind that points nowhere is dropped
// with a warning, since the avatar is still usable without it.
#include "steps.hpp"
#include "vrm_json.hpp"

namespace mesen::avatar::detail {
namespace {

ExpressionOverride read_override(const JsonObject& o, const std::string& key) {
  const std::string v = o.string(key, "none");
  if (v == "none") return ExpressionOverride::none;
  if (v == "block") return ExpressionOverride::block;
  if (v == "blend") return ExpressionOverride::blend;
  o.fail_field(key, "is '" + v + "' (none, block or blend)");
}

std::optional<MaterialColorType> color_type(const std::string& s) {
  if (s == "color") return MaterialColorType::color;
  if (s == "emissionColor") return MaterialColorType::emission_color;
  if (s == "shadeColor") return MaterialColorType::shade_color;
  if (s == "matcapColor") return MaterialColorType::matcap_color;
  if (s == "rimColor") return MaterialColorType::rim_color;
  if (s == "outlineColor") return MaterialColorType::outline_color;
  return std::nullopt;
}

Expression read_expression(LoadContext& ctx, const JsonObject& o, const std::string& name, bool preset,
                           const AvatarModel& out) {
  Expression e;
  e.name = name;
  e.is_preset = preset;
  e.is_binary = o.boolean("isBinary", false);
  e.override_blink = read_override(o, "overrideBlink");
  e.override_look_at = read_override(o, "overrideLookAt");
  e.override_mouth = read_override(o, "overrideMouth");
  const auto binds = o.array("morphTargetBinds");
  for (std::size_t k = 0; k < binds.size(); ++k) {
    const JsonObject b(ctx, *binds[k], o.path() + ".morphTargetBinds[" + std::to_string(k) + "]");
    MorphTargetBind bind{b.integer("node", -1), b.integer("index", -1), b.real("weight", 1.0f)};
    const bool node_ok = bind.node >= 0 && static_cast<std::size_t>(bind.node) < out.nodes.size() &&
                         out.nodes[static_cast<std::size_t>(bind.node)].mesh >= 0;
    const int targets = node_ok ? out.meshes[static_cast<std::size_t>(out.nodes[static_cast<std::size_t>(bind.node)].mesh)].morph_target_count : 0;
    if (!node_ok || bind.index < 0 || bind.index >= targets) {
      ctx.warn(b.path() + " binds node " + std::to_string(bind.node) + " target " + std::to_string(bind.index) +
               ", which does not exist; dropped");
      continue;
    }
    e.morph_target_binds.push_back(bind);
  }
  const auto colors = o.array("materialColorBinds");
  for (std::size_t k = 0; k < colors.size(); ++k) {
    const JsonObject b(ctx, *colors[k], o.path() + ".materialColorBinds[" + std::to_string(k) + "]");
    MaterialColorBind bind;
    bind.material = b.integer("material", -1);
    const auto type = color_type(b.string("type", ""));
    bind.target_value = b.vec4("targetValue", glm::vec4(0.0f));
    if (!type || bind.material < 0 || static_cast<std::size_t>(bind.material) >= out.materials.size()) {
      ctx.warn(b.path() + " names no known material and colour; dropped");
      continue;
    }
    bind.type = *type;
    e.material_color_binds.push_back(bind);
  }
  const auto transforms = o.array("textureTransformBinds");
  for (std::size_t k = 0; k < transforms.size(); ++k) {
    const JsonObject b(ctx, *transforms[k], o.path() + ".textureTransformBinds[" + std::to_string(k) + "]");
    TextureTransformBind bind;
    bind.material = b.integer("material", -1);
    const auto scale = b.array("scale"), offset = b.array("offset");
    if (scale.size() == 2 && scale[0]->is_number() && scale[1]->is_number())
      bind.scale = {scale[0]->get<double>(), scale[1]->get<double>()};
    if (offset.size() == 2 && offset[0]->is_number() && offset[1]->is_number())
      bind.offset = {offset[0]->get<double>(), offset[1]->get<double>()};
    if (bind.material < 0 || static_cast<std::size_t>(bind.material) >= out.materials.size()) {
      ctx.warn(b.path() + " names material " + std::to_string(bind.material) + ", which does not exist; dropped");
      continue;
    }
    e.texture_transform_binds.push_back(bind);
  }
  return e;
}

RangeMap read_range_map(const JsonObject& o, const std::string& key, float default_output) {
  RangeMap m{90.0f, default_output};
  if (const auto r = o.object(key)) {
    m.input_max_deg = r->real("inputMaxValue", m.input_max_deg);
    m.output_scale = r->real("outputScale", m.output_scale);
  }
  return m;
}

}  // namespace

void convert_vrm1(LoadContext& ctx, const nlohmann::json& value, AvatarModel& out) {
  const JsonObject vrm(ctx, value, "VRMC_vrm");
  out.format = AvatarFormat::vrm1;
  out.vrm_spec_version = vrm.string("specVersion", "");
  if (const auto meta = vrm.object("meta")) {
    out.meta.name = meta->string("name");
    for (const nlohmann::json* a : meta->array("authors"))
      if (a->is_string()) out.meta.authors.push_back(a->get<std::string>());
    out.meta.license = meta->string("licenseUrl");
  }

  const auto humanoid = vrm.object("humanoid");
  if (!humanoid) ctx.fail("VRMC_vrm has no humanoid (VRM 1.0 requires one)");
  const auto bones = humanoid->object("humanBones");
  if (!bones) ctx.fail("VRMC_vrm.humanoid has no humanBones");
  out.humanoid.source = HumanoidSource::vrm1;
  for (const std::string& key : bones->keys()) {
    const JsonObject bone = *bones->object(key);
    const int node = bone.index("node", out.nodes.size(), "nodes");
    const auto b = bone_from_name(key);
    if (!b) {
      ctx.warn("VRMC_vrm.humanoid.humanBones." + key + " is not a VRM 1.0 bone; ignored");
      continue;
    }
    out.humanoid.node_of_bone[static_cast<std::size_t>(*b)] = node;
  }
  if (const auto missing = out.humanoid.missing_required(); !missing.empty())
    ctx.fail(std::string("VRMC_vrm.humanoid lacks the required bone ") + bone_name(missing.front()));

  if (const auto expressions = vrm.object("expressions")) {
    if (const auto preset = expressions->object("preset"))
      for (const std::string_view name : preset_expression_names())
        if (const auto e = preset->object(std::string(name)))
          out.expressions.push_back(read_expression(ctx, *e, std::string(name), true, out));
    if (const auto custom = expressions->object("custom"))
      for (const std::string& name : custom->keys()) {
        if (is_preset_expression(name)) {
          ctx.warn("VRMC_vrm.expressions.custom." + name + " has a preset's name; ignored");
          continue;
        }
        out.expressions.push_back(read_expression(ctx, *custom->object(name), name, false, out));
      }
  }

  if (const auto fp = vrm.object("firstPerson")) {
    const auto annotations = fp->array("meshAnnotations");
    for (size_t k = 0; k < annotations.size(); ++k) {
      const JsonObject a(ctx, *annotations[k], "VRMC_vrm.firstPerson.meshAnnotations[" + std::to_string(k) + "]");
      const int node = a.integer("node", -1);
      const std::string type = a.string("type", "auto");
      if (node < 0 || node >= static_cast<int>(out.nodes.size())) {
        a.fail_field("node", "is " + std::to_string(node) + ", past the file's " + std::to_string(out.nodes.size()) + " nodes");
        continue;
      }
      FirstPerson& flag = out.nodes[static_cast<size_t>(node)].first_person;
      if (type == "auto") flag = FirstPerson::automatic;
      else if (type == "both") flag = FirstPerson::both;
      else if (type == "thirdPersonOnly") flag = FirstPerson::third_person_only;
      else if (type == "firstPersonOnly") flag = FirstPerson::first_person_only;
      else a.fail_field("type", "is '" + type + "' (auto, both, thirdPersonOnly or firstPersonOnly)");
    }
  }

  const auto look = vrm.object("lookAt");
  LookAt la;
  if (look) {
    const std::string type = look->string("type", "bone");
    if (type == "expression") la.type = LookAtType::expression;
    else if (type != "bone") look->fail_field("type", "is '" + type + "' (bone or expression)");
    la.offset_from_head_bone_m = look->vec3("offsetFromHeadBone", glm::vec3(0.0f));
  }
  const float out_default = la.type == LookAtType::bone ? 10.0f : 1.0f;  // the spec's defaults
  const nlohmann::json no_fields = nlohmann::json::object();
  const JsonObject empty(ctx, no_fields, "VRMC_vrm.lookAt");
  const JsonObject& l = look ? *look : empty;
  la.horizontal_inner = read_range_map(l, "rangeMapHorizontalInner", out_default);
  la.horizontal_outer = read_range_map(l, "rangeMapHorizontalOuter", out_default);
  la.vertical_down = read_range_map(l, "rangeMapVerticalDown", out_default);
  la.vertical_up = read_range_map(l, "rangeMapVerticalUp", out_default);
  if (la.type == LookAtType::bone && !out.humanoid.has_eyes())
    ctx.warn("lookAt is bone type but the humanoid has no eyes; the gaze turns the head only");
  else out.look_at = la;
}

}  // namespace mesen::avatar::detail
