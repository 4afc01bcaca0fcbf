#version 450
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The shadow pass of alphaMode MASK materials (glTF 2.0 §3.9.4): a texel whose alpha is under
// the cutoff casts no shadow, as it draws nothing. Depth only: no colour out.

#include "avatar_interface.glsl"

layout(set = 2, binding = 0) uniform sampler2D base_color_texture;

layout(location = 2) in vec2 uv0;
layout(location = 3) in vec4 vertex_color;
layout(location = 4) in vec2 uv1;

void main() {
  const Material m = materials[draw.material];
  const float alpha = m.base_color.a * texture(base_color_texture, slot_uv(m, SLOT_BASE_COLOR, uv0, uv1)).a * vertex_color.a;
  if (alpha < m.surface.z) discard;
}
