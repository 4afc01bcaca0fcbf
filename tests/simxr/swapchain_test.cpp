// Swapchains on the app's Vulkan device and the layers of xrEndFrame: formats, creation checks,
// the acquire → wait → release order, and each layer check's error code.
#include <gtest/gtest.h>

#include <algorithm>

#include "vulkan_client.hpp"

namespace mesen::simxr::test {
namespace {

constexpr VkClearColorValue red{{1.0f, 0.0f, 0.0f, 1.0f}};

struct VulkanFixture : ::testing::Test {
  Client client{vulkan2_extensions};
  VulkanApp app{client};
  VulkanSession session{client, app};

  void SetUp() override {
    ASSERT_EQ(app.error, "");
    ASSERT_EQ(session.create_result, XR_SUCCESS);
  }
  void TearDown() override {
    EXPECT_TRUE(app.validation_messages.empty()) << app.validation_messages.front();
  }
  XrSwapchainCreateInfo colour_info(uint32_t width = 32, uint32_t height = 16) const {
    return plain_swapchain_info(width, height, VK_FORMAT_R8G8B8A8_SRGB, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT);
  }
  XrResult create(const XrSwapchainCreateInfo& info) {
    XrSwapchain swapchain = XR_NULL_HANDLE;
    const XrResult r = xrCreateSwapchain(session.session, &info, &swapchain);
    if (XR_SUCCEEDED(r)) {
      EXPECT_EQ(xrDestroySwapchain(swapchain), XR_SUCCESS);
    }
    return r;
  }
};

using SimxrSwapchain = VulkanFixture;

TEST_F(SimxrSwapchain, OffersSrgbFirstAndTheFormatsHelloXrAsksFor) {
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateSwapchainFormats(session.session, 0, &count, nullptr), XR_SUCCESS);
  std::vector<int64_t> formats(count);
  ASSERT_EQ(xrEnumerateSwapchainFormats(session.session, count, &count, formats.data()), XR_SUCCESS);
  ASSERT_FALSE(formats.empty());
  EXPECT_EQ(formats.front(), VK_FORMAT_R8G8B8A8_SRGB);
  for (const int64_t f : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_D32_SFLOAT})
    EXPECT_NE(std::find(formats.begin(), formats.end(), f), formats.end()) << f;
  std::vector<int64_t> short_buffer(1);
  EXPECT_EQ(xrEnumerateSwapchainFormats(session.session, 1, &count, short_buffer.data()), XR_ERROR_SIZE_INSUFFICIENT);
}

TEST(SimxrHeadlessSwapchain, HeadlessSessionsOfferNoFormatsAndNoSwapchains) {
  Client client;  // XR_MND_headless only
  Session session(client);
  ASSERT_EQ(session.create_result, XR_SUCCESS);
  uint32_t count = 99;
  ASSERT_EQ(xrEnumerateSwapchainFormats(session.session, 0, &count, nullptr), XR_SUCCESS);
  EXPECT_EQ(count, 0u);
  XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  info.format = VK_FORMAT_R8G8B8A8_SRGB;
  info.width = info.height = info.sampleCount = info.faceCount = info.arraySize = info.mipCount = 1;
  XrSwapchain swapchain = XR_NULL_HANDLE;
  EXPECT_EQ(xrCreateSwapchain(session.session, &info, &swapchain), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
}

TEST_F(SimxrSwapchain, CreationChecksItsInfo) {
  EXPECT_EQ(create(colour_info()), XR_SUCCESS);
  XrSwapchainCreateInfo info = colour_info();
  info.format = VK_FORMAT_R5G6B5_UNORM_PACK16;
  EXPECT_EQ(create(info), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
  info = colour_info();
  info.createFlags = XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT;
  EXPECT_EQ(create(info), XR_ERROR_FEATURE_UNSUPPORTED);
  info = colour_info(0, 16);
  EXPECT_EQ(create(info), XR_ERROR_VALIDATION_FAILURE);
  info = colour_info();
  info.faceCount = 2;
  EXPECT_EQ(create(info), XR_ERROR_VALIDATION_FAILURE);
  info = colour_info();
  info.usageFlags = XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;  // on a colour format
  EXPECT_EQ(create(info), XR_ERROR_FEATURE_UNSUPPORTED);
  info = colour_info();
  info.format = VK_FORMAT_D32_SFLOAT;
  info.usageFlags = XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  EXPECT_EQ(create(info), XR_SUCCESS);
  info = colour_info();
  info.arraySize = 2;  // a two-layer (multiview) swapchain
  EXPECT_EQ(create(info), XR_SUCCESS);
}

TEST_F(SimxrSwapchain, ImagesAreAcquiredInTurnWaitedAndReleasedInOrder) {
  ColourSwapchain swapchain(session.session, 32, 16);
  ASSERT_EQ(swapchain.create_result, XR_SUCCESS);
  ASSERT_EQ(swapchain.images.size(), 3u);
  XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wait.timeout = XR_INFINITE_DURATION;
  EXPECT_EQ(xrWaitSwapchainImage(swapchain.swapchain, &wait), XR_ERROR_CALL_ORDER_INVALID);  // nothing acquired
  EXPECT_EQ(xrReleaseSwapchainImage(swapchain.swapchain, nullptr), XR_ERROR_CALL_ORDER_INVALID);
  uint32_t index = 99;
  std::vector<uint32_t> indices;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(xrAcquireSwapchainImage(swapchain.swapchain, nullptr, &index), XR_SUCCESS);
    indices.push_back(index);
  }
  EXPECT_EQ(indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(xrAcquireSwapchainImage(swapchain.swapchain, nullptr, &index), XR_ERROR_CALL_ORDER_INVALID);  // all out
  EXPECT_EQ(xrReleaseSwapchainImage(swapchain.swapchain, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // not waited
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(xrWaitSwapchainImage(swapchain.swapchain, &wait), XR_SUCCESS);
    // One waited image at a time: the next acquired one may be waited on only after this release.
    EXPECT_EQ(xrWaitSwapchainImage(swapchain.swapchain, &wait), XR_ERROR_CALL_ORDER_INVALID);
    ASSERT_EQ(xrReleaseSwapchainImage(swapchain.swapchain, nullptr), XR_SUCCESS);
    EXPECT_EQ(xrReleaseSwapchainImage(swapchain.swapchain, nullptr), XR_ERROR_CALL_ORDER_INVALID) << "not waited";
  }
  ASSERT_EQ(xrAcquireSwapchainImage(swapchain.swapchain, nullptr, &index), XR_SUCCESS);
  EXPECT_EQ(index, 0u);  // round again
}

TEST_F(SimxrSwapchain, StaticImageIsAcquiredOnce) {
  XrSwapchainCreateInfo info = colour_info();
  info.createFlags = XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT;
  XrSwapchain swapchain = XR_NULL_HANDLE;
  ASSERT_EQ(xrCreateSwapchain(session.session, &info, &swapchain), XR_SUCCESS);
  uint32_t count = 0;
  ASSERT_EQ(xrEnumerateSwapchainImages(swapchain, 0, &count, nullptr), XR_SUCCESS);
  EXPECT_EQ(count, 1u);
  uint32_t index = 0;
  XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  ASSERT_EQ(xrAcquireSwapchainImage(swapchain, nullptr, &index), XR_SUCCESS);
  ASSERT_EQ(xrWaitSwapchainImage(swapchain, &wait), XR_SUCCESS);
  ASSERT_EQ(xrReleaseSwapchainImage(swapchain, nullptr), XR_SUCCESS);
  EXPECT_EQ(xrAcquireSwapchainImage(swapchain, nullptr, &index), XR_ERROR_CALL_ORDER_INVALID);
  EXPECT_EQ(xrDestroySwapchain(swapchain), XR_SUCCESS);
  EXPECT_EQ(xrDestroySwapchain(swapchain), XR_ERROR_HANDLE_INVALID);
}

TEST_F(SimxrSwapchain, ImagesOfTheWrongTypeAreRefused) {
  ColourSwapchain swapchain(session.session, 32, 16);
  ASSERT_EQ(swapchain.create_result, XR_SUCCESS);
  std::vector<XrSwapchainImageVulkanKHR> images(3, {XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR});
  uint32_t count = 0;
  EXPECT_EQ(xrEnumerateSwapchainImages(swapchain.swapchain, 3, &count,
                                       reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
            XR_ERROR_VALIDATION_FAILURE);
}

// A session begun and run to FOCUSED, a LOCAL space, and one swapchain per eye.
struct SimxrLayers : VulkanFixture {
  XrSpace local = XR_NULL_HANDLE;
  std::unique_ptr<ColourSwapchain> eyes[2];
  XrCompositionLayerProjectionView views[2]{{XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW},
                                            {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW}};
  XrCompositionLayerProjection projection{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
  const XrCompositionLayerBaseHeader* layers[1] = {reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection)};
  XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};

  void SetUp() override {
    VulkanFixture::SetUp();
    ASSERT_EQ(begin_stereo(session.session), XR_SUCCESS);
    ASSERT_EQ(run_frame(session.session), XR_SUCCESS);
    XrReferenceSpaceCreateInfo space{XR_TYPE_REFERENCE_SPACE_CREATE_INFO};
    space.referenceSpaceType = XR_REFERENCE_SPACE_TYPE_LOCAL;
    space.poseInReferenceSpace.orientation.w = 1.0f;
    ASSERT_EQ(xrCreateReferenceSpace(session.session, &space, &local), XR_SUCCESS);
    for (int eye = 0; eye < 2; ++eye) {
      eyes[eye] = std::make_unique<ColourSwapchain>(session.session, 32, 16);
      ASSERT_EQ(eyes[eye]->create_result, XR_SUCCESS);
      views[eye].pose.orientation.w = 1.0f;
      views[eye].subImage.swapchain = eyes[eye]->swapchain;
      views[eye].subImage.imageRect = {{0, 0}, {32, 16}};
    }
    projection.space = local;
    projection.viewCount = 2;
    projection.views = views;
    end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
    end.layerCount = 1;
    end.layers = layers;
  }
  void TearDown() override {
    for (auto& eye : eyes) eye.reset();
    VulkanFixture::TearDown();
  }
  // Waits and begins a frame, then ends it with end.
  XrResult end_frame() {
    XrFrameState state{XR_TYPE_FRAME_STATE};
    if (const XrResult r = xrWaitFrame(session.session, nullptr, &state); XR_FAILED(r)) return r;
    if (const XrResult r = xrBeginFrame(session.session, nullptr); XR_FAILED(r)) return r;
    end.displayTime = state.predictedDisplayTime;
    return xrEndFrame(session.session, &end);
  }
  // Ends the frame begun by end_frame() with no layers, after a failed xrEndFrame.
  void close_frame() {
    XrFrameEndInfo empty = end;
    empty.layerCount = 0;
    empty.layers = nullptr;
    ASSERT_EQ(xrEndFrame(session.session, &empty), XR_SUCCESS);
  }
};

TEST_F(SimxrLayers, NeverReleasedSwapchainHasNothingToShow) {
  EXPECT_EQ(end_frame(), XR_ERROR_LAYER_INVALID);
  close_frame();
}

TEST_F(SimxrLayers, GoodProjectionLayerIsAccepted) {
  for (auto& eye : eyes) ASSERT_EQ(eye->draw(app, red), XR_SUCCESS);
  EXPECT_EQ(end_frame(), XR_SUCCESS);
}

TEST_F(SimxrLayers, EachBadFieldGetsItsCode) {
  for (auto& eye : eyes) ASSERT_EQ(eye->draw(app, red), XR_SUCCESS);
  views[1].subImage.imageRect = {{8, 0}, {32, 16}};  // 8 px past the right edge
  EXPECT_EQ(end_frame(), XR_ERROR_SWAPCHAIN_RECT_INVALID);
  close_frame();
  views[1].subImage.imageRect = {{0, 0}, {32, 16}};
  views[1].subImage.imageArrayIndex = 1;  // the swapchain has one layer
  EXPECT_EQ(end_frame(), XR_ERROR_VALIDATION_FAILURE);
  close_frame();
  views[1].subImage.imageArrayIndex = 0;
  views[0].pose.orientation = {0.0f, 0.0f, 0.0f, 2.0f};
  EXPECT_EQ(end_frame(), XR_ERROR_POSE_INVALID);
  close_frame();
  views[0].pose.orientation = {0.0f, 0.0f, 0.0f, 1.0f};
  projection.viewCount = 1;
  EXPECT_EQ(end_frame(), XR_ERROR_VALIDATION_FAILURE);
  close_frame();
  projection.viewCount = 2;
  projection.space = reinterpret_cast<XrSpace>(&projection);  // not a space
  EXPECT_EQ(end_frame(), XR_ERROR_HANDLE_INVALID);
  close_frame();
  projection.space = local;
  views[0].subImage.swapchain = reinterpret_cast<XrSwapchain>(&projection);
  EXPECT_EQ(end_frame(), XR_ERROR_HANDLE_INVALID);
  close_frame();
  views[0].subImage.swapchain = eyes[0]->swapchain;
  layers[0] = nullptr;  // a null entry in layers
  EXPECT_EQ(end_frame(), XR_ERROR_LAYER_INVALID);
  close_frame();
  XrCompositionLayerCubeKHR cube{XR_TYPE_COMPOSITION_LAYER_CUBE_KHR};  // extension not offered
  layers[0] = reinterpret_cast<XrCompositionLayerBaseHeader*>(&cube);
  EXPECT_EQ(end_frame(), XR_ERROR_LAYER_INVALID);
  close_frame();
  layers[0] = reinterpret_cast<XrCompositionLayerBaseHeader*>(&projection);
  EXPECT_EQ(end_frame(), XR_SUCCESS);
}

TEST_F(SimxrLayers, QuadLayerIsCheckedToo) {
  ASSERT_EQ(eyes[0]->draw(app, red), XR_SUCCESS);
  XrCompositionLayerQuad quad{XR_TYPE_COMPOSITION_LAYER_QUAD};
  quad.space = local;
  quad.eyeVisibility = XR_EYE_VISIBILITY_BOTH;
  quad.subImage = views[0].subImage;
  quad.pose.orientation.w = 1.0f;
  quad.size = {1.0f, 0.5f};
  layers[0] = reinterpret_cast<XrCompositionLayerBaseHeader*>(&quad);
  EXPECT_EQ(end_frame(), XR_SUCCESS);
  quad.subImage.swapchain = eyes[1]->swapchain;  // never released
  EXPECT_EQ(end_frame(), XR_ERROR_LAYER_INVALID);
  close_frame();
}

}  // namespace
}  // namespace mesen::simxr::test
