#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// An approximation of MToon (VRMC_materials_mtoon 1.0): the shade ramp between the shade and
// the lit colour ("Lighting": shading = linearstep(−1 + toony, 1 − toony, N·L + shift)), a
// uniform ambient as the global illumination, the parametric rim ("Rim Lighting"), emission;
// as the outline pass (constant `outline`) the outline colour mixed with that lighting
// ("Outline": outlineLightingMixFactor). Matcap, UV animation and the shading-shift texture are
// left out. Linear colour throughout; the sRGB target encodes on write.

#include "avatar_interface.glsl"
#include "material_features.glsl"

layout(constant_id = 0) const bool outline = false;

layout(set = 2, binding = 0) uniform sampler2D base_color_texture;     // sRGB view: reads linear
layout(set = 2, binding = 1) uniform sampler2D shade_multiply_texture;  // sRGB view
layout(set = 2, binding = 4) uniform sampler2D normal_texture;  // linear: tangent-space normals
layout(set = 2, binding = 3) uniform sampler2D emissive_texture;        // sRGB view

layout(location = 0) in vec3 position_world;
layout(location = 1) in vec3 normal_world;
layout(location = 2) in vec2 uv0;
layout(location = 3) in vec4 vertex_color;
layout(location = 4) in vec2 uv1;
layout(location = 5) in vec4 tangent_world;

layout(location = 0) out vec4 color;

float linearstep(float a, float b, float t) { return clamp((t - a) / max(b - a, 1e-5), 0.0, 1.0); }

// The surface being shaded, for surface_response.
vec3 surface_n, surface_shade, surface_lit;
float surface_shift, surface_toony;

// Each light through the ramp (MToon's additional lights too), its shadow scaling the ramp: in
// the shadow the ramp goes to the shade colour (MToon's colour for where the light does not
// reach).
vec3 surface_response(vec3 to_light, vec3 arriving, float visibility) {
  const float shading =
      linearstep(-1.0 + surface_toony, 1.0 - surface_toony, dot(surface_n, to_light) + surface_shift) * visibility;
  return mix(surface_shade, surface_lit, shading) * arriving;
}

void main() {
  const Material m = materials[draw.material];
  const vec4 lit = m.base_color *
                   MATERIAL_TEXTURE(has_base_color_texture, base_color_texture, slot_uv(m, SLOT_BASE_COLOR, uv0, uv1)) *
                   vertex_color;
  if (alpha_masked && lit.a < m.surface.z) discard;  // alphaMode MASK
  // Double-sided materials light their back faces from the back; the outline's hull keeps the
  // surface's outward normal.
  const float facing = gl_FrontFacing ? 1.0 : -1.0;
  surface_n = outline || !has_normal_texture
                  ? normalize(normal_world) * (outline ? 1.0 : facing)
                  : shading_normal(m, normal_texture, normalize(normal_world), tangent_world, facing, uv0, uv1);
  const vec3 to_eye = normalize(views.camera_position_world[gl_ViewIndex].xyz - position_world);
  surface_shade = m.shade_color.rgb * MATERIAL_TEXTURE(has_shade_multiply_texture, shade_multiply_texture,
                                                       slot_uv(m, SLOT_SHADE_MULTIPLY, uv0, uv1)).rgb;
  surface_lit = lit.rgb;
  surface_shift = m.shading.x;
  surface_toony = m.shading.y;
  // The outline hull, outside the surface, is not looked up in the shadow map.
  const float visibility = outline ? 1.0 : caster_visibility(position_world, surface_n);
  vec3 arriving_all;
  const vec3 direct = sum_lights(position_world, draw_lights(), visibility, arriving_all);
  const vec3 gi = lit.rgb * light.ambient.rgb;
  const vec3 lighting = direct + gi;

  vec3 rgb;
  if (outline) {
    rgb = m.outline.rgb * mix(vec3(1.0), lighting, m.outline.a);
  } else {
    const float fresnel = pow(clamp(1.0 - dot(surface_n, to_eye) + m.shading.z, 0.0, 1.0), max(m.rim.a, 1e-3));
    const vec3 rim = m.rim.rgb * fresnel * mix(vec3(1.0), arriving_all + light.ambient.rgb, m.shading.w);
    rgb = lighting + rim + m.emissive.rgb * MATERIAL_TEXTURE(has_emissive_texture, emissive_texture,
                                                             slot_uv(m, SLOT_EMISSIVE, uv0, uv1)).rgb;
  }
  color = vec4(rgb, m.outline_width.z > 0.5 ? lit.a : 1.0);
}
