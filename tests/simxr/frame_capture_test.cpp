// Frame capture: every Nth frame's projection layer, both eyes side by side, read back from the
// app's swapchain images into a PNG with the colours the app drew.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "scoped_env.hpp"
#include "vulkan_client.hpp"

namespace mesen::simxr::test {
namespace {

namespace fs = std::filesystem;

struct Png {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* at(uint32_t x, uint32_t y) const { return &rgba[(size_t{y} * width + x) * 4]; }
};

Png read_png(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Png png;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    ADD_FAILURE() << path << ": " << image.message;
    return png;
  }
  image.format = PNG_FORMAT_RGBA;
  png.width = image.width;
  png.height = image.height;
  png.rgba.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, png.rgba.data(), 0, nullptr) == 0) ADD_FAILURE() << image.message;
  return png;
}

// Draws both eyes (left one colour, right another) and submits them, frames times.
void run_frames(XrSession session, VulkanApp& app, XrSpace space, ColourSwapchain* eyes[2], int frames,
                VkClearColorValue left, VkClearColorValue right) {
  XrCompositionLayerProjectionView views[2]{{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW},
                                            {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}};
  for (int eye = 0; eye < 2; ++eye) {
    views[eye].pose.orientation.w = 1.0f;
    views[eye].subImage.swapchain = eyes[eye]->swapchain;
    views[eye].subImage.imageRect = {{0, 0},
                                     {static_cast<int32_t>(eyes[eye]->width), static_cast<int32_t>(eyes[eye]->height)}};
  }
  XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  projection.space = space;
  projection.viewCount = 2;
  projection.views = views;
  const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection)};
  for (int i = 0; i < frames; ++i) {
    XrFrameState state{XR_TYPE_FRAME_STATE};
    ASSERT_EQ(xrWaitFrame(session, nullptr, &state), XR_SUCCESS);
    ASSERT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
    ASSERT_EQ(eyes[0]->draw(app, left), XR_SUCCESS);
    ASSERT_EQ(eyes[1]->draw(app, right), XR_SUCCESS);
    XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
    end.displayTime = state.predictedDisplayTime;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.layerCount = 1;
    end.layers = layers;
    ASSERT_EQ(xrEndFrame(session, &end), XR_SUCCESS);
  }
}

// A running Vulkan session with a LOCAL space and one swapchain per eye.
struct StereoApp {
  Client client{vulkan2_extensions};
  VulkanApp app{client};
  VulkanSession session{client, app};
  XrSpace local = XR_NULL_HANDLE;
  std::unique_ptr<ColourSwapchain> left, right;

  // False (with a test failure) when any step fails.
  bool start(uint32_t width, uint32_t height, int64_t format) {
    EXPECT_EQ(app.error, "");
    EXPECT_EQ(session.create_result, XR_SUCCESS);
    if (!app.error.empty() || session.create_result != XR_SUCCESS) return false;
    EXPECT_EQ(begin_stereo(session.session), XR_SUCCESS);
    XrReferenceSpaceCreateInfo space_info{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    space_info.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
    space_info.poseInReferenceSpace.orientation.w = 1.0f;
    EXPECT_EQ(xrCreateReferenceSpace(session.session, &space_info, &local), XR_SUCCESS);
    left = std::make_unique<ColourSwapchain>(session.session, width, height, format);
    right = std::make_unique<ColourSwapchain>(session.session, width, height, format);
    EXPECT_EQ(left->create_result, XR_SUCCESS);
    EXPECT_EQ(right->create_result, XR_SUCCESS);
    return left->create_result == XR_SUCCESS && right->create_result == XR_SUCCESS;
  }
  void run(int frames, VkClearColorValue left_colour, VkClearColorValue right_colour) {
    ColourSwapchain* eyes[2] = {left.get(), right.get()};
    run_frames(session.session, app, local, eyes, frames, left_colour, right_colour);
  }
  ~StereoApp() {
    left.reset();
    right.reset();
  }
};

void capture_both_eyes(int64_t format) {
  CaptureDir dir;
  StereoApp stereo;
  ASSERT_TRUE(stereo.start(40, 24, format));
  // With a directory and no scenario, one frame a second: frame 90 at 90 Hz, and none before.
  stereo.run(89, {{1.0f, 1.0f, 1.0f, 1.0f}}, {{1.0f, 1.0f, 1.0f, 1.0f}});
  EXPECT_FALSE(fs::exists(dir.path / "frame_000089.png"));
  EXPECT_TRUE(fs::is_empty(dir.path));
  stereo.run(1, {{1.0f, 0.0f, 0.0f, 1.0f}}, {{0.0f, 0.0f, 1.0f, 1.0f}});
  const fs::path frame = dir.path / "frame_000090.png";
  ASSERT_TRUE(fs::exists(frame));
  const Png png = read_png(frame);
  ASSERT_EQ(png.width, 80u);  // two 40 px eyes side by side
  ASSERT_EQ(png.height, 24u);
  for (const auto& [x, y] : {std::pair{0u, 0u}, {39u, 23u}, {20u, 12u}}) {
    const uint8_t* p = png.at(x, y);
    EXPECT_EQ((std::vector<int>{p[0], p[1], p[2], p[3]}), (std::vector<int>{255, 0, 0, 255})) << x << "," << y;
  }
  for (const auto& [x, y] : {std::pair{40u, 0u}, {79u, 23u}, {60u, 12u}}) {
    const uint8_t* p = png.at(x, y);
    EXPECT_EQ((std::vector<int>{p[0], p[1], p[2], p[3]}), (std::vector<int>{0, 0, 255, 255})) << x << "," << y;
  }
  EXPECT_TRUE(stereo.app.validation_messages.empty()) << stereo.app.validation_messages.front();
}

// A capture that cannot be written is reported on stderr; the app's frame still counts.
TEST(SimxrFrameCapture, UnwritableDirectoryLeavesTheFrameAlone) {
  const ScopedEnv capture_dir("MESEN_SIMXR_CAPTURE_DIR", "/nonexistent/simxr/frames");
  {
    StereoApp stereo;
    ASSERT_TRUE(stereo.start(16, 8, VK_FORMAT_R8G8B8A8_SRGB));
    ::testing::internal::CaptureStderr();
    stereo.run(90, {{1.0f, 0.0f, 0.0f, 1.0f}}, {{0.0f, 0.0f, 1.0f, 1.0f}});
    const std::string stderr_text = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(stderr_text.find("frame capture 90: /nonexistent/simxr/frames/frame_000090.png.partial"),
              std::string::npos)
        << stderr_text;
    EXPECT_TRUE(stereo.app.validation_messages.empty()) << stereo.app.validation_messages.front();
  }
}

TEST(SimxrFrameCapture, WritesBothEyesOfTheNthFrameInRgbaOrder) { capture_both_eyes(VK_FORMAT_R8G8B8A8_SRGB); }

TEST(SimxrFrameCapture, SwapsBlueAndRedOfBgraSwapchains) { capture_both_eyes(VK_FORMAT_B8G8R8A8_UNORM); }

}  // namespace
}  // namespace mesen::simxr::test
