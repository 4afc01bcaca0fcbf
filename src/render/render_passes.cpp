// Grouping views into passes (render_passes.hpp).
#include "render_passes.hpp"

#include <stdexcept>
#include <string>

namespace mesen::render {

void group_into_passes(std::span<const ViewTarget> views, bool layer_by_layer, std::vector<RenderPassViews>& passes) {
  passes.clear();
  for (size_t i = 0; i < views.size(); ++i) {
    const ViewTarget& vt = views[i];
    // Built only for an error: a frame builds no strings.
    auto name = [i] { return "Renderer::render: view " + std::to_string(i); };
    if (vt.target == nullptr) throw std::invalid_argument(name() + " has no target");
    const uint32_t layers = vt.target->desc().layers;
    if (layers == 1) {
      passes.push_back({vt.target, {vt.view, View{}}, 1, -1, 1});
      continue;
    }
    const uint32_t layer = vt.view.target_layer;
    if (layer >= layers)
      throw std::invalid_argument(name() + " names layer " + std::to_string(layer) + " of a target with " +
                                  std::to_string(layers));
    size_t p = 0;
    while (p < passes.size() && passes[p].target != vt.target) ++p;
    if (p == passes.size()) passes.push_back({vt.target, {}, layers, -1, 0});
    if (passes[p].filled & (1u << layer))
      throw std::invalid_argument(name() + " names layer " + std::to_string(layer) + ", which another view has");
    passes[p].views[layer] = vt.view;
    passes[p].filled |= 1u << layer;
  }
  for (const RenderPassViews& pass : passes)
    if (pass.filled != (1u << pass.view_count) - 1u)
      throw std::invalid_argument("Renderer::render: a stereo target has a view for layer " +
                                  std::string(pass.filled & 1u ? "0" : "1") + " only; it needs one for each");
  if (!layer_by_layer) return;
  // Each stereo pass becomes one pass per layer, in place (from the back, so indices hold).
  for (size_t p = passes.size(); p-- > 0;) {
    if (passes[p].view_count == 1) continue;
    const RenderPassViews stereo = passes[p];
    passes[p] = {stereo.target, {stereo.views[0], View{}}, 1, 0, 1};
    passes.insert(passes.begin() + std::ptrdiff_t(p) + 1, {stereo.target, {stereo.views[1], View{}}, 1, 1, 1});
  }
}

}  // namespace mesen::render
