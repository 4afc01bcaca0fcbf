// Skin weights for the meshed body: each vertex follows the bones of the parts it is near,
// weighted by its distance to each bone's segment.
#pragma once

#include "body.hpp"
#include "mesh.hpp"
#include "skeleton.hpp"

namespace mesen::assets {

// Up to four joints, weights summing to 1, strongest first.
Influences skin_influences(const Body& body, const Skeleton& sk, glm::vec3 p_m);

// One joint with weight 1 (eyes, eyelids, mouth: rigid on their bone).
Influences rigid_influence(int joint);

}  // namespace mesen::assets
