// Which of a material's textures and modes a pipeline variant has (mirrored by
// src/render/avatar_pipeline.hpp's MaterialFeature): a specialization constant, so a variant
// without a texture reads no texture at all (its factor alone, as glTF's default white texture
// would give) and an opaque variant has no discard, which lets the rasteriser test depth before
// shading. A CPU rasteriser (llvmpipe) pays for every texture read and every branch.

layout(constant_id = 2) const uint material_features = 0xFFFFFFFFu;

const bool has_base_color_texture = (material_features & 1u) != 0u;
const bool has_shade_multiply_texture = (material_features & 2u) != 0u;
const bool has_metallic_roughness_texture = (material_features & 4u) != 0u;
const bool has_emissive_texture = (material_features & 8u) != 0u;
const bool has_normal_texture = (material_features & 16u) != 0u;
const bool alpha_masked = (material_features & 32u) != 0u;
const bool unlit = (material_features & 64u) != 0u;

// A slot's texture at uv, or white where the variant has none.
#define MATERIAL_TEXTURE(present, sampler, uv) ((present) ? texture(sampler, uv) : vec4(1.0))
