// XR_KHR_composition_layer_depth: depth infos chained to the projection views, checked as the spec
// says (a sub-image of a depth swapchain, minDepth < maxDepth in [0, 1], nearZ ≠ farZ in
// (0, +∞]), ignored without the extension, and captured beside the colour when asked
// (MESEN_SIMXR_CAPTURE_DEPTH=1) so that a test can see what depth the app wrote.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scoped_env.hpp"
#include "vulkan_client.hpp"

namespace mesen::simxr::test {
namespace {

namespace fs = std::filesystem;

constexpr VkClearColorValue mid_grey{{0.5f, 0.5f, 0.5f, 1.0f}};
constexpr uint32_t eye_width = 40, eye_height = 24;

std::vector<const char*> with_depth_extension() {
  return {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME};
}

// A focused Vulkan session with a LOCAL space, a colour and a depth swapchain per eye, and a
// projection layer whose views carry depth infos.
struct DepthApp {
  explicit DepthApp(const std::vector<const char*>& extensions) : client(extensions), app(client), session(client, app) {}

  Client client;
  VulkanApp app;
  VulkanSession session;
  XrSpace local = XR_NULL_HANDLE;
  std::unique_ptr<ColourSwapchain> colour[2];
  std::unique_ptr<DepthSwapchain> depth[2];
  XrCompositionLayerDepthInfoKHR depth_infos[2]{{XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR},
                                                {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR}};
  XrCompositionLayerProjectionView views[2]{{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW},
                                            {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}};
  XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  const XrCompositionLayerBaseHeader* layers[1] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection)};

  // False (with a test failure) when any step fails.
  bool start() {
    EXPECT_EQ(app.error, "");
    EXPECT_EQ(session.create_result, XR_SUCCESS);
    if (!app.error.empty() || session.create_result != XR_SUCCESS) return false;
    EXPECT_EQ(begin_stereo(session.session), XR_SUCCESS);
    EXPECT_EQ(run_frame(session.session), XR_SUCCESS);
    local = reference_space(session.session, XR_REFERENCE_SPACE_TYPE_LOCAL);
    for (int eye = 0; eye < 2; ++eye) {
      colour[eye] = std::make_unique<ColourSwapchain>(session.session, eye_width, eye_height);
      depth[eye] = std::make_unique<DepthSwapchain>(session.session, eye_width, eye_height);
      EXPECT_EQ(colour[eye]->create_result, XR_SUCCESS);
      EXPECT_EQ(depth[eye]->create_result, XR_SUCCESS);
      if (colour[eye]->create_result != XR_SUCCESS || depth[eye]->create_result != XR_SUCCESS) return false;
      const XrRect2Di whole{{0, 0}, {static_cast<int32_t>(eye_width), static_cast<int32_t>(eye_height)}};
      depth_infos[eye].subImage.swapchain = depth[eye]->swapchain;
      depth_infos[eye].subImage.imageRect = whole;
      depth_infos[eye].minDepth = 0.0f;
      depth_infos[eye].maxDepth = 1.0f;
      depth_infos[eye].nearZ = 0.05f;
      depth_infos[eye].farZ = 100.0f;
      views[eye].next = &depth_infos[eye];
      views[eye].pose.orientation.w = 1.0f;
      views[eye].subImage.swapchain = colour[eye]->swapchain;
      views[eye].subImage.imageRect = whole;
    }
    projection.space = local;
    projection.viewCount = 2;
    projection.views = views;
    return true;
  }
  // Draws both eyes (depth left_depth and right_depth), then waits, begins and ends a frame.
  XrResult frame(float left_depth = 0.5f, float right_depth = 0.5f) {
    for (int eye = 0; eye < 2; ++eye) {
      if (const XrResult r = colour[eye]->draw(app, mid_grey); XR_FAILED(r)) return r;
      if (const XrResult r = depth[eye]->draw(app, eye == 0 ? left_depth : right_depth); XR_FAILED(r)) return r;
    }
    return end_frame();
  }
  // Waits, begins and ends a frame with the projection layer; a failed end is closed with no layers.
  XrResult end_frame() {
    XrFrameState state{XR_TYPE_FRAME_STATE};
    if (const XrResult r = xrWaitFrame(session.session, nullptr, &state); XR_FAILED(r)) return r;
    if (const XrResult r = xrBeginFrame(session.session, nullptr); XR_FAILED(r)) return r;
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = state.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.layerCount = 1;
    end.layers = layers;
    const XrResult r = xrEndFrame(session.session, &end);
    if (XR_FAILED(r)) {
      end.layerCount = 0;
      end.layers = nullptr;
      EXPECT_EQ(xrEndFrame(session.session, &end), XR_SUCCESS);
    }
    return r;
  }
  ~DepthApp() {
    for (auto& c : colour) c.reset();
    for (auto& d : depth) d.reset();
    EXPECT_TRUE(app.validation_messages.empty()) << app.validation_messages.front();
  }
};

TEST(SimxrDepthLayer, DepthOnEveryViewIsAccepted) {
  DepthApp depth_app(with_depth_extension());
  ASSERT_TRUE(depth_app.start());
  EXPECT_EQ(depth_app.frame(), XR_SUCCESS);
  // Reversed depth (nearZ > farZ) and an infinite far plane are both allowed.
  for (auto& info : depth_app.depth_infos) {
    info.nearZ = std::numeric_limits<float>::infinity();
    info.farZ = 0.05f;
  }
  EXPECT_EQ(depth_app.frame(), XR_SUCCESS);
  // A sub-rectangle of the depth image.
  for (auto& info : depth_app.depth_infos) info.subImage.imageRect = {{4, 4}, {16, 8}};
  EXPECT_EQ(depth_app.frame(), XR_SUCCESS);
}

TEST(SimxrDepthLayer, EachBadDepthFieldGetsItsCode) {
  DepthApp depth_app(with_depth_extension());
  ASSERT_TRUE(depth_app.start());
  XrCompositionLayerDepthInfoKHR& info = depth_app.depth_infos[1];
  // Nothing released into the depth swapchain yet: nothing to compose.
  EXPECT_EQ(depth_app.end_frame(), XR_ERROR_LAYER_INVALID);
  ASSERT_EQ(depth_app.frame(), XR_SUCCESS);
  const XrCompositionLayerDepthInfoKHR good = info;
  const auto expect = [&](XrResult code, const char* what) {
    EXPECT_EQ(depth_app.end_frame(), code) << what;
    info = good;
  };
  info.subImage.imageRect = {{8, 0}, {40, 24}};
  expect(XR_ERROR_SWAPCHAIN_RECT_INVALID, "8 px past the right edge");
  info.subImage.imageArrayIndex = 1;
  expect(XR_ERROR_VALIDATION_FAILURE, "the depth swapchain has one layer");
  info.subImage.swapchain = reinterpret_cast<XrSwapchain>(&info);
  expect(XR_ERROR_HANDLE_INVALID, "not a swapchain");
  info.subImage.swapchain = depth_app.colour[1]->swapchain;
  expect(XR_ERROR_VALIDATION_FAILURE, "a colour swapchain as depth");
  info.minDepth = 1.0f;
  expect(XR_ERROR_VALIDATION_FAILURE, "minDepth = maxDepth");
  info.minDepth = 0.8f;
  info.maxDepth = 0.2f;
  expect(XR_ERROR_VALIDATION_FAILURE, "minDepth > maxDepth");
  info.maxDepth = 1.5f;
  expect(XR_ERROR_VALIDATION_FAILURE, "maxDepth > 1");
  info.minDepth = -0.1f;
  expect(XR_ERROR_VALIDATION_FAILURE, "minDepth < 0");
  info.minDepth = std::nanf("");
  expect(XR_ERROR_VALIDATION_FAILURE, "minDepth NaN");
  info.farZ = info.nearZ;
  expect(XR_ERROR_VALIDATION_FAILURE, "nearZ = farZ");
  info.nearZ = 0.0f;
  expect(XR_ERROR_VALIDATION_FAILURE, "nearZ = 0");
  info.farZ = -10.0f;
  expect(XR_ERROR_VALIDATION_FAILURE, "farZ < 0");
  // A depth swapchain as a view's colour.
  depth_app.views[0].subImage.swapchain = depth_app.depth[0]->swapchain;
  EXPECT_EQ(depth_app.end_frame(), XR_ERROR_VALIDATION_FAILURE) << "a depth swapchain as colour";
  depth_app.views[0].subImage.swapchain = depth_app.colour[0]->swapchain;
  EXPECT_EQ(depth_app.end_frame(), XR_SUCCESS);
}

TEST(SimxrDepthLayer, WithoutTheExtensionDepthInfosAreIgnored) {
  DepthApp depth_app(vulkan2_extensions);
  ASSERT_TRUE(depth_app.start());
  for (auto& info : depth_app.depth_infos) info.minDepth = 2.0f;  // would be refused with the extension on
  EXPECT_EQ(depth_app.frame(), XR_SUCCESS);
}

// Reads a 16-bit grey PNG (no gamma: read as linear, value for value).
std::vector<uint16_t> read_grey16(const fs::path& path, uint32_t& width, uint32_t& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  std::vector<uint16_t> grey;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    ADD_FAILURE() << path << ": " << image.message;
    return grey;
  }
  EXPECT_EQ(image.format & PNG_FORMAT_FLAG_LINEAR, PNG_FORMAT_FLAG_LINEAR) << "not a 16-bit PNG";
  image.format = PNG_FORMAT_LINEAR_Y;
  width = image.width;
  height = image.height;
  grey.resize(size_t{width} * height);
  if (png_image_finish_read(&image, nullptr, grey.data(), 0, nullptr) == 0) ADD_FAILURE() << image.message;
  return grey;
}

TEST(SimxrDepthLayer, CaptureWritesEachEyesDepthBesideItsColour) {
  CaptureDir dir;
  ScopedEnv capture_depth("MESEN_SIMXR_CAPTURE_DEPTH", "1");
  DepthApp depth_app(with_depth_extension());
  ASSERT_TRUE(depth_app.start());
  // One frame a second is captured: frame 90 at 90 Hz (one frame was run by start()).
  for (int i = 0; i < 88; ++i) ASSERT_EQ(depth_app.frame(), XR_SUCCESS) << "frame " << i;
  EXPECT_TRUE(fs::is_empty(dir.path));
  ASSERT_EQ(depth_app.frame(0.25f, 0.75f), XR_SUCCESS);
  EXPECT_TRUE(fs::exists(dir.path / "frame_000090.png"));
  const fs::path depth_png = dir.path / "depth_000090.png";
  ASSERT_TRUE(fs::exists(depth_png));
  uint32_t width = 0, height = 0;
  const std::vector<uint16_t> grey = read_grey16(depth_png, width, height);
  ASSERT_EQ(width, 2 * eye_width);
  ASSERT_EQ(height, eye_height);
  ASSERT_EQ(grey.size(), size_t{width} * height);
  for (uint32_t y = 0; y < height; y += 7) {
    for (uint32_t x = 0; x < width; x += 9) {
      const double expected = (x < eye_width ? 0.25 : 0.75) * 65535.0;
      EXPECT_NEAR(grey[size_t{y} * width + x], expected, 1.0) << x << "," << y;
    }
  }
}

TEST(SimxrDepthLayer, DepthCaptureWithoutDepthInfosSaysWhy) {
  CaptureDir dir;
  ScopedEnv capture_depth("MESEN_SIMXR_CAPTURE_DEPTH", "1");
  DepthApp depth_app(with_depth_extension());
  ASSERT_TRUE(depth_app.start());
  for (auto& view : depth_app.views) view.next = nullptr;
  ::testing::internal::CaptureStderr();
  for (int i = 0; i < 89; ++i) ASSERT_EQ(depth_app.frame(), XR_SUCCESS) << "frame " << i;
  const std::string stderr_text = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(stderr_text.find("frame capture 90: depth capture asked (MESEN_SIMXR_CAPTURE_DEPTH=1)"), std::string::npos)
      << stderr_text;
  EXPECT_TRUE(fs::exists(dir.path / "frame_000090.png"));  // the colour is still captured
  EXPECT_FALSE(fs::exists(dir.path / "depth_000090.png"));
}

}  // namespace
}  // namespace mesen::simxr::test
