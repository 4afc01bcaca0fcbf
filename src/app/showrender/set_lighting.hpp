// The set's KHR_lights_punctual lights as the renderer's lights: candela and lux in, the
// renderer's linear colours out, through one exposure for the whole picture.
#pragma once

#include "mesen/render/scene.hpp"
#include "mesen/show/studio_set.hpp"

namespace mesen::app {

// The picture's exposure: what a white Lambert surface shows per lux falling on it. 1/140: the
// bundled set's key lights (900 cd from about 3.6 m, some 70 lux on a face) light a face to
// half of white, the fill (450 cd, some 40 lux) and the ambient add about half as much again.
inline constexpr float scene_units_per_lux = 1.0f / 140.0f;

// The set's light that casts its shadows, by node name (assets/set/README.md): the front fill,
// the one spot that reaches both seats, the table and the floor round them.
inline constexpr const char* shadow_light_node = "fill_light";

// Fills scene.light with the set's first directional light and scene.punctual_lights with its
// spots and point lights; past render::max_punctual_lights the brightest are kept. The spot
// named shadow_light_node casts the shadows, and nothing else does (without that spot there are
// none). A set without a directional light leaves scene.light dark.
void light_the_set(const show::StudioSet& set, render::Scene& scene);

}  // namespace mesen::app
