// Grouping views into passes (render_passes.hpp).
#include "render_passes.hpp"

#include <stdexcept>
#include <string>

namespace mesen::render {

std::vector<RenderPassViews> group_into_passes(std::span<const ViewTarget> views) {
  std::vector<RenderPassViews> passes;
  std::vector<uint32_t> filled;  // per pass: a bit per layer given a view
  for (size_t i = 0; i < views.size(); ++i) {
    const ViewTarget& vt = views[i];
    const std::string name = "Renderer::render: view " + std::to_string(i);
    if (vt.target == nullptr) throw std::invalid_argument(name + " has no target");
    const uint32_t layers = vt.target->desc().layers;
    if (layers == 1) {
      passes.push_back({vt.target, {vt.view, View{}}, 1});
      filled.push_back(1);
      continue;
    }
    const uint32_t layer = vt.view.target_layer;
    if (layer >= layers)
      throw std::invalid_argument(name + " names layer " + std::to_string(layer) + " of a target with " +
                                  std::to_string(layers));
    size_t p = 0;
    while (p < passes.size() && passes[p].target != vt.target) ++p;
    if (p == passes.size()) {
      passes.push_back({vt.target, {}, layers});
      filled.push_back(0);
    }
    if (filled[p] & (1u << layer))
      throw std::invalid_argument(name + " names layer " + std::to_string(layer) + ", which another view has");
    passes[p].views[layer] = vt.view;
    filled[p] |= 1u << layer;
  }
  for (size_t p = 0; p < passes.size(); ++p)
    if (filled[p] != (1u << passes[p].view_count) - 1u)
      throw std::invalid_argument("Renderer::render: a stereo target has a view for layer " +
                                  std::string(filled[p] & 1u ? "0" : "1") + " only; it needs one for each");
  return passes;
}

std::vector<RenderPassViews> split_into_layers(std::span<const RenderPassViews> passes) {
  std::vector<RenderPassViews> split;
  for (const RenderPassViews& p : passes) {
    if (p.view_count == 1) {
      split.push_back(p);
      continue;
    }
    for (uint32_t layer = 0; layer < p.view_count; ++layer)
      split.push_back({p.target, {p.views[layer], View{}}, 1, int(layer)});
  }
  return split;
}

}  // namespace mesen::render
