#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// glTF metallic-roughness materials, approximately (glTF 2.0 Appendix B, simplified): Lambert
// diffuse for the dielectric part, a normalised Blinn-Phong lobe whose exponent comes from the
// roughness with Schlick's Fresnel from F0 = mix(0.04, base, metallic), the directional light
// (shadowed through its map) and the punctual lights, plus a uniform ambient;
// KHR_materials_unlit shows the base colour as it is. Linear colour.

#include "avatar_interface.glsl"
#include "material_features.glsl"

layout(set = 2, binding = 0) uniform sampler2D base_color_texture;          // sRGB view
layout(set = 2, binding = 2) uniform sampler2D metallic_roughness_texture;  // linear: G rough, B metal
layout(set = 2, binding = 4) uniform sampler2D normal_texture;  // linear: tangent-space normals
layout(set = 2, binding = 3) uniform sampler2D emissive_texture;            // sRGB view

layout(location = 0) in vec3 position_world;
layout(location = 1) in vec3 normal_world;
layout(location = 2) in vec2 uv0;
layout(location = 3) in vec4 vertex_color;
layout(location = 4) in vec2 uv1;
layout(location = 5) in vec4 tangent_world;

layout(location = 0) out vec4 color;

// The surface being shaded, for surface_response, and what of its response is the same for
// every light: computed once in main (llvmpipe does not hoist them out of the light loop).
vec3 surface_n, surface_v, surface_f0, surface_diffuse;
float surface_shininess, surface_lobe_scale;

// What one light of this colour arriving from l reflects toward v (times N·L).
vec3 surface_response(vec3 l, vec3 arriving, float visibility) {
  const vec3 n = surface_n, v = surface_v;
  const float n_dot_l = max(dot(n, l), 0.0);
  if (n_dot_l <= 0.0) return vec3(0.0);
  const vec3 h = normalize(l + v);
  const float grazing = 1.0 - max(dot(h, v), 0.0);
  const float grazing2 = grazing * grazing;
  const vec3 fresnel = surface_f0 + (1.0 - surface_f0) * (grazing2 * grazing2 * grazing);  // Schlick: (1 − H·V)⁵
  const float specular = surface_lobe_scale * pow(max(dot(n, h), 0.0), surface_shininess);
  return ((1.0 - fresnel) * surface_diffuse + fresnel * specular) * n_dot_l * (arriving * visibility);
}

void main() {
  const Material m = materials[draw.material];
  const vec4 base = m.base_color *
                    MATERIAL_TEXTURE(has_base_color_texture, base_color_texture, slot_uv(m, SLOT_BASE_COLOR, uv0, uv1)) *
                    vertex_color;
  if (alpha_masked && base.a < m.surface.z) discard;  // alphaMode MASK
  const vec3 emissive =
      m.emissive.rgb * MATERIAL_TEXTURE(has_emissive_texture, emissive_texture, slot_uv(m, SLOT_EMISSIVE, uv0, uv1)).rgb;
  const float alpha_out = m.outline_width.z > 0.5 ? base.a : 1.0;
  if (unlit) {
    color = vec4(base.rgb + emissive, alpha_out);
    return;
  }
  const vec4 mr = MATERIAL_TEXTURE(has_metallic_roughness_texture, metallic_roughness_texture,
                                   slot_uv(m, SLOT_METALLIC_ROUGHNESS, uv0, uv1));
  const float metallic = clamp(m.surface.x * mr.b, 0.0, 1.0);
  const float roughness = clamp(m.surface.y * mr.g, 0.04, 1.0);
  const vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  surface_f0 = f0;
  surface_diffuse = (1.0 - metallic) * base.rgb;
  // Blinn-Phong exponent for a GGX-like roughness (α = roughness²): 2/α² − 2, with the lobe's
  // normalisation (s + 8)/8π. A light's colour is what a white Lambert surface facing it shows
  // (π × irradiance, as lit.frag), so the π cancels.
  const float alpha = roughness * roughness;
  surface_shininess = max(2.0 / (alpha * alpha) - 2.0, 1.0);
  surface_lobe_scale = (surface_shininess + 8.0) / 8.0;
  surface_n = has_normal_texture ? shading_normal(m, normal_texture, normalize(normal_world), tangent_world,
                                                  gl_FrontFacing ? 1.0 : -1.0, uv0, uv1)
                                 : normalize(normal_world) * (gl_FrontFacing ? 1.0 : -1.0);
  surface_v = normalize(views.camera_position_world[gl_ViewIndex].xyz - position_world);
  vec3 arriving_total;
  const vec3 direct = sum_lights(position_world, draw_lights(), caster_visibility(position_world, surface_n), arriving_total);
  const vec3 ambient = mix(base.rgb, f0, metallic) * light.ambient.rgb;
  color = vec4(direct + ambient + emissive, alpha_out);
}
