// The talk show drawn on lavapipe under the validation layer: the avatars are where the set's
// seat anchors say, seen through the camera's own projection worked out here on the CPU.
#include <gtest/gtest.h>

#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/view.hpp"
#include "lavapipe_device.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

constexpr uint32_t width_px = 320, height_px = 180;

class ShowRender : public ::testing::Test {
 protected:
  void SetUp() override {
    device = show::test::lavapipe_device("show_render_tests");
  }
  void TearDown() override {
    std::string all;
    for (const std::string& m : device->validation_messages()) all += "\n  " + m;
    EXPECT_TRUE(device->validation_messages().empty()) << "validation messages:" << all;
  }
  // The show (with these avatars) from the camera, read back.
  render::RgbaImage draw(const ShowModels& models, const std::string& camera, const PoseOptions& options = {}) {
    render::Renderer renderer(*device);
    renderer.set_scene(upload_show(renderer, models, seated_poses(models, options)));
    const render::OffscreenTarget target(*device, {width_px, height_px, VK_SAMPLE_COUNT_4_BIT});
    const render::ViewTarget vt{view_of(models, camera), &target};
    EXPECT_EQ(renderer.render({&vt, 1}), VK_SUCCESS) << renderer.last_error();
    EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
    return render::read_rgba8(*device, target);
  }
  static render::View view_of(const ShowModels& models, const std::string& camera) {
    return broadcast::preset_view(broadcast::find_preset(models.cameras, camera), float(width_px) / float(height_px));
  }
  // Vulkan's viewport transform (spec "Coordinate Transformations"): x right, y down, from the
  // view's clip_from_view × view_from_world.
  static glm::ivec2 pixel_of(const render::View& v, const glm::vec3& p_world) {
    const glm::vec4 clip =
        render::clip_from_view(v.fov, v.near_m, v.far_m) * render::view_from_world(v.world_from_view) * glm::vec4(p_world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x + 1.0f) * 0.5f * width_px), int((ndc.y + 1.0f) * 0.5f * height_px)};
  }
  static int difference(const render::RgbaImage& a, const render::RgbaImage& b, glm::ivec2 p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d += std::abs(int(a.pixel(uint32_t(p.x), uint32_t(p.y))[c]) - int(b.pixel(uint32_t(p.x), uint32_t(p.y))[c]));
    return d;
  }

  std::unique_ptr<render::Device> device;
};

TEST_F(ShowRender, EachAvatarCoversItsSeatsChestInTheWideAndTwoShots) {
  const ShowModels with = load_show_models(bundled_set_path(), bundled_avatar_paths());
  const ShowModels without = load_show_models(bundled_set_path(), {});
  for (const std::string camera : {"wide", "twoshot"}) {
    const render::RgbaImage full = draw(with, camera), empty = draw(without, camera);
    for (int seat = 0; seat < 2; ++seat) {
      // 30 cm above the hips, up the seat's +Y: the chest of any grown-up avatar sitting there.
      const glm::mat4& anchor = with.set.world_from_seat_hips[size_t(seat)];
      const glm::vec3 chest = glm::vec3(anchor[3]) + 0.30f * glm::vec3(anchor[1]);
      const glm::ivec2 p = pixel_of(view_of(with, camera), chest);
      ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.x < int(width_px) && p.y < int(height_px)) << camera << " " << p.x << "," << p.y;
      EXPECT_GT(difference(full, empty, p), 30) << camera << " seat " << seat << " at " << p.x << "," << p.y
                                                << ": the set shows through where the avatar should sit";
    }
  }
}

TEST_F(ShowRender, TheCloseUpOfSeatAIsMostlyAvatar) {
  const ShowModels with = load_show_models(bundled_set_path(), bundled_avatar_paths());
  const ShowModels without = load_show_models(bundled_set_path(), {});
  const render::RgbaImage full = draw(with, "closeup-a"), empty = draw(without, "closeup-a");
  // The picture's centre column from a third to two thirds of its height: the face and neck.
  int changed = 0, total = 0;
  for (int y = int(height_px) / 3; y < 2 * int(height_px) / 3; ++y, ++total) changed += difference(full, empty, {width_px / 2, y}) > 30;
  EXPECT_GT(changed, total * 3 / 4) << changed << " of " << total;
}

TEST_F(ShowRender, BlinkCoversTheEyesWhereTheEyeBonesProject) {
  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  PoseOptions blink;
  blink.expressions = {{"blink", 1.0f}};
  const render::RgbaImage open = draw(models, "closeup-a"), closed = draw(models, "closeup-a", blink);
  // Seat a's eye bones (the eyeball centres) from the pose code, through the camera on the CPU:
  // the pupil is there with the eyes open, the lid with them closed.
  const avatar::AvatarModel& host = models.avatars[0];
  const avatar::AvatarPose pose = seated_poses(models, {})[0];
  const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(host, pose);
  int most = 0;
  for (const avatar::HumanoidBone eye : {avatar::HumanoidBone::leftEye, avatar::HumanoidBone::rightEye}) {
    const glm::vec3 eye_world = glm::vec3(pose.world_from_model * evaluated.model_from_node[size_t(host.humanoid.node(eye))][3]);
    const glm::ivec2 p = pixel_of(view_of(models, "closeup-a"), eye_world);
    ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.x < int(width_px) && p.y < int(height_px)) << p.x << "," << p.y;
    most = std::max(most, difference(open, closed, p));
  }
  EXPECT_GT(most, 60) << "neither eye changed when the avatar blinked";
}

TEST_F(ShowRender, TheKeyLightOfSeatALightsItsFace) {
  ShowModels lit = load_show_models(bundled_set_path(), bundled_avatar_paths());
  ShowModels unlit = load_show_models(bundled_set_path(), bundled_avatar_paths());
  std::erase_if(unlit.set.lights, [](const show::SetLight& l) { return l.source.node_name == "key_light_a"; });
  ASSERT_EQ(unlit.set.lights.size() + 1, lit.set.lights.size());
  const render::RgbaImage with_key = draw(lit, "closeup-a"), without_key = draw(unlit, "closeup-a");
  // The face below the eyes (the head bone is at the base of the skull, the eyes above it):
  // brighter with the key light, in every channel.
  const avatar::AvatarModel& host = lit.avatars[0];
  const avatar::AvatarPose pose = seated_poses(lit, {})[0];
  const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(host, pose);
  const glm::vec3 head_world =
      glm::vec3(pose.world_from_model * evaluated.model_from_node[size_t(host.humanoid.node(avatar::HumanoidBone::head))][3]);
  const glm::ivec2 p = pixel_of(view_of(lit, "closeup-a"), head_world);
  ASSERT_TRUE(p.x >= 0 && p.y >= 0 && p.x < int(width_px) && p.y < int(height_px)) << p.x << "," << p.y;
  const uint8_t* a = with_key.pixel(uint32_t(p.x), uint32_t(p.y));
  const uint8_t* b = without_key.pixel(uint32_t(p.x), uint32_t(p.y));
  for (int c = 0; c < 3; ++c) EXPECT_GT(int(a[c]), int(b[c]) + 10) << "channel " << c << " at " << p.x << "," << p.y;
  // Seat b's key light does not reach seat a: the far side of the picture is much the same.
  EXPECT_LT(difference(with_key, without_key, {int(width_px) - 4, 4}), 6);
}

TEST_F(ShowRender, TheFillLightThrowsShadowsAndNothingGetsBrighterForThem) {
  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  render::Renderer renderer(*device);
  render::Scene scene = upload_show(renderer, models, seated_poses(models, {}));
  int casters = 0;
  for (const render::PunctualLight& l : scene.punctual_lights) casters += l.casts_shadows;
  ASSERT_EQ(casters, 1) << "the fill light, alone";
  const render::OffscreenTarget target(*device, {width_px, height_px, VK_SAMPLE_COUNT_4_BIT});
  const render::ViewTarget vt{view_of(models, "twoshot"), &target};
  const auto draw_scene = [&](const render::Scene& s) {
    renderer.set_scene(s);
    EXPECT_EQ(renderer.render({&vt, 1}), VK_SUCCESS) << renderer.last_error();
    EXPECT_EQ(renderer.finish(), VK_SUCCESS) << renderer.last_error();
    return render::read_rgba8(*device, target);
  };
  const render::RgbaImage shadowed = draw_scene(scene);
  for (render::PunctualLight& l : scene.punctual_lights) l.casts_shadows = false;
  const render::RgbaImage unshadowed = draw_scene(scene);
  int darker = 0, brighter = 0;
  for (uint32_t y = 0; y < height_px; ++y)
    for (uint32_t x = 0; x < width_px; ++x) {
      const int d = difference(unshadowed, shadowed, {int(x), int(y)});
      const bool lighter = shadowed.pixel(x, y)[0] > unshadowed.pixel(x, y)[0] + 2;
      darker += d > 15 && !lighter;
      brighter += lighter;
    }
  RecordProperty("darker_pixels", darker);
  // Shadows under and behind the avatars, the chairs and the table: some of the picture, not most.
  EXPECT_GT(darker, int(width_px * height_px) / 100) << darker << " pixels darker";
  EXPECT_LT(darker, int(width_px * height_px) / 3) << darker << " pixels darker";
  EXPECT_EQ(brighter, 0);
}

TEST_F(ShowRender, ThePictureIsNotUniform) {
  const render::RgbaImage image = draw(load_show_models(bundled_set_path(), bundled_avatar_paths()), "wide");
  int lo = 255, hi = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    lo = std::min<int>(lo, image.rgba[i + 1]);
    hi = std::max<int>(hi, image.rgba[i + 1]);
  }
  EXPECT_GT(hi - lo, 100);
}

}  // namespace
}  // namespace mesen::app
