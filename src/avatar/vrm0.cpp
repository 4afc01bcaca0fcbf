// VRM 0.x (the "VRM" extension) converted to VRM 1.0 conventions: the model turned to face +Z,
// thumb bones renamed, blend shape groups to expressions (a bind names a mesh: one bind per node
// that shows it; weights 0…100 to 0…1), firstPerson's lookAt to range maps (curves dropped:
// linear), MToon properties to VRMC_materials_mtoon factors (approximate, as three-vrm's
// migration does).
#include <cmath>

#include "steps.hpp"
#include "vrm_json.hpp"

namespace mesen::avatar::detail {
namespace {

std::optional<HumanoidBone> bone_from_vrm0_name(const std::string& name) {
  // 0.x thumbs: Proximal Intermediate Distal = 1.0's Metacarpal Proximal Distal.
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    if (name == s + "ThumbProximal") return bone_from_name(s + "ThumbMetacarpal");
    if (name == s + "ThumbIntermediate") return bone_from_name(s + "ThumbProximal");
    if (name == s + "ThumbMetacarpal") return std::nullopt;  // not a 0.x name
  }
  return bone_from_name(name);
}

std::string expression_from_preset(const std::string& preset) {
  static const std::pair<const char*, const char*> kMap[] = {
      {"a", "aa"}, {"i", "ih"}, {"u", "ou"}, {"e", "ee"}, {"o", "oh"}, {"blink", "blink"}, {"blink_l", "blinkLeft"},
      {"blink_r", "blinkRight"}, {"joy", "happy"}, {"angry", "angry"}, {"sorrow", "sad"}, {"fun", "relaxed"},
      {"lookup", "lookUp"}, {"lookdown", "lookDown"}, {"lookleft", "lookLeft"}, {"lookright", "lookRight"},
      {"neutral", "neutral"}, {"surprised", "surprised"}};
  std::string lower;
  for (const char c : preset) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& [from, to] : kMap)
    if (lower == from) return to;
  return "";
}

float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
glm::vec3 linear_rgb(const glm::vec4& srgb) { return {srgb_to_linear(srgb.r), srgb_to_linear(srgb.g), srgb_to_linear(srgb.b)}; }

void read_mtoon(LoadContext& ctx, const JsonObject& props, Material& mat, std::size_t textures) {
  const auto floats = props.object("floatProperties");
  const auto vectors = props.object("vectorProperties");
  const auto texs = props.object("textureProperties");
  auto f = [&](const char* key, float fallback) { return floats ? floats->real(key, fallback) : fallback; };
  auto color = [&](const char* key, glm::vec4 fallback) { return vectors ? vectors->vec4(key, fallback) : fallback; };
  auto tex = [&](const char* key) {
    TextureRef ref;
    if (texs && texs->has(key)) ref.texture = texs->index(key, textures, "textures");
    return ref;
  };
  MToon m;
  const float toony = f("_ShadeToony", 0.9f), shift = f("_ShadeShift", 0.0f);
  m.shading_toony_factor = toony + (1.0f - toony) * (0.5f + 0.5f * shift);  // three-vrm's 0.x → 1.0 migration
  m.shading_shift_factor = -shift - (1.0f - toony);
  m.shade_color_factor = linear_rgb(color("_ShadeColor", glm::vec4(0.97f, 0.81f, 0.86f, 1.0f)));
  m.shade_multiply_texture = tex("_ShadeTexture");
  m.gi_equalization_factor = 1.0f - f("_IndirectLightIntensity", 0.1f);
  m.matcap_texture = tex("_SphereAdd");
  m.matcap_factor = m.matcap_texture.texture >= 0 ? glm::vec3(1.0f) : glm::vec3(0.0f);
  m.parametric_rim_color_factor = linear_rgb(color("_RimColor", glm::vec4(0.0f)));
  m.rim_multiply_texture = tex("_RimTexture");
  m.rim_lighting_mix_factor = f("_RimLightingMix", 0.0f);
  m.parametric_rim_fresnel_power_factor = f("_RimFresnelPower", 1.0f);
  m.parametric_rim_lift_factor = f("_RimLift", 0.0f);
  const float mode = f("_OutlineWidthMode", 0.0f);
  m.outline_width_mode = mode == 1.0f   ? MToon::OutlineWidthMode::world_coordinates
                         : mode == 2.0f ? MToon::OutlineWidthMode::screen_coordinates
                                        : MToon::OutlineWidthMode::none;
  m.outline_width_factor = 0.01f * f("_OutlineWidth", 0.0f);  // 0.x: centimetres (world) / percent (screen)
  m.outline_width_multiply_texture = tex("_OutlineWidthTexture");
  m.outline_color_factor = linear_rgb(color("_OutlineColor", glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  m.outline_lighting_mix_factor = f("_OutlineColorMode", 0.0f) == 1.0f ? f("_OutlineLightingMix", 1.0f) : 0.0f;
  m.transparent_with_z_write = f("_BlendMode", 0.0f) == 3.0f;
  if (!mat.mtoon) mat.mtoon = m;  // a file with both keeps its 1.0 material
  (void)ctx;
}

// glTF 0.x avatars face −Z; VRM 1.0 and mesen face +Z. Turning each root 180° about +Y turns
// the whole tree: R * (T·Q·S) = (R·t)·(R·Q)·S exactly.
void turn_to_face_plus_z(AvatarModel& out) {
  const glm::quat turn = glm::angleAxis(glm::pi<float>(), glm::vec3(0.0f, 1.0f, 0.0f));
  for (Node& node : out.nodes)
    if (node.parent < 0) {
      node.translation_m = turn * node.translation_m;
      node.rotation = turn * node.rotation;
    }
  out.turned_to_face_plus_z = true;
}

}  // namespace

void convert_vrm0(LoadContext& ctx, const nlohmann::json& value, AvatarModel& out) {
  const JsonObject vrm(ctx, value, "VRM");
  out.format = AvatarFormat::vrm0;
  out.vrm_spec_version = vrm.string("specVersion", "0.0");
  if (const auto meta = vrm.object("meta")) {
    out.meta.name = meta->string("title");
    if (const std::string author = meta->string("author"); !author.empty()) out.meta.authors.push_back(author);
    out.meta.license = meta->string("licenseName");
  }

  const auto humanoid = vrm.object("humanoid");
  if (!humanoid) ctx.fail("VRM has no humanoid (VRM 0.x requires one)");
  out.humanoid.source = HumanoidSource::vrm0;
  const auto bones = humanoid->array("humanBones");
  for (std::size_t k = 0; k < bones.size(); ++k) {
    const JsonObject bone(ctx, *bones[k], "VRM.humanoid.humanBones[" + std::to_string(k) + "]");
    const std::string name = bone.string("bone");
    const int node = bone.index("node", out.nodes.size(), "nodes");
    const auto b = bone_from_vrm0_name(name);
    if (!b) {
      ctx.warn(bone.path() + " names bone '" + name + "', not a VRM 0.x bone; ignored");
      continue;
    }
    if (node >= 0) out.humanoid.node_of_bone[static_cast<std::size_t>(*b)] = node;
  }
  if (const auto missing = out.humanoid.missing_required(); !missing.empty())
    ctx.fail(std::string("VRM.humanoid lacks the required bone ") + bone_name(missing.front()));

  // Blend shape groups → expressions.
  if (const auto master = vrm.object("blendShapeMaster")) {
    const auto groups = master->array("blendShapeGroups");
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const JsonObject group(ctx, *groups[g], "VRM.blendShapeMaster.blendShapeGroups[" + std::to_string(g) + "]");
      Expression e;
      e.name = expression_from_preset(group.string("presetName", "unknown"));
      e.is_preset = !e.name.empty();
      if (!e.is_preset) e.name = group.string("name", "");
      if (e.name.empty() || out.find_expression(e.name) >= 0) {
        ctx.warn(group.path() + (e.name.empty() ? " has no name" : " repeats expression '" + e.name + "'") + "; ignored");
        continue;
      }
      e.is_binary = group.boolean("isBinary", false);
      const auto binds = group.array("binds");
      for (std::size_t k = 0; k < binds.size(); ++k) {
        const JsonObject b(ctx, *binds[k], group.path() + ".binds[" + std::to_string(k) + "]");
        const int mesh = b.integer("mesh", -1), index = b.integer("index", -1);
        const float weight = b.real("weight", 100.0f) / 100.0f;
        if (mesh < 0 || static_cast<std::size_t>(mesh) >= out.meshes.size() || index < 0 ||
            index >= out.meshes[static_cast<std::size_t>(mesh)].morph_target_count) {
          ctx.warn(b.path() + " binds mesh " + std::to_string(mesh) + " target " + std::to_string(index) +
                   ", which does not exist; dropped");
          continue;
        }
        for (std::size_t n = 0; n < out.nodes.size(); ++n)  // every node that shows this mesh
          if (out.nodes[n].mesh == mesh) e.morph_target_binds.push_back({static_cast<int>(n), index, weight});
      }
      const auto values = group.array("materialValues");
      for (std::size_t k = 0; k < values.size(); ++k) {
        const JsonObject v(ctx, *values[k], group.path() + ".materialValues[" + std::to_string(k) + "]");
        const std::string material_name = v.string("materialName"), property = v.string("propertyName");
        int material = -1;
        for (std::size_t m = 0; m < out.materials.size(); ++m)
          if (out.materials[m].name == material_name) material = static_cast<int>(m);
        const glm::vec4 target = v.vec4("targetValue", glm::vec4(0.0f));
        if (material < 0) continue;
        if (property == "_MainTex_ST") {
          e.texture_transform_binds.push_back({material, {target.x, target.y}, {target.z, target.w}});
          continue;
        }
        static const std::pair<const char*, MaterialColorType> kColors[] = {
            {"_Color", MaterialColorType::color},           {"_EmissionColor", MaterialColorType::emission_color},
            {"_ShadeColor", MaterialColorType::shade_color}, {"_RimColor", MaterialColorType::rim_color},
            {"_OutlineColor", MaterialColorType::outline_color}};
        for (const auto& [name, type] : kColors)
          if (property == name) e.material_color_binds.push_back({material, type, target});
      }
      out.expressions.push_back(std::move(e));
    }
  }

  // firstPerson → lookAt. The offset is in Unity's axes (0.x exporters negate z going to glTF).
  if (const auto fp = vrm.object("firstPerson")) {
    // meshAnnotations name meshes; every node that shows the mesh takes the flag.
    const auto annotations = fp->array("meshAnnotations");
    for (size_t k = 0; k < annotations.size(); ++k) {
      const JsonObject a(ctx, *annotations[k], "VRM.firstPerson.meshAnnotations[" + std::to_string(k) + "]");
      const int mesh = a.integer("mesh", -1);
      const std::string flag_name = a.string("firstPersonFlag", "Auto");
      FirstPerson flag = FirstPerson::automatic;
      if (flag_name == "Both") flag = FirstPerson::both;
      else if (flag_name == "ThirdPersonOnly") flag = FirstPerson::third_person_only;
      else if (flag_name == "FirstPersonOnly") flag = FirstPerson::first_person_only;
      else if (flag_name != "Auto") ctx.warn("VRM.firstPerson.meshAnnotations[" + std::to_string(k) + "]: firstPersonFlag '" +
                                             flag_name + "' is none of Auto, Both, ThirdPersonOnly, FirstPersonOnly; Auto used");
      for (Node& node : out.nodes)
        if (node.mesh == mesh && mesh >= 0) node.first_person = flag;
    }
    LookAt la;
    const std::string type = fp->string("lookAtTypeName", "Bone");
    la.type = type == "BlendShape" ? LookAtType::expression : LookAtType::bone;
    const glm::vec3 offset = fp->xyz("firstPersonBoneOffset", glm::vec3(0.0f, 0.06f, 0.0f));
    la.offset_from_head_bone_m = {offset.x, offset.y, -offset.z};
    auto range = [&](const char* key) {
      RangeMap m{90.0f, la.type == LookAtType::bone ? 10.0f : 1.0f};
      if (const auto r = fp->object(key)) {
        m.input_max_deg = r->real("xRange", m.input_max_deg);
        m.output_scale = r->real("yRange", m.output_scale);
      }
      return m;
    };
    la.horizontal_inner = range("lookAtHorizontalInner");
    la.horizontal_outer = range("lookAtHorizontalOuter");
    la.vertical_down = range("lookAtVerticalDown");
    la.vertical_up = range("lookAtVerticalUp");
    if (la.type == LookAtType::bone && !out.humanoid.has_eyes())
      ctx.warn("lookAt is bone type but the humanoid has no eyes; the gaze turns the head only");
    else out.look_at = la;
  }

  // MToon: materialProperties[i] goes with the material of the same name (UniVRM keeps the order).
  const auto props = vrm.array("materialProperties");
  for (std::size_t k = 0; k < props.size(); ++k) {
    const JsonObject p(ctx, *props[k], "VRM.materialProperties[" + std::to_string(k) + "]");
    if (p.string("shader") != "VRM/MToon") continue;
    const std::string name = p.string("name");
    Material* mat = k < out.materials.size() && out.materials[k].name == name ? &out.materials[k] : nullptr;
    for (std::size_t m = 0; mat == nullptr && m < out.materials.size(); ++m)
      if (out.materials[m].name == name) mat = &out.materials[m];
    if (mat != nullptr) read_mtoon(ctx, p, *mat, out.textures.size());
  }

  turn_to_face_plus_z(out);
}

}  // namespace mesen::avatar::detail
