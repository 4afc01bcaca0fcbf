// Materials: glTF metallic-roughness (the renderer's PBR path), KHR_materials_unlit, and
// VRMC_materials_mtoon 1.0 (the toon path). VRM 0.x's MToon lives in vrm0.cpp.
#include "steps.hpp"
#include "vrm_json.hpp"

namespace mesen::avatar::detail {
namespace {

TextureRef texture_ref(LoadContext& ctx, const tinygltf::Model& in, int index, int tex_coord, double scale,
                       const std::string& what) {
  TextureRef ref;
  if (index < 0) return ref;
  if (static_cast<std::size_t>(index) >= in.textures.size())
    ctx.fail(what + " names texture " + std::to_string(index) + ", which does not exist");
  ref.texture = index;
  ref.uv_set = tex_coord;
  ref.scale = static_cast<float>(scale);
  return ref;
}

MToon read_mtoon(const JsonObject& o, std::size_t textures) {
  MToon m;
  m.transparent_with_z_write = o.boolean("transparentWithZWrite", false);
  m.render_queue_offset = o.integer("renderQueueOffsetNumber", 0);
  m.shade_color_factor = o.vec3("shadeColorFactor", m.shade_color_factor);
  m.shade_multiply_texture = o.texture("shadeMultiplyTexture", textures);
  m.shading_shift_factor = o.real("shadingShiftFactor", m.shading_shift_factor);
  m.shading_shift_texture = o.texture("shadingShiftTexture", textures);
  m.shading_toony_factor = o.real("shadingToonyFactor", m.shading_toony_factor);
  m.gi_equalization_factor = o.real("giEqualizationFactor", m.gi_equalization_factor);
  m.matcap_factor = o.vec3("matcapFactor", m.matcap_factor);
  m.matcap_texture = o.texture("matcapTexture", textures);
  m.parametric_rim_color_factor = o.vec3("parametricRimColorFactor", m.parametric_rim_color_factor);
  m.rim_multiply_texture = o.texture("rimMultiplyTexture", textures);
  m.rim_lighting_mix_factor = o.real("rimLightingMixFactor", m.rim_lighting_mix_factor);
  m.parametric_rim_fresnel_power_factor = o.real("parametricRimFresnelPowerFactor", m.parametric_rim_fresnel_power_factor);
  m.parametric_rim_lift_factor = o.real("parametricRimLiftFactor", m.parametric_rim_lift_factor);
  const std::string mode = o.string("outlineWidthMode", "none");
  if (mode == "worldCoordinates") m.outline_width_mode = MToon::OutlineWidthMode::world_coordinates;
  else if (mode == "screenCoordinates") m.outline_width_mode = MToon::OutlineWidthMode::screen_coordinates;
  else if (mode != "none") o.fail_field("outlineWidthMode", "is '" + mode + "' (none, worldCoordinates or screenCoordinates)");
  m.outline_width_factor = o.real("outlineWidthFactor", m.outline_width_factor);
  m.outline_width_multiply_texture = o.texture("outlineWidthMultiplyTexture", textures);
  m.outline_color_factor = o.vec3("outlineColorFactor", m.outline_color_factor);
  m.outline_lighting_mix_factor = o.real("outlineLightingMixFactor", m.outline_lighting_mix_factor);
  return m;
}

}  // namespace

void convert_materials(LoadContext& ctx, const tinygltf::Model& in, const nlohmann::json& json, AvatarModel& out) {
  out.materials.resize(in.materials.size());
  for (std::size_t i = 0; i < in.materials.size(); ++i) {
    const tinygltf::Material& src = in.materials[i];
    Material& mat = out.materials[i];
    const std::string what = "material " + std::to_string(i) + (src.name.empty() ? "" : " '" + src.name + "'");
    mat.name = src.name;
    const auto& pbr = src.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4)
      mat.base_color_factor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]};
    mat.base_color_texture =
        texture_ref(ctx, in, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, 1.0, what + " baseColorTexture");
    mat.metallic_factor = static_cast<float>(pbr.metallicFactor);
    mat.roughness_factor = static_cast<float>(pbr.roughnessFactor);
    mat.metallic_roughness_texture = texture_ref(ctx, in, pbr.metallicRoughnessTexture.index,
                                                 pbr.metallicRoughnessTexture.texCoord, 1.0, what + " metallicRoughnessTexture");
    mat.normal_texture = texture_ref(ctx, in, src.normalTexture.index, src.normalTexture.texCoord, src.normalTexture.scale,
                                     what + " normalTexture");
    mat.occlusion_texture = texture_ref(ctx, in, src.occlusionTexture.index, src.occlusionTexture.texCoord,
                                        src.occlusionTexture.strength, what + " occlusionTexture");
    mat.emissive_texture =
        texture_ref(ctx, in, src.emissiveTexture.index, src.emissiveTexture.texCoord, 1.0, what + " emissiveTexture");
    if (src.emissiveFactor.size() == 3)
      mat.emissive_factor = {src.emissiveFactor[0], src.emissiveFactor[1], src.emissiveFactor[2]};
    if (src.alphaMode == "MASK") mat.alpha_mode = AlphaMode::mask;
    else if (src.alphaMode == "BLEND") mat.alpha_mode = AlphaMode::blend;
    else if (src.alphaMode != "OPAQUE" && !src.alphaMode.empty())
      ctx.warn(what + " has alphaMode '" + src.alphaMode + "'; drawn opaque");
    mat.alpha_cutoff = static_cast<float>(src.alphaCutoff);
    mat.double_sided = src.doubleSided;
    mat.unlit = src.extensions.count("KHR_materials_unlit") > 0;
    // From the JSON itself, as the VRM extensions (steps.hpp); its types were checked there.
    const nlohmann::json& raw = json.at("materials").at(i);
    // KHR_texture_transform on the core textures (tinygltf keeps extensions as Values).
    const JsonObject raw_material(ctx, raw, what);
    const auto transform = [&](const std::optional<JsonObject>& parent, const char* key, TextureRef& ref) {
      if (!parent) return;
      if (const auto info = parent->object(key)) read_texture_transform(*info, ref);
    };
    transform(raw_material.object("pbrMetallicRoughness"), "baseColorTexture", mat.base_color_texture);
    transform(raw_material.object("pbrMetallicRoughness"), "metallicRoughnessTexture", mat.metallic_roughness_texture);
    transform(raw_material, "normalTexture", mat.normal_texture);
    transform(raw_material, "occlusionTexture", mat.occlusion_texture);
    transform(raw_material, "emissiveTexture", mat.emissive_texture);
    if (raw.contains("extensions") && raw["extensions"].contains("VRMC_materials_mtoon"))
      mat.mtoon = read_mtoon(JsonObject(ctx, raw["extensions"]["VRMC_materials_mtoon"], what + " VRMC_materials_mtoon"),
                             in.textures.size());
  }
}

}  // namespace mesen::avatar::detail
