// XR_KHR_visibility_mask: what of each eye's view the lens shows. The simulated lens is Vive-like:
// the visible area is a superellipse inscribed in the view's field of view (its edges touch the
// middle of each side; the corners are hidden), as three meshes of the spec's kinds on the z = −1
// plane of the view (x, y are tangents of the angles), every triangle and the loop counter-
// clockwise as the user sees them. After the scenario's visibility_mask_change_at_s the visible
// area is 0.9 of that, as if the headset had been refitted.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "api.hpp"
#include "eye_fov.hpp"
#include "input.hpp"

namespace mesen::simxr {
namespace {

constexpr int boundary_points = 64;       // a multiple of 8: the corner directions are among them
constexpr double superellipse_power = 3.0;  // 2 is an ellipse; larger is squarer
constexpr double refitted_scale = 0.9;

struct Mesh {
  std::vector<XrVector2f> vertices;
  std::vector<uint32_t> indices;
};

// The view's rectangle of tangents, and a map from [−1, 1]² onto it.
struct TangentRect {
  double centre_x, centre_y, half_x, half_y;
  XrVector2f at(double u, double v) const {
    return {static_cast<float>(centre_x + u * half_x), static_cast<float>(centre_y + v * half_y)};
  }
};

TangentRect tangent_rect(const XrFovf& fov) {
  const double left = std::tan(fov.angleLeft), right = std::tan(fov.angleRight);
  const double down = std::tan(fov.angleDown), up = std::tan(fov.angleUp);
  return {(left + right) / 2, (down + up) / 2, (right - left) / 2, (up - down) / 2};
}

// The visible boundary in [−1, 1]², counter-clockwise from +u.
std::vector<std::pair<double, double>> boundary(double scale) {
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < boundary_points; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / boundary_points;
    const double c = std::cos(theta), s = std::sin(theta);
    points.emplace_back(scale * std::copysign(std::pow(std::abs(c), 2.0 / superellipse_power), c),
                        scale * std::copysign(std::pow(std::abs(s), 2.0 / superellipse_power), s));
  }
  return points;
}

Mesh make_mask(XrVisibilityMaskTypeKHR type, const XrFovf& fov, double scale) {
  const TangentRect rect = tangent_rect(fov);
  const auto inner = boundary(scale);
  const auto n = static_cast<uint32_t>(inner.size());
  Mesh mesh;
  if (type == XR_VISIBILITY_MASK_TYPE_LINE_LOOP_KHR) {
    for (uint32_t i = 0; i < n; ++i) {
      mesh.vertices.push_back(rect.at(inner[i].first, inner[i].second));
      mesh.indices.push_back(i);
    }
  } else if (type == XR_VISIBILITY_MASK_TYPE_VISIBLE_TRIANGLE_MESH_KHR) {
    // A fan about the centre.
    mesh.vertices.push_back(rect.at(0.0, 0.0));
    for (const auto& [u, v] : inner) mesh.vertices.push_back(rect.at(u, v));
    for (uint32_t i = 0; i < n; ++i) mesh.indices.insert(mesh.indices.end(), {0, 1 + i, 1 + (i + 1) % n});
  } else {
    // Between the boundary and the rectangle: each boundary point pushed out along its ray to the
    // rectangle's edge (the corners are such rays), a quad per step; where the boundary touches
    // the edge the quad is one triangle (no triangles of zero area).
    std::vector<bool> on_edge;
    for (const auto& [u, v] : inner) {
      const double reach = std::max(std::abs(u), std::abs(v));
      mesh.vertices.push_back(rect.at(u, v));
      mesh.vertices.push_back(rect.at(u / reach, v / reach));
      on_edge.push_back(reach >= 1.0 - 1e-9);
    }
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t next = (i + 1) % n;
      const uint32_t in0 = 2 * i, out0 = 2 * i + 1, in1 = 2 * next, out1 = in1 + 1;
      if (!on_edge[i]) mesh.indices.insert(mesh.indices.end(), {in0, out0, out1});
      if (!on_edge[next]) mesh.indices.insert(mesh.indices.end(), {in0, out1, in1});
    }
  }
  return mesh;
}

bool is_known_mask_type(XrVisibilityMaskTypeKHR t) {
  return t == XR_VISIBILITY_MASK_TYPE_HIDDEN_TRIANGLE_MESH_KHR || t == XR_VISIBILITY_MASK_TYPE_VISIBLE_TRIANGLE_MESH_KHR ||
         t == XR_VISIBILITY_MASK_TYPE_LINE_LOOP_KHR;
}

}  // namespace

XrResult get_visibility_mask(XrSession session, XrViewConfigurationType view_configuration, uint32_t view_index,
                             XrVisibilityMaskTypeKHR type, XrVisibilityMaskKHR* mask) {
  std::lock_guard lock(registry().mutex);
  if (const XrResult r = check_session(session); r != XR_SUCCESS) return r;
  if (mask == nullptr || mask->type != XR_TYPE_VISIBILITY_MASK_KHR || !is_known_mask_type(type))
    return XR_ERROR_VALIDATION_FAILURE;
  if (view_configuration != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  if (view_index >= 2) return XR_ERROR_VALIDATION_FAILURE;
  const Mesh mesh = make_mask(type, eye_fov(session->instance->scenario),
                              session->visibility_mask_changed ? refitted_scale : 1.0);
  mask->vertexCountOutput = static_cast<uint32_t>(mesh.vertices.size());
  mask->indexCountOutput = static_cast<uint32_t>(mesh.indices.size());
  // Two-call idiom over two buffers: either capacity 0 asks for both counts.
  if (mask->vertexCapacityInput == 0 || mask->indexCapacityInput == 0) return XR_SUCCESS;
  if (mask->vertices == nullptr || mask->indices == nullptr) return XR_ERROR_VALIDATION_FAILURE;
  if (mask->vertexCapacityInput < mesh.vertices.size() || mask->indexCapacityInput < mesh.indices.size())
    return XR_ERROR_SIZE_INSUFFICIENT;
  std::copy(mesh.vertices.begin(), mesh.vertices.end(), mask->vertices);
  std::copy(mesh.indices.begin(), mesh.indices.end(), mask->indices);
  return XR_SUCCESS;
}

void change_visibility_mask_if_due(XrSession_T& session, double t_s) {
  const auto& at_s = session.instance->scenario.visibility_mask_change_at_s;
  if (!at_s || session.visibility_mask_changed || t_s < *at_s ||
      !extension_on(*session.instance, XR_KHR_VISIBILITY_MASK_EXTENSION_NAME))
    return;
  session.visibility_mask_changed = true;
  for (uint32_t eye = 0; eye < 2; ++eye)
    push_event(*session.instance,
               XrEventDataVisibilityMaskChangedKHR{XR_TYPE_EVENT_DATA_VISIBILITY_MASK_CHANGED_KHR, nullptr, &session,
                                                   XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, eye});
}

}  // namespace mesen::simxr
