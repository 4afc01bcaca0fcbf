// What an avatar's wearer sees of it from inside its head (VRM's firstPerson): a node annotated
// thirdPersonOnly is hidden from the wearer's eyes, both and firstPersonOnly are shown; an
// automatic one is hidden when most of a primitive's vertices follow the head (their strongest
// joint is the head bone or below it: hair, eyes, the face). VRM's auto splits meshes triangle by
// triangle; this decides per primitive, which the bundled avatars and VRoid's (head, hair and
// body apart) are made for.
#pragma once

#include "mesen/avatar/model.hpp"

namespace mesen::avatar {

// True when node's primitive prim is hidden from the wearer's own eyes.
bool hidden_in_first_person(const AvatarModel& model, int node, const Primitive& prim);
// True when the primitive is drawn only for the wearer (firstPersonOnly).
bool only_in_first_person(const AvatarModel& model, int node);

}  // namespace mesen::avatar
