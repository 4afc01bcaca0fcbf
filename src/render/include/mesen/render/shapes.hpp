// Simple meshes for tests, debugging and placeholders: flat-shaded boxes and planes.
#pragma once

#include "mesen/render/scene.hpp"

namespace mesen::render {

// A box centred on the origin, size_m along each axis, 24 vertices with outward face normals.
Mesh make_box(const glm::vec3& size_m);
// A square in the XZ plane centred on the origin, facing +Y.
Mesh make_ground_plane(float size_m);

}  // namespace mesen::render
