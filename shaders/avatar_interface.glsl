// What avatar.vert, mtoon.frag, pbr.frag and caster.frag share: the per-frame set (light,
// materials, the pass's views, the shadow map) and the per-draw push constants; the frame's joint
// matrices, active morphs and skinned vertices are skin.comp's (the vertex shader reads the
// skinned vertices as vertex streams). The including shader enables GL_EXT_multiview (views.glsl).
// Mirrored on the CPU by src/render/avatar_pipeline.hpp (std430 / std140 layouts).

#define VIEWS_BINDING 4
#include "views.glsl"

#define SHADOW_BINDING 5
#include "light.glsl"

struct Material {
  vec4 base_color;     // linear RGBA (after expressions' colour binds)
  vec4 shade_color;    // rgb: MToon shade colour
  vec4 emissive;       // rgb, linear
  vec4 rim;            // rgb: parametric rim colour; a: fresnel power
  vec4 outline;        // rgb: outline colour; a: outline lighting mix
  vec4 shading;        // x: shading shift, y: shading toony, z: rim lift, w: rim lighting mix
  vec4 surface;        // x: metallic, y: roughness, z: alpha cutoff (< 0: no mask), w: 1 = unlit
  vec4 outline_width;  // x: width (metres, or a share of the screen height), y: mode (0 none, 1 world,
                       // 2 screen), z: 1 = alphaMode BLEND (else the output is opaque)
  vec4 uv_rows[10];    // per texture slot, KHR_texture_transform's two rows; rows[2 slot].w: 1 = TEXCOORD_1
  vec4 normal_map;     // x: normalTexture.scale, y: 1 = has a normal map
};

// The texture slots of the material set, in uv_rows' order.
#define SLOT_BASE_COLOR 0
#define SLOT_SHADE_MULTIPLY 1
#define SLOT_METALLIC_ROUGHNESS 2
#define SLOT_EMISSIVE 3
#define SLOT_NORMAL 4

// Where a slot's texture is read: its UV set through its transform.
vec2 slot_uv(Material m, int slot, vec2 uv0, vec2 uv1) {
  const vec4 r0 = m.uv_rows[2 * slot], r1 = m.uv_rows[2 * slot + 1];
  const vec3 uv = vec3(r0.w > 0.5 ? uv1 : uv0, 1.0);
  return vec2(dot(r0.xyz, uv), dot(r1.xyz, uv));
}
layout(std430, set = 0, binding = 3) readonly buffer Materials { Material materials[]; };

layout(push_constant) uniform Draw {
  uint material;      // into materials
  uint light_count;   // the punctual lights that reach this draw (light_cull.hpp) …
  uint light_list;    // … as 4-bit indices into light.punctual, the first in the low bits
} draw;

LightList draw_lights() { return LightList(draw.light_count, draw.light_list); }

// The shading normal: the surface's own (unit length) bent by the material's tangent-space
// normal map (glTF 2.0 §3.9.3: x and y scaled by normalTexture.scale; called only by the pipeline
// variants that have one, material_features.glsl), then
// times facing (−1 on a back face: the whole tangent frame turns with it, as Khronos' sample
// viewer does). tangent_world: xyz the tangent, w the handedness.
vec3 shading_normal(Material m, sampler2D normal_texture, vec3 n, vec4 tangent_world, float facing, vec2 uv0, vec2 uv1) {
  const vec3 t = normalize(tangent_world.xyz - n * dot(n, tangent_world.xyz));
  const vec3 b = cross(n, t) * tangent_world.w;
  vec3 ts = texture(normal_texture, slot_uv(m, SLOT_NORMAL, uv0, uv1)).xyz * 2.0 - 1.0;
  ts.xy *= m.normal_map.x;
  return normalize(mat3(t, b, n) * ts) * facing;
}
