// The bundled host avatar (assets/avatars/host.vrm, made by tools/asset_generator): pixel
// checks against the pose code's own geometry: blink closes the lids over the pupils, looking
// left moves the pupils where the skinned pupil mesh projects (its goldens:
// default_avatars_golden_test.cpp). For the checks the pupil material is painted a marker green (the model is plain
// data), so its pixels can be told from lashes, iris and hair. Skipped while the file is absent.
#include "golden_image.hpp"
#include "mesen/avatar/load.hpp"
#include "mesen/avatar/pose.hpp"
#include "mesen/render/png_file.hpp"
#include "test_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace mesen::render::test {
namespace {

const std::string host_path = std::string(MESEN_ASSETS_DIR) + "/avatars/host.vrm";

class HostAvatar : public RenderTest {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(host_path)) GTEST_SKIP() << host_path << " is not there yet";
    RenderTest::SetUp();
    model = avatar::load_avatar(host_path);
  }
  Scene scene_with(uint32_t handle, const avatar::AvatarPose& pose) const {
    Scene scene;
    scene.avatars.push_back({handle, pose});
    scene.light.direction_world = glm::normalize(glm::vec3(-0.3f, -0.6f, -1.0f));
    scene.light.color = glm::vec3(1.0f);
    scene.light.ambient = glm::vec3(0.25f);
    scene.clear_color = glm::vec4(0.05f, 0.05f, 0.08f, 1.0f);
    return scene;
  }
  avatar::AvatarModel model;
};

class HostEyes : public HostAvatar {
 protected:
  static constexpr uint32_t size_px = 256;
  static constexpr float window_m = 0.015f;  // half-size of the square searched round each pupil

  void SetUp() override {
    HostAvatar::SetUp();
    if (IsSkipped()) return;
    for (size_t m = 0; m < model.materials.size(); ++m)
      if (model.materials[m].name == "pupil") pupil_material = static_cast<int>(m);
    ASSERT_GE(pupil_material, 0) << "host.vrm has no material named 'pupil'";
    avatar::Material& pupil = model.materials[static_cast<size_t>(pupil_material)];
    pupil.base_color_factor = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
    if (pupil.mtoon) pupil.mtoon->shade_color_factor = glm::vec3(0.0f, 1.0f, 0.0f);
    handle = renderer->add_avatar(model);
    const int eye = model.humanoid.node(avatar::HumanoidBone::leftEye);
    const glm::vec3 eyes_m(0.0f, glm::vec3(avatar::rest_model_from_node(model)[static_cast<size_t>(eye)][3]).y, 0.0f);
    view.world_from_view = look_at(eyes_m + glm::vec3(0.0f, 0.0f, 0.6f), eyes_m);
    view.fov = symmetric_fov(glm::radians(20.0f), 1.0f);
  }

  // The skinned pupil vertices of one eye (x > 0: the left eye), averaged, in the world.
  glm::vec3 pupil_centre_m(const avatar::AvatarPose& pose, bool left) const {
    const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(model, pose);
    glm::vec3 sum(0.0f);
    int count = 0;
    for (const int n : model.node_order) {
      const avatar::Node& node = model.nodes[static_cast<size_t>(n)];
      if (node.mesh < 0 || node.skin < 0) continue;
      for (const avatar::Primitive& prim : model.meshes[static_cast<size_t>(node.mesh)].primitives) {
        if (prim.material != pupil_material) continue;
        const avatar::FourInfluences inf = avatar::four_strongest_influences(prim);
        for (size_t v = 0; v < prim.positions_m.size(); ++v) {
          glm::vec4 p(0.0f);
          for (int k = 0; k < 4; ++k)
            p += inf.weights[v][k] * (evaluated.model_from_bind[static_cast<size_t>(node.skin)][inf.joints[v][k]] *
                                      glm::vec4(prim.positions_m[v], 1.0f));
          if ((p.x > 0.0f) != left) continue;
          sum += glm::vec3(pose.world_from_model * p);
          ++count;
        }
      }
    }
    EXPECT_GT(count, 0);
    return sum / float(std::max(count, 1));
  }

  static bool is_marker(const uint8_t* p) { return p[1] > 150 && p[0] < 90 && p[2] < 90; }

  // Marker pixels in the window round a world point: how many, and their mean position.
  struct Blob {
    int count = 0;
    glm::vec2 centre_px{0.0f};
  };
  Blob marker_blob(const RgbaImage& image, const glm::vec3& around_m) const {
    const glm::ivec2 lo = pixel_of(view, around_m + glm::vec3(-window_m, window_m, 0.0f), size_px, size_px);
    const glm::ivec2 hi = pixel_of(view, around_m + glm::vec3(window_m, -window_m, 0.0f), size_px, size_px);
    Blob b;
    for (int y = std::max(lo.y, 0); y <= std::min(hi.y, int(size_px) - 1); ++y)
      for (int x = std::max(lo.x, 0); x <= std::min(hi.x, int(size_px) - 1); ++x)
        if (is_marker(image.pixel(uint32_t(x), uint32_t(y)))) {
          ++b.count;
          b.centre_px += glm::vec2(float(x) + 0.5f, float(y) + 0.5f);
        }
    if (b.count > 0) b.centre_px /= float(b.count);
    return b;
  }
  glm::vec2 projected(const glm::vec3& p_m) const {
    const glm::vec4 clip = clip_from_view(view.fov, view.near_m, view.far_m) * view_from_world(view.world_from_view) *
                           glm::vec4(p_m, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return (ndc * 0.5f + 0.5f) * float(size_px);
  }

  int pupil_material = -1;
  uint32_t handle = 0;
  View view;
};

TEST_F(HostEyes, BlinkClosesTheLidsOverThePupils) {
  avatar::AvatarPose blink;
  blink.expression_weights["blink"] = 1.0f;
  const RgbaImage open = render(scene_with(handle, {}), view, size_px, size_px);
  const RgbaImage closed = render(scene_with(handle, blink), view, size_px, size_px);
  write_png(output_dir() + "/host_eyes_open.png", open);  // to look at when a check fails
  write_png(output_dir() + "/host_eyes_blink.png", closed);
  for (const bool left : {true, false}) {
    const glm::vec3 pupil = pupil_centre_m({}, left);
    EXPECT_GT(marker_blob(open, pupil).count, 20) << (left ? "left" : "right") << " pupil seen when open";
    EXPECT_EQ(marker_blob(closed, pupil).count, 0) << (left ? "left" : "right") << " pupil hidden when closed";
    // Where the pupil was, the lid: skin (r > g > b, bright), not pupil, iris or eye white.
    const glm::ivec2 p = pixel_of(view, pupil, size_px, size_px);
    const uint8_t* lid = closed.pixel(uint32_t(p.x), uint32_t(p.y));
    EXPECT_TRUE(lid[0] > 120 && lid[0] > lid[1] && lid[1] > lid[2])
        << "lid colour " << int(lid[0]) << "," << int(lid[1]) << "," << int(lid[2]);
  }
}

TEST_F(HostEyes, LookingLeftMovesThePupilsWhereTheEyeBonesTakeThem) {
  avatar::AvatarPose look;
  look.look = avatar::LookAngles{25.0f, 0.0f};  // toward the avatar's left (+X): image right
  const RgbaImage ahead = render(scene_with(handle, {}), view, size_px, size_px);
  const RgbaImage left = render(scene_with(handle, look), view, size_px, size_px);
  write_png(output_dir() + "/host_eyes_look_left.png", left);
  for (const bool left_eye : {true, false}) {
    const glm::vec3 rest_m = pupil_centre_m({}, left_eye);
    const glm::vec3 turned_m = pupil_centre_m(look, left_eye);
    const Blob before = marker_blob(ahead, rest_m);
    const Blob after = marker_blob(left, rest_m);
    ASSERT_GT(before.count, 20);
    ASSERT_GT(after.count, 10);
    const glm::vec2 expected_before = projected(rest_m);
    const glm::vec2 expected_after = projected(turned_m);
    EXPECT_GT(expected_after.x - expected_before.x, 3.0f) << "the eye bones turn the pupils right in the image";
    EXPECT_NEAR(before.centre_px.x, expected_before.x, 1.5f);
    EXPECT_NEAR(before.centre_px.y, expected_before.y, 1.5f);
    EXPECT_NEAR(after.centre_px.x, expected_after.x, 1.5f);
    EXPECT_NEAR(after.centre_px.y, expected_after.y, 1.5f);
  }
}

}  // namespace
}  // namespace mesen::render::test
