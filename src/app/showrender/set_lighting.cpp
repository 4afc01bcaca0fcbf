#include "set_lighting.hpp"

#include <algorithm>

namespace mesen::app {

void light_the_set(const show::StudioSet& set, render::Scene& scene) {
  using Type = show::SetLightSource::Type;
  scene.light.color = glm::vec3(0.0f);
  // A shadow from the directional house light would lay the lighting rig across the backdrop;
  // the fill, hung in the rig, throws the avatars' and the furniture's shadows instead.
  scene.light.casts_shadows = false;
  bool have_directional = false;
  std::vector<const show::SetLight*> others;
  for (const show::SetLight& l : set.lights) {
    if (l.source.type != Type::directional) {
      others.push_back(&l);
      continue;
    }
    if (have_directional) continue;  // one directional light: the first
    have_directional = true;
    scene.light.direction_world = l.beam_world();
    scene.light.color = l.source.color * l.source.intensity * scene_units_per_lux;
  }
  std::stable_sort(others.begin(), others.end(),
                   [](const show::SetLight* a, const show::SetLight* b) { return a->source.intensity > b->source.intensity; });
  if (others.size() > render::max_punctual_lights) others.resize(render::max_punctual_lights);
  scene.punctual_lights.clear();
  for (const show::SetLight* l : others) {
    render::PunctualLight p;
    p.position_world = l->position_world();
    // Candela is lux at 1 m.
    p.color_at_1m = l->source.color * l->source.intensity * scene_units_per_lux;
    p.range_m = l->source.range_m;
    p.spot = l->source.type == Type::spot;
    p.beam_world = l->beam_world();
    p.inner_cone_rad = l->source.inner_cone_rad;
    p.outer_cone_rad = l->source.outer_cone_rad;
    p.casts_shadows = p.spot && l->source.node_name == shadow_light_node;
    scene.punctual_lights.push_back(p);
  }
}

}  // namespace mesen::app
