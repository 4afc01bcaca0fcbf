// The set's camera nodes as broadcast presets: names, poses and the views they give.
#include "mesen/broadcast/camera_presets.hpp"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace mesen::broadcast {
namespace {

const show::StudioSet& bundled_set() {
  static const show::StudioSet set = show::load_studio_set(std::string(MESEN_ASSETS_DIR) + "/set/studio.glb");
  return set;
}

TEST(CameraPresets, NodeNamesBecomeShotNames) {
  const std::vector<CameraPreset> presets = camera_presets(bundled_set());
  std::vector<std::string> names;
  for (const CameraPreset& p : presets) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"wide", "twoshot", "closeup-a", "closeup-b"}));
}

TEST(CameraPresets, AnUnknownShotListsTheKnownOnes) {
  const std::vector<CameraPreset> presets = camera_presets(bundled_set());
  try {
    find_preset(presets, "crane");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "camera 'crane': the set has no such camera (it has: wide, twoshot, closeup-a, closeup-b)");
  }
}

TEST(CameraPresets, CloseUpALooksAtTheFirstSeatsHead) {
  const show::StudioSet& set = bundled_set();
  const std::vector<CameraPreset> presets = camera_presets(set);
  const CameraPreset& c = find_preset(presets, "closeup-a");
  // The camera's −Z passes over seat a's hips (the head is above them): in the horizontal plane
  // the direction to the hips and the view direction agree to within a few degrees.
  const glm::vec3 look = c.world_from_camera.orientation * glm::vec3(0, 0, -1);
  const glm::vec3 to_hips = glm::vec3(set.world_from_seat_hips[0][3]) - c.world_from_camera.position_m;
  const glm::vec2 a = glm::normalize(glm::vec2(look.x, look.z)), b = glm::normalize(glm::vec2(to_hips.x, to_hips.z));
  EXPECT_GT(glm::dot(a, b), std::cos(glm::radians(5.0f)));
}

TEST(CameraPresets, TheViewKeepsTheVerticalFieldOfViewAndWidensForTheAspect) {
  const std::vector<CameraPreset> presets = camera_presets(bundled_set());
  const CameraPreset& wide = find_preset(presets, "wide");
  const render::View v = preset_view(wide, 16.0f / 9.0f);
  EXPECT_NEAR(wide.yfov_rad, glm::radians(40.0f), 1e-4f);  // the file keeps 4 decimals
  EXPECT_NEAR(v.fov.angle_up_rad - v.fov.angle_down_rad, wide.yfov_rad, 1e-6f);
  EXPECT_NEAR(std::tan(v.fov.angle_right_rad), std::tan(0.5f * wide.yfov_rad) * 16.0f / 9.0f, 1e-5f);
}

}  // namespace
}  // namespace mesen::broadcast
