// XR_KHR_visibility_mask: the lens area of each eye as the spec's three kinds of mask, on the
// z = −1 plane of the view: triangles and loop counter-clockwise as the user sees them, inside the
// eye's field of view, the hidden and visible meshes tiling it exactly; the two-call idiom and the
// errors; and the mask-changed event at the scenario's time, with a new mask after it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "loader_client.hpp"
#include "scoped_env.hpp"

namespace mesen::simxr::test {
namespace {

const std::vector<const char*> mask_extensions{XR_MND_HEADLESS_EXTENSION_NAME, XR_KHR_VISIBILITY_MASK_EXTENSION_NAME};

PFN_xrGetVisibilityMaskKHR get_mask_function(XrInstance instance) {
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(instance, "xrGetVisibilityMaskKHR", &f), XR_SUCCESS);
  return reinterpret_cast<PFN_xrGetVisibilityMaskKHR>(f);
}

struct Mask {
  XrResult result = XR_ERROR_RUNTIME_FAILURE;
  std::vector<XrVector2f> vertices;
  std::vector<uint32_t> indices;
};

// Both calls of the two-call idiom.
Mask get_mask(const BegunSession& begun, uint32_t eye, XrVisibilityMaskTypeKHR type) {
  const auto get = get_mask_function(begun.instance());
  Mask mask;
  if (get == nullptr) return mask;
  XrVisibilityMaskKHR counts{XR_TYPE_VISIBILITY_MASK_KHR};
  mask.result = get(begun.handle(), XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, eye, type, &counts);
  if (mask.result != XR_SUCCESS) return mask;
  mask.vertices.resize(counts.vertexCountOutput);
  mask.indices.resize(counts.indexCountOutput);
  XrVisibilityMaskKHR filled{XR_TYPE_VISIBILITY_MASK_KHR};
  filled.vertexCapacityInput = counts.vertexCountOutput;
  filled.vertices = mask.vertices.data();
  filled.indexCapacityInput = counts.indexCountOutput;
  filled.indices = mask.indices.data();
  mask.result = get(begun.handle(), XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, eye, type, &filled);
  return mask;
}

double cross(const XrVector2f& a, const XrVector2f& b, const XrVector2f& c) {
  return (double{b.x} - a.x) * (double{c.y} - a.y) - (double{b.y} - a.y) * (double{c.x} - a.x);
}

// The total area of a triangle mesh, every triangle required counter-clockwise and indexed in range.
double mesh_area(const Mask& mask, const char* what) {
  EXPECT_EQ(mask.indices.size() % 3, 0u) << what;
  double area = 0.0;
  for (size_t i = 0; i + 2 < mask.indices.size(); i += 3) {
    for (size_t k = 0; k < 3; ++k) EXPECT_LT(mask.indices[i + k], mask.vertices.size()) << what;
    if (mask.indices[i] >= mask.vertices.size() || mask.indices[i + 1] >= mask.vertices.size() ||
        mask.indices[i + 2] >= mask.vertices.size())
      continue;
    const double twice = cross(mask.vertices[mask.indices[i]], mask.vertices[mask.indices[i + 1]],
                               mask.vertices[mask.indices[i + 2]]);
    EXPECT_GT(twice, 0.0) << what << ": triangle " << i / 3 << " is not counter-clockwise";
    area += twice / 2.0;
  }
  return area;
}

// The signed area of the loop (positive: counter-clockwise).
double loop_area(const Mask& loop) {
  double twice = 0.0;
  for (size_t i = 0; i < loop.indices.size(); ++i) {
    const XrVector2f& a = loop.vertices.at(loop.indices[i]);
    const XrVector2f& b = loop.vertices.at(loop.indices[(i + 1) % loop.indices.size()]);
    twice += double{a.x} * b.y - double{b.x} * a.y;
  }
  return twice / 2.0;
}

// The eye's field of view as xrLocateViews gives it, as a rectangle of tangents.
struct TangentRect {
  double left, right, down, up;
  double area() const { return (right - left) * (up - down); }
  bool contains(const XrVector2f& p) const {
    constexpr double eps = 1e-5;
    return p.x >= left - eps && p.x <= right + eps && p.y >= down - eps && p.y <= up + eps;
  }
};

TangentRect eye_rect(const BegunSession& begun, uint32_t eye) {
  const XrSpace view = reference_space(begun.handle(), XR_REFERENCE_SPACE_TYPE_VIEW);
  std::vector<XrView> views;
  EXPECT_EQ(locate_views(begun.handle(), view, 1, views), XR_SUCCESS);
  if (views.size() <= eye) return {};
  const XrFovf& f = views[eye].fov;
  return {std::tan(f.angleLeft), std::tan(f.angleRight), std::tan(f.angleDown), std::tan(f.angleUp)};
}

TEST(SimxrVisibilityMask, NeedsItsExtension) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(client.instance, "xrGetVisibilityMaskKHR", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
}

TEST(SimxrVisibilityMask, TwoCallIdiomAndTheSpecErrors) {
  const BegunSession begun(mask_extensions);
  ASSERT_TRUE(begun.ok());
  const auto get = get_mask_function(begun.instance());
  ASSERT_NE(get, nullptr);
  const XrSession s = begun.handle();
  constexpr auto stereo = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  constexpr auto hidden = XR_VISIBILITY_MASK_TYPE_HIDDEN_TRIANGLE_MESH_KHR;
  XrVisibilityMaskKHR mask{XR_TYPE_VISIBILITY_MASK_KHR};
  ASSERT_EQ(get(s, stereo, 0, hidden, &mask), XR_SUCCESS);
  EXPECT_GT(mask.vertexCountOutput, 0u);
  EXPECT_GT(mask.indexCountOutput, 0u);
  // One capacity 0 is a count request for both, whatever the other says.
  std::vector<XrVector2f> vertices(mask.vertexCountOutput);
  XrVisibilityMaskKHR half{XR_TYPE_VISIBILITY_MASK_KHR};
  half.vertexCapacityInput = mask.vertexCountOutput;
  half.vertices = vertices.data();
  EXPECT_EQ(get(s, stereo, 0, hidden, &half), XR_SUCCESS);
  EXPECT_EQ(half.indexCountOutput, mask.indexCountOutput);
  // Too small.
  std::vector<uint32_t> indices(mask.indexCountOutput - 1);
  half.indexCapacityInput = static_cast<uint32_t>(indices.size());
  half.indices = indices.data();
  EXPECT_EQ(get(s, stereo, 0, hidden, &half), XR_ERROR_SIZE_INSUFFICIENT);
  EXPECT_EQ(half.indexCountOutput, mask.indexCountOutput);
  // The wrong view configuration, view, mask type or struct.
  EXPECT_EQ(get(s, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO, 0, hidden, &mask),
            XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);
  EXPECT_EQ(get(s, stereo, 2, hidden, &mask), XR_ERROR_VALIDATION_FAILURE);
  EXPECT_EQ(get(s, stereo, 0, static_cast<XrVisibilityMaskTypeKHR>(0), &mask), XR_ERROR_VALIDATION_FAILURE);
  XrVisibilityMaskKHR wrong{XR_TYPE_VIEW};
  EXPECT_EQ(get(s, stereo, 0, hidden, &wrong), XR_ERROR_VALIDATION_FAILURE);
}

TEST(SimxrVisibilityMask, MeshesTileEachEyesViewCounterClockwise) {
  const BegunSession begun(mask_extensions);
  ASSERT_TRUE(begun.ok());
  for (uint32_t eye = 0; eye < 2; ++eye) {
    const TangentRect rect = eye_rect(begun, eye);
    const Mask hidden = get_mask(begun, eye, XR_VISIBILITY_MASK_TYPE_HIDDEN_TRIANGLE_MESH_KHR);
    const Mask visible = get_mask(begun, eye, XR_VISIBILITY_MASK_TYPE_VISIBLE_TRIANGLE_MESH_KHR);
    const Mask loop = get_mask(begun, eye, XR_VISIBILITY_MASK_TYPE_LINE_LOOP_KHR);
    ASSERT_EQ(hidden.result, XR_SUCCESS);
    ASSERT_EQ(visible.result, XR_SUCCESS);
    ASSERT_EQ(loop.result, XR_SUCCESS);
    for (const Mask* m : {&hidden, &visible, &loop})
      for (const XrVector2f& v : m->vertices) EXPECT_TRUE(rect.contains(v)) << "eye " << eye << ": " << v.x << "," << v.y;
    const double hidden_area = mesh_area(hidden, "hidden");
    const double visible_area = mesh_area(visible, "visible");
    // Together they cover the view exactly; the lens shows most of it, not all.
    EXPECT_NEAR(hidden_area + visible_area, rect.area(), 1e-4 * rect.area()) << "eye " << eye;
    EXPECT_GT(visible_area, 0.7 * rect.area());
    EXPECT_LT(visible_area, 0.95 * rect.area());
    // The loop is the visible mesh's outline, counter-clockwise, around the view's centre.
    EXPECT_NEAR(loop_area(loop), visible_area, 1e-4 * rect.area());
    ASSERT_GE(loop.indices.size(), 8u);
    // Its corners are hidden: the point nearest a corner stays well inside it.
    for (const XrVector2f& v : loop.vertices)
      EXPECT_FALSE(std::abs(v.x) > 0.9 * rect.right && std::abs(v.y) > 0.9 * rect.up) << v.x << "," << v.y;
  }
}

TEST(SimxrVisibilityMask, ChangesAtTheScenarioTimeWithAnEventPerEye) {
  ScopedScenario scenario("[session]\nvisibility_mask_change_at_s = 0.5\n");
  const BegunSession begun(mask_extensions);
  ASSERT_TRUE(begun.ok());
  const double before = mesh_area(get_mask(begun, 0, XR_VISIBILITY_MASK_TYPE_VISIBLE_TRIANGLE_MESH_KHR), "before");
  std::vector<uint32_t> changed_views;
  int frame_changed = -1;
  for (int frame = 0; frame < 90 && changed_views.empty(); ++frame) {
    ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS);
    XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
    while (xrPollEvent(begun.instance(), &event) == XR_SUCCESS) {
      if (event.type == XR_TYPE_EVENT_DATA_VISIBILITY_MASK_CHANGED_KHR) {
        const auto& changed = reinterpret_cast<const XrEventDataVisibilityMaskChangedKHR&>(event);
        EXPECT_EQ(changed.session, begun.handle());
        EXPECT_EQ(changed.viewConfigurationType, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO);
        changed_views.push_back(changed.viewIndex);
        frame_changed = frame;
      }
      event = {XR_TYPE_EVENT_DATA_BUFFER};
    }
  }
  EXPECT_EQ(changed_views, (std::vector<uint32_t>{0, 1}));
  // The first frame displayed at or after 0.5 s at 90 Hz: frame k is displayed at (k + 1) periods.
  constexpr int64_t period_ns = 1'000'000'000 / 90;
  int expected_frame = 0;
  while ((expected_frame + 1) * period_ns < 500'000'000) ++expected_frame;
  EXPECT_EQ(frame_changed, expected_frame);
  const double after = mesh_area(get_mask(begun, 0, XR_VISIBILITY_MASK_TYPE_VISIBLE_TRIANGLE_MESH_KHR), "after");
  EXPECT_NEAR(after / before, 0.81, 1e-3);  // the visible area scaled by 0.9 in each direction
}

}  // namespace
}  // namespace mesen::simxr::test
