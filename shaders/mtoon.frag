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

void main() {
  const Material m = materials[draw.material];
  const vec4 lit = m.base_color * texture(base_color_texture, slot_uv(m, SLOT_BASE_COLOR, uv0, uv1)) * vertex_color;
  if (m.surface.z >= 0.0 && lit.a < m.surface.z) discard;  // alphaMode MASK
  // Double-sided materials light their back faces from the back; the outline's hull keeps the
  // surface's outward normal.
  const vec3 n = outline ? normalize(normal_world)
                         : shading_normal(m, normal_texture, normalize(normal_world), tangent_world,
                                          gl_FrontFacing ? 1.0 : -1.0, uv0, uv1);
  const vec3 to_light = -light.direction_world.xyz;
  const vec3 to_eye = normalize(views.camera_position_world[gl_ViewIndex].xyz - position_world);

  const vec3 shade = m.shade_color.rgb * texture(shade_multiply_texture, slot_uv(m, SLOT_SHADE_MULTIPLY, uv0, uv1)).rgb;
  // In the shadow the ramp goes to the shade colour (MToon's colour for where the light does not
  // reach): the ramp is scaled by the light's visibility. The outline hull, outside the surface,
  // is not looked up.
  const float visibility = outline ? 1.0 : light_visibility(position_world, n);
  const float shading =
      linearstep(-1.0 + m.shading.y, 1.0 - m.shading.y, dot(n, to_light) + m.shading.x) * visibility;
  vec3 direct = mix(shade, lit.rgb, shading) * light.color.rgb;
  // Each punctual light through the same ramp (MToon's additional lights), its shadow (the one
  // shadowing spot's) scaling the ramp as the directional light's does.
  vec3 arriving_all = light.color.rgb;
  for (uint i = 0; i < light.punctual_count.x; ++i) {
    vec3 to_light_i;
    const vec3 arriving = punctual_light(i, position_world, to_light_i);
    if (arriving == vec3(0.0)) continue;  // outside its cone or range
    const float visibility_i = outline ? 1.0 : punctual_visibility(i, position_world, n, to_light_i);
    const float shading_i =
        linearstep(-1.0 + m.shading.y, 1.0 - m.shading.y, dot(n, to_light_i) + m.shading.x) * visibility_i;
    direct += mix(shade, lit.rgb, shading_i) * arriving;
    arriving_all += arriving;
  }
  const vec3 gi = lit.rgb * light.ambient.rgb;
  const vec3 lighting = direct + gi;

  vec3 rgb;
  if (outline) {
    rgb = m.outline.rgb * mix(vec3(1.0), lighting, m.outline.a);
  } else {
    const float fresnel = pow(clamp(1.0 - dot(n, to_eye) + m.shading.z, 0.0, 1.0), max(m.rim.a, 1e-3));
    const vec3 rim = m.rim.rgb * fresnel * mix(vec3(1.0), arriving_all + light.ambient.rgb, m.shading.w);
    rgb = lighting + rim + m.emissive.rgb * texture(emissive_texture, slot_uv(m, SLOT_EMISSIVE, uv0, uv1)).rgb;
  }
  color = vec4(rgb, m.outline_width.z > 0.5 ? lit.a : 1.0);
}
