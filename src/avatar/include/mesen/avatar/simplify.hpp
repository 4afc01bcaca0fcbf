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
  // The largest distance the coarse surface may move from the original in the bind pose, in the
  // mesh frame's metres: the root of the sum of squares of the distances from a vertex's place to
  // the planes of the original triangles it gathered (so at least the largest of them). A pose
  // can add as much again where joints bend (below).
  float max_error_m = 0.003f;
  // Edges only where a bend keeps them straight: between two vertices whose skin weights differ
  // (L1, 0 … 2) by at most max_weight_difference, and short enough that a joint bending between
  // them up to 130° moves the edge's middle at most max_error_m off its ends' line. False: by
  // positions alone (what a skinned mesh must not be simplified by; the tests compare).
  bool follow_skin_weights = true;
  float max_weight_difference = 0.25f;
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
