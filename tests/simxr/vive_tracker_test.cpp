// XR_HTCX_vive_tracker_interaction: the default scenario's chest tracker announced with its
// paths (memory the runtime keeps), enumerated, bound to the tracker profile and located.
#include "input_client.hpp"
#include "scenario.hpp"

namespace mesen::simxr::test {
namespace {

constexpr const char* chest_role = "/user/vive_tracker_htcx/role/chest";
constexpr const char* chest_serial = "/devices/htc/vive_tracker_htcx/serial/MESEN-TRK-CHEST";  // the defaults'

TEST(SimxrViveTracker, ConnectedEventNamesTheRoleAndItsPathsStayValid) {
  Client client(tracker_extensions);
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
  ASSERT_EQ(xrPollEvent(client.instance, &event), XR_SUCCESS);
  ASSERT_EQ(event.type, XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX);
  const XrViveTrackerPathsHTCX* paths = reinterpret_cast<const XrEventDataViveTrackerConnectedHTCX&>(event).paths;
  ASSERT_NE(paths, nullptr);
  EXPECT_EQ(paths->type, XR_TYPE_VIVE_TRACKER_PATHS_HTCX);
  EXPECT_EQ(path_string(client.instance, paths->persistentPath), chest_serial);
  EXPECT_EQ(path_string(client.instance, paths->rolePath), chest_role);
  // More polls and a whole session later, the runtime's memory still holds the same paths.
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(run_frame(session.session), XR_SUCCESS);
  (void)poll_event_types(client.instance);
  EXPECT_EQ(path_string(client.instance, paths->rolePath), chest_role);
  EXPECT_EQ(path_string(client.instance, paths->persistentPath), chest_serial);
}

TEST(SimxrViveTracker, WithoutTheExtensionNoEventsAndNoFunction) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrEventDataBuffer event{XR_TYPE_EVENT_DATA_BUFFER};
  EXPECT_EQ(xrPollEvent(client.instance, &event), XR_EVENT_UNAVAILABLE);
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(client.instance, "xrEnumerateViveTrackerPathsHTCX", &f), XR_ERROR_FUNCTION_UNSUPPORTED);
}

TEST(SimxrViveTracker, EnumeratesConnectedTrackersInTwoCalls) {
  Client client(tracker_extensions);
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  const auto enumerate =
      function<PFN_xrEnumerateViveTrackerPathsHTCX>(client.instance, "xrEnumerateViveTrackerPathsHTCX");
  ASSERT_NE(enumerate, nullptr);
  uint32_t count = 0;
  ASSERT_EQ(enumerate(client.instance, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 1u);
  std::vector<XrViveTrackerPathsHTCX> paths(count, {XR_TYPE_VIVE_TRACKER_PATHS_HTCX});
  ASSERT_EQ(enumerate(client.instance, count, &count, paths.data()), XR_SUCCESS);
  EXPECT_EQ(path_string(client.instance, paths[0].rolePath), chest_role);
  EXPECT_EQ(path_string(client.instance, paths[0].persistentPath), chest_serial);
  std::vector<XrViveTrackerPathsHTCX> wrong(1, {XR_TYPE_EVENT_DATA_BUFFER});
  EXPECT_EQ(enumerate(client.instance, 1, &count, wrong.data()), XR_ERROR_VALIDATION_FAILURE);
}

TEST(SimxrViveTracker, ChestTakesTheTrackerProfileAndIsLocated) {
  ReadySession ready(tracker_extensions);
  ASSERT_TRUE(ready.focused);
  const XrPath chest = path(ready.instance(), chest_role);
  const XrPath waist = path(ready.instance(), "/user/vive_tracker_htcx/role/waist");
  const XrActionSet set = make_action_set(ready.instance(), "body", "Body");
  const XrAction pose = make_action(set, "body_pose", XR_ACTION_TYPE_POSE_INPUT, {chest, waist});
  ASSERT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_tracker_htcx",
                    {{pose, "/user/vive_tracker_htcx/role/chest/input/grip/pose"},
                     {pose, "/user/vive_tracker_htcx/role/waist/input/grip/pose"}}),
            XR_SUCCESS);
  EXPECT_EQ(suggest(ready.instance(), "/interaction_profiles/htc/vive_tracker_htcx",
                    {{pose, "/user/vive_tracker_htcx/role/chest/input/aim/pose"}}),
            XR_ERROR_PATH_UNSUPPORTED);  // a tracker has no aim
  ASSERT_EQ(attach(ready.handle(), {set}), XR_SUCCESS);
  XrInteractionProfileState state{XR_TYPE_INTERACTION_PROFILE_STATE};
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), chest, &state), XR_SUCCESS);
  EXPECT_EQ(path_string(ready.instance(), state.interactionProfile), "/interaction_profiles/htc/vive_tracker_htcx");
  ASSERT_EQ(xrGetCurrentInteractionProfile(ready.handle(), waist, &state), XR_SUCCESS);
  EXPECT_EQ(state.interactionProfile, XR_NULL_PATH);  // the default scenario has no waist tracker

  ASSERT_EQ(sync(ready.handle(), set), XR_SUCCESS);
  const XrSpace stage = reference_space(ready.handle(), XR_REFERENCE_SPACE_TYPE_STAGE);
  const XrSpace chest_space = action_space(ready.handle(), pose, chest);
  const XrSpace waist_space = action_space(ready.handle(), pose, waist);
  for (const XrSpace made : {stage, chest_space, waist_space}) ASSERT_NE(made, XR_NULL_HANDLE);
  XrSpaceLocation location{XR_TYPE_SPACE_LOCATION};
  ASSERT_EQ(xrLocateSpace(chest_space, stage, ready.last_frame.predictedDisplayTime, &location), XR_SUCCESS);
  const XrPosef expected = Scenario::defaults().pose("chest", 1.0 / 90.0).stage_from_device;
  EXPECT_TRUE(location.locationFlags & XR_SPACE_LOCATION_POSITION_TRACKED_BIT);
  EXPECT_NEAR(location.pose.position.x, expected.position.x, 1e-5f);
  EXPECT_NEAR(location.pose.position.y, expected.position.y, 1e-5f);
  EXPECT_NEAR(location.pose.position.z, expected.position.z, 1e-5f);
  ASSERT_EQ(xrLocateSpace(waist_space, stage, ready.last_frame.predictedDisplayTime, &location), XR_SUCCESS);
  EXPECT_EQ(location.locationFlags, 0u);
}

}  // namespace
}  // namespace mesen::simxr::test
