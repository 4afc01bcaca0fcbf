// The face's separate meshes: eyeballs that the eye bones turn, eyelids and brows whose morph
// targets blink and knit, and a mouth whose morph targets make the five visemes (and a smile, a
// frown and a grimace).
#pragma once

#include "body.hpp"
#include "mesh.hpp"
#include "skeleton.hpp"

namespace mesen::assets {

// Morph target order of the two face meshes (the VRM expressions bind these indices).
enum class LidTarget : int { blink, blink_left, blink_right, brows_up, brows_angry, brows_sad, count };
enum class MouthTarget : int { aa, ih, ou, ee, oh, smile, frown, grimace, count };

// Both eyeballs: white, iris, pupil and a catch-light, each eye rigid on its eye bone.
Mesh make_eyes(const Landmarks& lm, const Skeleton& sk);
// Upper lids with lash lines (they close), lower lids, brows; rigid on the head.
Mesh make_eyelids(const Landmarks& lm, const Skeleton& sk, const Body& body);
// The mouth and its upper teeth, lying on the face below the nose; rigid on the head.
Mesh make_mouth(const Landmarks& lm, const Skeleton& sk, const Body& body);

// Where the ray along −z at (x, y) first meets the body's surface, starting at z_from_m.
float surface_z_m(const Body& body, float x_m, float y_m, float z_from_m);

}  // namespace mesen::assets
