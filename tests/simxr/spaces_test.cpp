// Reference spaces of the default scenario's still headset: the head 1.2 m above the stage
// origin (a seated person), LOCAL at the head, eyes 63 mm apart; expected poses worked out by
// hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "loader_client.hpp"

namespace mesen::simxr::test {
namespace {

// A headless session, not begun (spaces need no frame loop); the spaces a test makes are destroyed
// after it, each destruction checked, while the session still stands.
struct SimxrSpaces : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(client.create_result, XR_SUCCESS);
    ASSERT_EQ(session.create_result, XR_SUCCESS);
  }
  void TearDown() override {
    for (XrSpace s : made) EXPECT_EQ(xrDestroySpace(s), XR_SUCCESS);
  }
  XrSpace make(XrReferenceSpaceType type, const XrPosef& ref_from_space = {{0, 0, 0, 1}, {0, 0, 0}}) {
    const XrSpace space = reference_space(session.session, type, ref_from_space);
    if (space != XR_NULL_HANDLE) made.push_back(space);
    return space;
  }

  Client client;
  Session session{client};
  std::vector<XrSpace> made;
};

constexpr float tolerance = 1e-5f;
constexpr XrTime some_time = 1'000'000'000;

TEST_F(SimxrSpaces, ViewLocalAndStageAreOffered) {
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateReferenceSpaces(session.session, 0, &count, nullptr), XR_SUCCESS);
  std::vector<XrReferenceSpaceType> types(count);
  ASSERT_EQ(xrEnumerateReferenceSpaces(session.session, count, &count, types.data()), XR_SUCCESS);
  EXPECT_EQ(types, (std::vector{XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL,
                                XR_REFERENCE_SPACE_TYPE_STAGE}));
  XrExtent2Df bounds{};
  ASSERT_EQ(xrGetReferenceSpaceBoundsRect(session.session, XR_REFERENCE_SPACE_TYPE_STAGE, &bounds), XR_SUCCESS);
  EXPECT_FLOAT_EQ(bounds.width, 3.0f);
  EXPECT_FLOAT_EQ(bounds.height, 3.0f);
  EXPECT_EQ(xrGetReferenceSpaceBoundsRect(session.session, XR_REFERENCE_SPACE_TYPE_LOCAL, &bounds),
            XR_SPACE_BOUNDS_UNAVAILABLE);
}

TEST_F(SimxrSpaces, HeadStandsStill1200mmAboveTheStage) {
  const XrSpace view = make(XR_REFERENCE_SPACE_TYPE_VIEW);
  const XrSpace local = make(XR_REFERENCE_SPACE_TYPE_LOCAL);
  const XrSpace stage = make(XR_REFERENCE_SPACE_TYPE_STAGE);

  XrSpaceVelocity velocity{XR_TYPE_SPACE_VELOCITY};
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION, &velocity};
  ASSERT_EQ(xrLocateSpace(view, stage, some_time, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.x, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.position.y, 1.2f, tolerance);
  EXPECT_NEAR(location.pose.position.z, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.orientation.w, 1.0f, tolerance);
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_TRACKED_BIT);
  EXPECT_TRUE(velocity.velocityFlags & XR_SPACE_VELOCITY_LINEAR_VALID_BIT);
  EXPECT_FLOAT_EQ(velocity.linearVelocity.y, 0.0f);

  ASSERT_EQ(xrLocateSpace(view, local, some_time, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.y, 0.0f, tolerance);
  ASSERT_EQ(xrLocateSpace(stage, view, some_time, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.y, -1.2f, tolerance);
  EXPECT_EQ(xrLocateSpace(view, stage, 0, &location), XR_ERROR_TIME_INVALID);
}

TEST_F(SimxrSpaces, OffsetInReferenceSpaceComposes) {
  // local_from_space: 1 m along +x, turned +90° about +y.
  const float h = std::sqrt(0.5f);
  const XrSpace turned = make(XR_REFERENCE_SPACE_TYPE_LOCAL, {{0, h, 0, h}, {1, 0, 0}});
  const XrSpace view = make(XR_REFERENCE_SPACE_TYPE_VIEW);
  // space_from_view = inverse(local_from_space) · local_from_view, local_from_view = identity:
  // rotating −(1,0,0) by −90° about y gives (0, 0, −1).
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(view, turned, some_time, &location), XR_SUCCESS);
  EXPECT_NEAR(location.pose.position.x, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.position.y, 0.0f, tolerance);
  EXPECT_NEAR(location.pose.position.z, -1.0f, tolerance);
  EXPECT_NEAR(location.pose.orientation.y, -h, tolerance);
  EXPECT_NEAR(location.pose.orientation.w, h, tolerance);

  XrReferenceSpaceCreateInfo bad{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
  bad.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
  bad.poseInReferenceSpace = {{0, 0, 0, 2}, {0, 0, 0}};  // not a unit quaternion
  XrSpace space = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateReferenceSpace(session.session, &bad, &space), XR_ERROR_POSE_INVALID);
}

TEST_F(SimxrSpaces, EyesAre63mmApartWithSquarePixelFov) {
  const XrSpace view = make(XR_REFERENCE_SPACE_TYPE_VIEW);
  std::vector<XrView> views;
  XrViewState state{XR_TYPE_VIEW_STATE};
  ASSERT_EQ(locate_views(session.session, view, some_time, views, &state), XR_SUCCESS);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_TRUE(state.viewStateFlags & XR_VIEW_STATE_POSITION_VALID_BIT);
  EXPECT_NEAR(views[0].pose.position.x, -0.0315f, tolerance);
  EXPECT_NEAR(views[1].pose.position.x, 0.0315f, tolerance);
  for (const auto& v : views) {
    // Square pixels: tan(half width) / tan(half height) = 1512 / 1680.
    EXPECT_NEAR(std::tan(v.fov.angleRight) / std::tan(v.fov.angleUp), 1512.0f / 1680.0f, tolerance);
    EXPECT_NEAR(v.fov.angleLeft, -v.fov.angleRight, tolerance);
    EXPECT_NEAR(v.fov.angleDown, -v.fov.angleUp, tolerance);
  }
}

}  // namespace
}  // namespace mesen::simxr::test
