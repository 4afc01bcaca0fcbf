// Meshing an implicit surface: naive surface nets (S. Gibson, "Constrained elastic surface
// nets", 1998; the dual-contouring family). One vertex per grid cell that the surface crosses,
// one quad per grid edge it crosses. Smoother than marching cubes at the same cell size and
// simple enough to own.
#pragma once

#include <functional>

#include "mesh.hpp"

namespace mesen::assets {

struct GridBox {
  glm::vec3 lo_m{0.0F};
  glm::vec3 hi_m{0.0F};
  float cell_m = 0.01F;
};

using DistanceFn = std::function<float(glm::vec3)>;

// The surface where distance(p) = 0 inside box (open where it leaves the box), with normals
// from the distance field's gradient and triangles wound counter-clockwise seen from outside.
TriangleSoup surface_nets(const DistanceFn& distance, const GridBox& box);

glm::vec3 gradient(const DistanceFn& distance, glm::vec3 p, float step_m);

}  // namespace mesen::assets
