// Instance, system, view configuration, path and string queries of the simulated runtime, asked
// through the real loader; the expected values are the runtime's specification (issue 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "loader_client.hpp"

namespace mesen::simxr::test {
namespace {

std::vector<std::string> extension_names() {
  use_sim_runtime();
  uint32_t count = 0;
  EXPECT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr), XR_SUCCESS);
  std::vector<XrExtensionProperties> props(count, {XR_TYPE_EXTENSION_PROPERTIES});
  EXPECT_EQ(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, props.data()), XR_SUCCESS);
  std::vector<std::string> names;
  for (const auto& p : props) names.emplace_back(p.extensionName);
  return names;
}

bool contains(const std::vector<std::string>& names, const char* name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(SimxrInstance, AdvertisesOnlyWhatWorks) {
  const auto names = extension_names();
  EXPECT_TRUE(contains(names, XR_MND_HEADLESS_EXTENSION_NAME));
  EXPECT_TRUE(contains(names, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME));
  EXPECT_TRUE(contains(names, XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME));
  EXPECT_TRUE(contains(names, XR_KHR_VULKAN_ENABLE_EXTENSION_NAME));
  EXPECT_TRUE(contains(names, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME));
  EXPECT_TRUE(contains(names, XR_KHR_VISIBILITY_MASK_EXTENSION_NAME));
  EXPECT_FALSE(contains(names, "XR_KHR_opengl_enable"));  // no OpenGL
}

TEST(SimxrInstance, CreatesWithHeadlessAndNamesItself) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrInstanceProperties props{XR_TYPE_INSTANCE_PROPERTIES};
  ASSERT_EQ(xrGetInstanceProperties(client.instance, &props), XR_SUCCESS);
  EXPECT_EQ(std::string(props.runtimeName).rfind("mesen simxr", 0), 0u) << props.runtimeName;
}

// The loader inserts the layers an app names and passes the create info on unchanged; the runtime
// ignores the list (a runtime that refused it would refuse every app that turns on a layer). With
// the core validation layer named, a session runs frames and the layer finds nothing wrong.
TEST(SimxrInstance, RunsWithTheCoreValidationLayerEnabledByName) {
  ::testing::internal::CaptureStdout();  // where the layer writes what it finds
  {
    const BegunSession begun({XR_MND_HEADLESS_EXTENSION_NAME}, {"XR_APILAYER_LUNARG_core_validation"});
    ASSERT_TRUE(begun.ok());
    for (int i = 0; i < 10; ++i) ASSERT_EQ(run_frame(begun.handle()), XR_SUCCESS) << "frame " << i;
    ASSERT_EQ(xrRequestExitSession(begun.handle()), XR_SUCCESS);
    ASSERT_EQ(xrEndSession(begun.handle()), XR_SUCCESS);
  }
  const std::string layer_output = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(layer_output.find("VUID-"), std::string::npos) << layer_output;
  EXPECT_EQ(layer_output.find("Error"), std::string::npos) << layer_output;

  // The control: the layer is there, and its findings reach this test's capture.
  ::testing::internal::CaptureStdout();
  {
    const Client client({XR_MND_HEADLESS_EXTENSION_NAME}, {"XR_APILAYER_LUNARG_core_validation"});
    ASSERT_EQ(client.create_result, XR_SUCCESS);
    XrSystemProperties wrong_type{XR_TYPE_INSTANCE_PROPERTIES};
    EXPECT_EQ(xrGetSystemProperties(client.instance, client.system, &wrong_type), XR_ERROR_VALIDATION_FAILURE);
  }
  const std::string control_output = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(control_output.find("VUID-"), std::string::npos) << control_output;
}

TEST(SimxrInstance, UnadvertisedExtensionIsNotPresent) {
  Client client({"XR_KHR_opengl_enable"});
  EXPECT_EQ(client.create_result, XR_ERROR_EXTENSION_NOT_PRESENT);
}

TEST(SimxrInstance, ExtensionFunctionNeedsItsExtension) {
  Client without;
  ASSERT_EQ(without.create_result, XR_SUCCESS);
  PFN_xrVoidFunction f = nullptr;
  EXPECT_EQ(xrGetInstanceProcAddr(without.instance, "xrConvertTimespecTimeToTimeKHR", &f),
            XR_ERROR_FUNCTION_UNSUPPORTED);
}

TEST(SimxrInstance, TimespecConvertsExactlyBothWays) {
  Client client({XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME});
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  PFN_xrConvertTimespecTimeToTimeKHR to_time = nullptr;
  PFN_xrConvertTimeToTimespecTimeKHR to_timespec = nullptr;
  ASSERT_EQ(xrGetInstanceProcAddr(client.instance, "xrConvertTimespecTimeToTimeKHR",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&to_time)),
            XR_SUCCESS);
  ASSERT_EQ(xrGetInstanceProcAddr(client.instance, "xrConvertTimeToTimespecTimeKHR",
                                  reinterpret_cast<PFN_xrVoidFunction*>(&to_timespec)),
            XR_SUCCESS);
  const timespec ts{12, 345'678'901};
  XrTime time = 0;
  ASSERT_EQ(to_time(client.instance, &ts, &time), XR_SUCCESS);
  EXPECT_EQ(time, 12'345'678'901);
  timespec back{};
  ASSERT_EQ(to_timespec(client.instance, time, &back), XR_SUCCESS);
  EXPECT_EQ(back.tv_sec, 12);
  EXPECT_EQ(back.tv_nsec, 345'678'901);
}

TEST(SimxrSystem, IsAStereoHeadMountedDisplay) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  ASSERT_NE(client.system, XR_NULL_SYSTEM_ID);
  XrSystemProperties props{XR_TYPE_SYSTEM_PROPERTIES};
  ASSERT_EQ(xrGetSystemProperties(client.instance, client.system, &props), XR_SUCCESS);
  EXPECT_EQ(props.systemId, client.system);
  EXPECT_TRUE(props.trackingProperties.orientationTracking);
  EXPECT_TRUE(props.trackingProperties.positionTracking);
  EXPECT_GE(props.graphicsProperties.maxLayerCount, 16u);  // spec: at least XR_MIN_COMPOSITION_LAYERS_SUPPORTED

  XrSystemGetInfo handheld{XR_TYPE_SYSTEM_GET_INFO};
  handheld.formFactor = XR_FORM_FACTOR_HANDHELD_DISPLAY;
  XrSystemId other = XR_NULL_SYSTEM_ID;
  EXPECT_EQ(xrGetSystem(client.instance, &handheld, &other), XR_ERROR_FORM_FACTOR_UNSUPPORTED);
  // Values outside the enum are form factors it does not offer either.
  for (const int bad : {0, 3, 0x7fffffff}) {
    handheld.formFactor = static_cast<XrFormFactor>(bad);
    EXPECT_EQ(xrGetSystem(client.instance, &handheld, &other), XR_ERROR_FORM_FACTOR_UNSUPPORTED) << bad;
  }
}

TEST(SimxrSystem, ViewConfigurationIsPrimaryStereo1512x1680Opaque) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateViewConfigurations(client.instance, client.system, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 1u);
  XrViewConfigurationType type{};
  ASSERT_EQ(xrEnumerateViewConfigurations(client.instance, client.system, 1, &count, &type), XR_SUCCESS);
  EXPECT_EQ(type, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO);

  XrViewConfigurationProperties props{XR_TYPE_VIEW_CONFIGURATION_PROPERTIES};
  ASSERT_EQ(xrGetViewConfigurationProperties(client.instance, client.system, type, &props), XR_SUCCESS);
  EXPECT_EQ(props.viewConfigurationType, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO);
  EXPECT_EQ(xrGetViewConfigurationProperties(client.instance, client.system, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_MONO,
                                             &props),
            XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED);

  ASSERT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system, type, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 2u);
  std::vector<XrViewConfigurationView> views(1, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
  EXPECT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system, type, 1, &count, views.data()),
            XR_ERROR_SIZE_INSUFFICIENT);
  views.assign(2, {XR_TYPE_VIEW_CONFIGURATION_VIEW});
  ASSERT_EQ(xrEnumerateViewConfigurationViews(client.instance, client.system, type, 2, &count, views.data()),
            XR_SUCCESS);
  for (const auto& v : views) {
    EXPECT_EQ(v.recommendedImageRectWidth, 1512u);
    EXPECT_EQ(v.recommendedImageRectHeight, 1680u);
    EXPECT_GE(v.maxImageRectWidth, v.recommendedImageRectWidth);
    EXPECT_GE(v.maxImageRectHeight, v.recommendedImageRectHeight);
    EXPECT_EQ(v.recommendedSwapchainSampleCount, 1u);
  }

  ASSERT_EQ(xrEnumerateEnvironmentBlendModes(client.instance, client.system, type, 0, &count, nullptr), XR_SUCCESS);
  ASSERT_EQ(count, 1u);
  XrEnvironmentBlendMode mode{};
  ASSERT_EQ(xrEnumerateEnvironmentBlendModes(client.instance, client.system, type, 1, &count, &mode), XR_SUCCESS);
  EXPECT_EQ(mode, XR_ENVIRONMENT_BLEND_MODE_OPAQUE);
}

TEST(SimxrPaths, RoundTripAndWellFormedness) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  XrPath left = XR_NULL_PATH;
  XrPath again = XR_NULL_PATH;
  XrPath right = XR_NULL_PATH;
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/left", &left), XR_SUCCESS);
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/left", &again), XR_SUCCESS);
  ASSERT_EQ(xrStringToPath(client.instance, "/user/hand/right", &right), XR_SUCCESS);
  EXPECT_NE(left, XR_NULL_PATH);
  EXPECT_EQ(left, again);
  EXPECT_NE(left, right);

  uint32_t count = 0;
  ASSERT_EQ(xrPathToString(client.instance, left, 0, &count, nullptr), XR_SUCCESS);
  EXPECT_EQ(count, std::strlen("/user/hand/left") + 1);
  char short_buffer[4] = {};
  EXPECT_EQ(xrPathToString(client.instance, left, 4, &count, short_buffer), XR_ERROR_SIZE_INSUFFICIENT);
  std::vector<char> text(count);
  ASSERT_EQ(xrPathToString(client.instance, left, count, &count, text.data()), XR_SUCCESS);
  EXPECT_STREQ(text.data(), "/user/hand/left");

  XrPath bad = XR_NULL_PATH;
  for (const char* malformed : {"user/hand", "/User/hand", "/user//hand", "/user/hand/", "/"})
    EXPECT_EQ(xrStringToPath(client.instance, malformed, &bad), XR_ERROR_PATH_FORMAT_INVALID) << malformed;
  EXPECT_EQ(xrPathToString(client.instance, XrPath{12345}, 0, &count, nullptr), XR_ERROR_PATH_INVALID);
}

TEST(SimxrStrings, ResultsAndStructureTypesByName) {
  Client client;
  ASSERT_EQ(client.create_result, XR_SUCCESS);
  EXPECT_EQ(result_name(client.instance, XR_ERROR_CALL_ORDER_INVALID), "XR_ERROR_CALL_ORDER_INVALID");
  EXPECT_EQ(result_name(client.instance, XR_EVENT_UNAVAILABLE), "XR_EVENT_UNAVAILABLE");
  EXPECT_EQ(result_name(client.instance, static_cast<XrResult>(-999999)), "XR_UNKNOWN_FAILURE_-999999");
  EXPECT_EQ(result_name(client.instance, static_cast<XrResult>(999999)), "XR_UNKNOWN_SUCCESS_999999");
  char text[XR_MAX_STRUCTURE_NAME_SIZE] = {};
  ASSERT_EQ(xrStructureTypeToString(client.instance, XR_TYPE_FRAME_STATE, text), XR_SUCCESS);
  EXPECT_STREQ(text, "XR_TYPE_FRAME_STATE");
  ASSERT_EQ(xrStructureTypeToString(client.instance, static_cast<XrStructureType>(987654), text), XR_SUCCESS);
  EXPECT_STREQ(text, "XR_UNKNOWN_STRUCTURE_TYPE_987654");
}

}  // namespace
}  // namespace mesen::simxr::test
