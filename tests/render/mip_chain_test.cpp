// The CPU mip chain (mip_chain.hpp): level sizes down to 1×1, black and white averaging to the
// sRGB code of linear 0.5 (not to code 128), transparent texels not bleeding into colour, and
// the glTF sampler codes' mip modes.
#include "mip_chain.hpp"

#include "gpu_avatar_materials.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mesen::render {
namespace {

std::vector<uint8_t> checkerboard(uint32_t side) {
  std::vector<uint8_t> rgba;
  for (uint32_t y = 0; y < side; ++y)
    for (uint32_t x = 0; x < side; ++x) {
      const uint8_t v = (x + y) % 2 ? 255 : 0;
      rgba.insert(rgba.end(), {v, v, v, 255});
    }
  return rgba;
}

TEST(MipChain, LevelsHalveDownToOneByOne) {
  EXPECT_EQ(mip_level_count(1, 1), 1u);
  EXPECT_EQ(mip_level_count(256, 256), 9u);
  EXPECT_EQ(mip_level_count(300, 20), 9u);  // 300 150 75 37 18 9 4 2 1
  const std::vector<uint8_t> image(300 * 20 * 4, 100);
  const std::vector<MipLevel> levels = mip_chain(image.data(), 300, 20, false);
  ASSERT_EQ(levels.size(), 8u);
  EXPECT_EQ(levels[0].width_px, 150u);
  EXPECT_EQ(levels[0].height_px, 10u);
  EXPECT_EQ(levels[2].width_px, 37u);
  EXPECT_EQ(levels[4].height_px, 1u) << "a side stops at 1";
  EXPECT_EQ(levels.back().width_px, 1u);
  for (const MipLevel& l : levels) {
    ASSERT_EQ(l.rgba.size(), size_t(l.width_px) * l.height_px * 4);
    EXPECT_EQ(l.rgba[0], 100) << "a flat image stays flat";
  }
}

TEST(MipChain, BlackAndWhiteAverageInLinearLightForSrgb) {
  const std::vector<uint8_t> board = checkerboard(8);
  const MipLevel srgb = mip_chain(board.data(), 8, 8, true)[0];
  const MipLevel data = mip_chain(board.data(), 8, 8, false)[0];
  for (size_t i = 0; i < srgb.rgba.size(); i += 4) {
    EXPECT_EQ(srgb.rgba[i], 188) << "the sRGB code of linear 0.5";
    EXPECT_EQ(data.rgba[i], 128) << "data (UNORM) averages its codes";
    EXPECT_EQ(srgb.rgba[i + 3], 255);
  }
}

TEST(MipChain, TransparentTexelsDoNotBleedTheirColour) {
  // Red opaque, green fully transparent, two of each: the level is red at half alpha.
  const std::vector<uint8_t> texels = {255, 0, 0, 255, 0, 255, 0, 0, 0, 255, 0, 0, 255, 0, 0, 255};
  const MipLevel one = mip_chain(texels.data(), 2, 2, true)[0];
  EXPECT_EQ(one.rgba, (std::vector<uint8_t>{255, 0, 0, 128}));
  // All transparent: their plain mean.
  const std::vector<uint8_t> clear = {255, 0, 0, 0, 0, 255, 0, 0};
  EXPECT_EQ(mip_chain(clear.data(), 2, 1, false)[0].rgba, (std::vector<uint8_t>{128, 128, 0, 0}));
}

TEST(MipChain, AnOddSidesLastTexelJoinsThePairBeforeIt) {
  // 3×1: 0, 0, 255 (data): one texel of three.
  const std::vector<uint8_t> texels = {0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 255};
  EXPECT_EQ(mip_chain(texels.data(), 3, 1, false)[0].rgba, (std::vector<uint8_t>{85, 85, 85, 255}));
}

TEST(MipChain, GltfMinificationFiltersSayWhetherAndHowToUseTheLevels) {
  EXPECT_FALSE(mipmap_mode_from_gltf(9728).has_value()) << "NEAREST: level 0";
  EXPECT_FALSE(mipmap_mode_from_gltf(9729).has_value()) << "LINEAR: level 0";
  EXPECT_EQ(mipmap_mode_from_gltf(9984), VK_SAMPLER_MIPMAP_MODE_NEAREST);
  EXPECT_EQ(mipmap_mode_from_gltf(9985), VK_SAMPLER_MIPMAP_MODE_NEAREST);
  EXPECT_EQ(mipmap_mode_from_gltf(9986), VK_SAMPLER_MIPMAP_MODE_LINEAR);
  EXPECT_EQ(mipmap_mode_from_gltf(9987), VK_SAMPLER_MIPMAP_MODE_LINEAR);
  EXPECT_EQ(mipmap_mode_from_gltf(-1), VK_SAMPLER_MIPMAP_MODE_LINEAR) << "unset: trilinear";
}

}  // namespace
}  // namespace mesen::render
