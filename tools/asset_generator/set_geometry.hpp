// Low-poly building blocks for the studio set: boxes, cylinders, curved wall panels, all with
// flat or cylindrical normals, added into a primitive (one primitive per material).
#pragma once

#include "mesh.hpp"

namespace mesen::assets {

// An axis-aligned box turned yaw_rad about +y round its centre.
void add_box(Primitive& prim, glm::vec3 center_m, glm::vec3 half_m, float yaw_rad = 0.0F);
// A closed upright cylinder standing on base_center_m.
void add_cylinder(Primitive& prim, glm::vec3 base_center_m, float radius_m, float height_m, int segments);
// An upright panel on a circle about center_m (radius_m), from angle a0 to a1 (radians about +y,
// 0 = +z), y0..y1 high and thickness_m deep, its face toward the circle's centre.
void add_arc_wall(Primitive& prim, glm::vec3 center_m, float radius_m, float a0_rad, float a1_rad, float y0_m, float y1_m,
                  float thickness_m, int segments);

}  // namespace mesen::assets
