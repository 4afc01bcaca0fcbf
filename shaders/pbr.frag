#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// glTF metallic-roughness materials, approximately (glTF 2.0 Appendix B, simplified): Lambert
// diffuse for the dielectric part, a normalised Blinn-Phong lobe whose exponent comes from the
// roughness with Schlick's Fresnel from F0 = mix(0.04, base, metallic), the directional light
// (shadowed through its map) and the punctual lights, plus a uniform ambient; KHR_materials_unlit shows the base colour as it is. Linear colour.

#include "avatar_interface.glsl"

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

// What one light of this colour arriving from l reflects toward v (times N·L).
vec3 reflected(vec3 n, vec3 l, vec3 v, vec3 base, float metallic, float roughness, vec3 arriving) {
  const float n_dot_l = max(dot(n, l), 0.0);
  if (n_dot_l <= 0.0) return vec3(0.0);
  const vec3 h = normalize(l + v);
  const vec3 f0 = mix(vec3(0.04), base, metallic);
  const vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(h, v), 0.0), 5.0);
  // Blinn-Phong exponent for a GGX-like roughness (α = roughness²): 2/α² − 2, with the lobe's
  // normalisation (s + 8)/8π. A light's colour is what a white Lambert surface facing it shows
  // (π × irradiance, as lit.frag), so the π cancels.
  const float alpha = roughness * roughness;
  const float shininess = max(2.0 / (alpha * alpha) - 2.0, 1.0);
  const float specular = (shininess + 8.0) / 8.0 * pow(max(dot(n, h), 0.0), shininess);
  const vec3 diffuse = (1.0 - fresnel) * (1.0 - metallic) * base;
  return (diffuse + fresnel * specular) * n_dot_l * arriving;
}

void main() {
  const Material m = materials[draw.material];
  const vec4 base = m.base_color * texture(base_color_texture, slot_uv(m, SLOT_BASE_COLOR, uv0, uv1)) * vertex_color;
  if (m.surface.z >= 0.0 && base.a < m.surface.z) discard;  // alphaMode MASK
  const vec3 emissive = m.emissive.rgb * texture(emissive_texture, slot_uv(m, SLOT_EMISSIVE, uv0, uv1)).rgb;
  if (m.surface.w > 0.5) {
    color = vec4(base.rgb + emissive, m.outline_width.z > 0.5 ? base.a : 1.0);
    return;
  }
  const vec4 mr = texture(metallic_roughness_texture, slot_uv(m, SLOT_METALLIC_ROUGHNESS, uv0, uv1));
  const float metallic = clamp(m.surface.x * mr.b, 0.0, 1.0);
  const float roughness = clamp(m.surface.y * mr.g, 0.04, 1.0);
  const vec3 n = shading_normal(m, normal_texture, normalize(normal_world), tangent_world, gl_FrontFacing ? 1.0 : -1.0,
                                uv0, uv1);
  const vec3 l = -light.direction_world.xyz;
  const vec3 v = normalize(views.camera_position_world[gl_ViewIndex].xyz - position_world);
  const float visibility = dot(n, l) > 0.0 ? light_visibility(position_world, n) : 0.0;
  vec3 direct = reflected(n, l, v, base.rgb, metallic, roughness, light.color.rgb * visibility);
  for (uint i = 0; i < light.punctual_count.x; ++i) {
    vec3 to_light;
    const vec3 arriving = punctual_light(i, position_world, to_light);
    // Outside its cone or range (most of the set, for most spots), or behind the surface.
    if (arriving == vec3(0.0) || dot(n, to_light) <= 0.0) continue;
    direct += reflected(n, to_light, v, base.rgb, metallic, roughness,
                        arriving * punctual_visibility(i, position_world, n, to_light));
  }
  const vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  const vec3 ambient = mix(base.rgb, f0, metallic) * light.ambient.rgb;
  color = vec4(direct + ambient + emissive, m.outline_width.z > 0.5 ? base.a : 1.0);
}
