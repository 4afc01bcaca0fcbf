// A coarser triangle list over a primitive's own vertices, for drawing an avatar where it is
// small on screen (a level of detail). Half-edge collapses by quadric error (Garland & Heckbert,
// "Surface simplification using quadric error metrics", 1997), restricted so that the coarse
// surface bends as the original does and looks as it does:
// - a vertex collapses only onto a neighbour whose skin weights are nearly its own: a triangle
//   reaching across a bending joint (hip to ankle on a straight leg) would cut the joint's corner
//   when it bends, as Debian's meshoptimizer 0.18, which knows positions only, did (docs/decisions);
// - never off the primitive's border or a seam (vertices sharing a position), so primitives
//   still meet without cracks and UV and normal seams stay where they were;
// - never folding a triangle over, and never moving a vertex's texture coordinate or normal
//   much at the point where it was.
// No new vertices: the coarse list indexes the same vertex buffer, so one skinning and morphing
// pass serves every level. Primitives with morph targets are left as they are (a blink's or a
// mouth's shape lives in their deltas).
#pragma once

#include <cstdint>
#include <vector>

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

struct SimplifyLimits {
  // The largest distance the coarse surface may move from the original, in the mesh frame's
  // metres: the root of the sum of squares of the distances from a vertex's place to the planes
  // of the original triangles it gathered (so at least the largest of them).
  float max_error_m = 0.004f;
  // The largest L1 distance between the skin weights (0 … 2) of two vertices the coarse surface
  // joins by an edge: on a test tube whose weights change over 20 cm, 0.125 keeps the coarse
  // surface bent 90° within 1 mm of the bent original, 0.25 lets it cut the corner by 11 mm.
  float max_weight_difference = 0.125f;
  // The largest change of TEXCOORD_0 (UV units) and of the normal (cosine of the angle) at a
  // removed vertex's place.
  float max_uv_error = 1.0f / 512.0f;
  float min_normal_cos = 0.9f;
};

// The triangles (three indices each) of a coarser surface for prim, within limits; the
// primitive's own list (or 0, 1, 2, … where it has none) when it is not triangles, has morph
// targets, or nothing can be collapsed.
std::vector<std::uint32_t> simplified_indices(const Primitive& prim, const SimplifyLimits& limits = {});

}  // namespace mesen::avatar
