// What the test avatar's pictures must show, from its own numbers and hand-worked geometry (not
// from the goldens): a bent elbow puts the forearm where skinning says (through a 300-joint
// skin), a morph weight of 1 moves the mouth by its target, MToon's shade side is the shade
// colour and its lit side the lit colour, the outline rings the silhouette, blended surfaces go
// over opaque ones.
#include "mesen/avatar/pose.hpp"
#include "test_avatar.hpp"
#include "test_scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace mesen::render::test {
namespace {

constexpr uint32_t width_px = 320;
constexpr uint32_t height_px = 240;
const glm::vec4 clear_linear{0.02f, 0.02f, 0.02f, 1.0f};

class AvatarPixels : public RenderTest {
 protected:
  void SetUp() override {
    RenderTest::SetUp();
    handle = renderer->add_avatar(model);
  }
  // One avatar at the origin, lit from the camera's side (light travels −Z) unless told.
  Scene scene_with(const avatar::AvatarPose& pose, glm::vec3 light_travel = {0, 0, -1}, float ambient = 0.2f) const {
    Scene scene;
    scene.avatars.push_back({handle, pose});
    scene.light.direction_world = glm::normalize(light_travel);
    scene.light.color = glm::vec3(1.0f);
    scene.light.ambient = glm::vec3(ambient);
    scene.clear_color = clear_linear;
    return scene;
  }
  static View front_on(const glm::vec3& target_m, float distance_m) {
    View v;
    v.world_from_view = look_at(target_m + glm::vec3(0.0f, 0.0f, distance_m), target_m);
    v.fov = symmetric_fov(glm::radians(40.0f), float(width_px) / float(height_px));
    return v;
  }
  static const uint8_t* at(const RgbaImage& image, const View& view, const glm::vec3& p_world) {
    const glm::ivec2 p = pixel_of(view, p_world, width_px, height_px);
    EXPECT_TRUE(p.x >= 0 && p.y >= 0 && p.x < int(width_px) && p.y < int(height_px)) << p.x << "," << p.y;
    return image.pixel(uint32_t(std::clamp(p.x, 0, int(width_px) - 1)), uint32_t(std::clamp(p.y, 0, int(height_px) - 1)));
  }
  static ::testing::AssertionResult has_linear_color(const uint8_t* p, const glm::vec3& linear, int tolerance) {
    const int want[3] = {srgb_code(linear.r), srgb_code(linear.g), srgb_code(linear.b)};
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(p[c]) - want[c]) > tolerance)
        return ::testing::AssertionFailure() << "pixel (" << int(p[0]) << ", " << int(p[1]) << ", " << int(p[2])
                                             << "), expected (" << want[0] << ", " << want[1] << ", " << want[2]
                                             << ") ±" << tolerance;
    return ::testing::AssertionSuccess();
  }
  static bool is_background(const uint8_t* p) {
    return std::abs(int(p[0]) - srgb_code(clear_linear.r)) <= 1 && std::abs(int(p[1]) - srgb_code(clear_linear.g)) <= 1 &&
           std::abs(int(p[2]) - srgb_code(clear_linear.b)) <= 1;
  }

  avatar::AvatarModel model = load_test_avatar();
  uint32_t handle = 0;
};

TEST_F(AvatarPixels, BentElbowPutsTheForearmWhereCpuSkinningDoes) {
  avatar::AvatarPose pose;
  pose.set_rotation(avatar::HumanoidBone::leftLowerArm, glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)));
  // By hand: 90° about +Z at the elbow (0.45, 1.5) turns a forearm point d metres past the elbow
  // to d metres above it; the front of the tube (z = r) stays in front.
  struct Probe {
    float rest_x_m;
    glm::vec3 bent_m;
  };
  const Probe probes[] = {{0.55f, {elbow_x_m, arm_y_m + 0.10f, arm_radius_m}},
                          {0.625f, {elbow_x_m, arm_y_m + 0.175f, arm_radius_m}}};
  // The pose code agrees on the skinned vertex (ring of x = 0.625, the front vertex): the skin's
  // joints 298 and 299 carry it, past the 256 a byte could index.
  const avatar::EvaluatedPose evaluated = avatar::evaluate_pose(model, pose);
  const avatar::Primitive& tube = model.meshes[0].primitives[0];
  const size_t front_vertex = 7 * 12;
  const avatar::FourInfluences influences = avatar::four_strongest_influences(tube);
  ASSERT_EQ(influences.joints[front_vertex][0], 299);
  glm::vec4 skinned(0.0f);
  for (int k = 0; k < 4; ++k)
    skinned += influences.weights[front_vertex][k] *
               (evaluated.model_from_bind[0][influences.joints[front_vertex][k]] * glm::vec4(tube.positions_m[front_vertex], 1.0f));
  EXPECT_NEAR(glm::distance(glm::vec3(skinned), probes[1].bent_m), 0.0f, 1e-5f);

  const View view = front_on({0.4f, 1.55f, 0.0f}, 1.5f);
  const RgbaImage rest = render(scene_with({}), view, width_px, height_px);
  const RgbaImage bent = render(scene_with(pose), view, width_px, height_px);
  const glm::vec3 lit_front = arm_lit_color * 1.2f;  // N·L = 1: lit colour × (light + ambient GI)
  for (const Probe& p : probes) {
    const glm::vec3 rest_m(p.rest_x_m, arm_y_m, arm_radius_m);
    EXPECT_TRUE(has_linear_color(at(rest, view, rest_m), lit_front, 3)) << "rest forearm at x " << p.rest_x_m;
    EXPECT_TRUE(is_background(at(bent, view, rest_m))) << "the forearm left x " << p.rest_x_m;
    EXPECT_TRUE(has_linear_color(at(bent, view, p.bent_m), lit_front, 3)) << "bent forearm from x " << p.rest_x_m;
    EXPECT_TRUE(is_background(at(rest, view, p.bent_m)));
  }
  // The upper arm does not move.
  EXPECT_TRUE(has_linear_color(at(bent, view, {0.3f, arm_y_m, arm_radius_m}), lit_front, 3));
}

TEST_F(AvatarPixels, AaMorphMovesTheMouthByItsTarget) {
  avatar::AvatarPose aa;
  aa.expression_weights["aa"] = 1.0f;
  ASSERT_EQ(avatar::evaluate_pose(model, aa).morph_weights_by_node[18], std::vector<float>{1.0f});
  const View view = front_on({0.0f, 1.5f, 0.0f}, 1.2f);
  const RgbaImage rest = render(scene_with({}), view, width_px, height_px);
  const RgbaImage open = render(scene_with(aa), view, width_px, height_px);
  // The mouth's front face, at rest and moved down by the target's delta (the face box ends at
  // y = 1.5, so there the mouth stands against the background).
  const glm::vec3 front(0.0f, 0.0f, 0.5f * mouth_size_m.z);
  const glm::vec3 dropped = mouth_centre_m + front - glm::vec3(0.0f, mouth_drop_m, 0.0f);
  EXPECT_TRUE(is_background(at(rest, view, dropped)));
  const uint8_t* p = at(open, view, dropped);
  EXPECT_FALSE(is_background(p));
  EXPECT_GT(p[0], p[2] + 60) << "face yellow, not " << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  EXPECT_GT(p[1], p[2] + 40);
  // The face itself stays where it was.
  EXPECT_EQ(at(rest, view, head_m + glm::vec3(0.05f, 0.05f, 0.05f))[0], at(open, view, head_m + glm::vec3(0.05f, 0.05f, 0.05f))[0]);
}

TEST_F(AvatarPixels, MToonShadeSideIsTheShadeColourAndTheLitSideTheLitColour) {
  // No ambient and no rim, so MToon's lighting (VRMC_materials_mtoon 1.0, "Lighting") is all:
  // facing away from the light (N·L = −1) the ramp gives 0, the shade colour × the light; facing
  // it (N·L = 1), 1: the lit colour. Toony 0.95 makes the ramp N·L ∈ [−0.05, 0.05].
  const View view = front_on({0.3f, arm_y_m, 0.0f}, 1.0f);
  const glm::vec3 front_m(0.3f, arm_y_m, arm_radius_m);
  const RgbaImage from_behind = render(scene_with({}, {0, 0, 1}, 0.0f), view, width_px, height_px);
  EXPECT_TRUE(has_linear_color(at(from_behind, view, front_m), arm_shade_color, 2));
  const RgbaImage from_front = render(scene_with({}, {0, 0, -1}, 0.0f), view, width_px, height_px);
  EXPECT_TRUE(has_linear_color(at(from_front, view, front_m), arm_lit_color, 2));
}

TEST_F(AvatarPixels, OutlineRingsTheSilhouetteAtItsWorldWidth) {
  // Seen front-on the tube's top edge is at y = 1.5 + r; the outline adds outline_width_m around
  // it (world coordinates), in its colour as it is (outlineLightingMixFactor 0).
  const View view = front_on({0.3f, arm_y_m, 0.0f}, 1.0f);
  const RgbaImage image = render(scene_with({}), view, width_px, height_px);
  for (const float x : {0.3f, 0.4f, 0.6f}) {
    const float top = arm_y_m + arm_radius_m;
    EXPECT_TRUE(has_linear_color(at(image, view, {x, top + 0.5f * outline_width_m, 0.0f}), arm_outline_color, 2))
        << "just above the arm at x " << x;
    EXPECT_TRUE(has_linear_color(at(image, view, {x, 2.0f * arm_y_m - top - 0.5f * outline_width_m, 0.0f}),
                                 arm_outline_color, 2))
        << "just below the arm at x " << x;
    EXPECT_TRUE(is_background(at(image, view, {x, top + outline_width_m + 0.01f, 0.0f}))) << "outside at x " << x;
    EXPECT_FALSE(has_linear_color(at(image, view, {x, arm_y_m, arm_radius_m}), arm_outline_color, 20))
        << "the outline hides nothing of the arm at x " << x;
  }
}

TEST_F(AvatarPixels, BlendedSurfacesGoOverEveryOpaqueOne) {
  // The first avatar's face half transparent and unlit (so its colour is exact), a second
  // avatar behind it with its arm across the face: drawn after every opaque surface, the face
  // must show the arm through it, 50/50 in linear colour, whatever the instance order.
  model.materials[1].alpha_mode = avatar::AlphaMode::blend;
  model.materials[1].base_color_factor.a = 0.5f;
  model.materials[1].unlit = true;
  const uint32_t glassy = renderer->add_avatar(model);
  Scene scene = scene_with({});
  scene.avatars[0].avatar = glassy;
  avatar::AvatarPose behind;
  behind.world_from_model = glm::translate(glm::mat4(1.0f), {-0.3f, 0.1f, -0.5f});  // its arm at y = 1.6
  scene.avatars.push_back({handle, behind});
  const View view = front_on({0.0f, 1.6f, 0.0f}, 1.5f);
  const RgbaImage image = render(scene, view, width_px, height_px);
  const glm::vec3 arm_behind = arm_lit_color * 1.2f;
  EXPECT_TRUE(has_linear_color(at(image, view, {0.0f, 1.6f, 0.05f}), 0.5f * face_color + 0.5f * arm_behind, 3));
  EXPECT_TRUE(has_linear_color(at(image, view, {0.0f, 1.67f, 0.05f}), 0.5f * face_color + 0.5f * glm::vec3(clear_linear), 3));
}

// The face (material 1) unlit, white, with a 2×1 sRGB texture through a NEAREST sampler with
// this wrap mode (glTF codes): the left texel (200, 100, 50), the right (30, 160, 220).
avatar::Image add_two_texel_texture(avatar::AvatarModel& model, int wrap) {
  avatar::Image texels;
  texels.width = 2;
  texels.height = 1;
  texels.rgba8 = {200, 100, 50, 255, 30, 160, 220, 255};
  model.images.push_back(texels);
  avatar::Texture texture;
  texture.image = static_cast<int>(model.images.size() - 1);
  texture.mag_filter = texture.min_filter = 9728;
  texture.wrap_s = texture.wrap_t = wrap;
  model.textures.push_back(texture);
  model.materials[1].base_color_texture.texture = static_cast<int>(model.textures.size() - 1);
  model.materials[1].base_color_factor = glm::vec4(1.0f);
  model.materials[1].unlit = true;
  return texels;
}

TEST_F(AvatarPixels, UnlitTextureShowsItsSrgbCodesThroughANearestSampler) {
  // A 2×1 texture on the face, u = 0.25 on its left half and 0.75 on its right: an sRGB image
  // decodes to linear and the sRGB target encodes back, so an unlit surface shows the texels'
  // own codes; glTF's NEAREST (9728) keeps the two apart where LINEAR would mix them.
  const avatar::Image texels = add_two_texel_texture(model, 33071);
  avatar::Primitive& face = model.meshes[1].primitives[0];
  face.uv0.clear();
  for (const glm::vec3& p : face.positions_m) face.uv0.emplace_back(p.x > 0.0f ? 0.75f : 0.25f, 0.5f);
  const uint32_t textured = renderer->add_avatar(model);
  Scene scene = scene_with({});
  scene.avatars[0].avatar = textured;
  const View view = front_on(head_m, 1.0f);
  const RgbaImage image = render(scene, view, width_px, height_px);
  const uint8_t* left = at(image, view, head_m + glm::vec3(-0.04f, 0.05f, 0.05f));
  const uint8_t* right = at(image, view, head_m + glm::vec3(0.04f, 0.05f, 0.05f));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(left[c], texels.rgba8[size_t(c)], 1) << "channel " << c;
    EXPECT_NEAR(right[c], texels.rgba8[size_t(4 + c)], 1) << "channel " << c;
  }
}

TEST_F(AvatarPixels, TextureTransformsAndTheSecondUvSetPickTheTexel) {
  // The 2×1 texture of the test above, every face vertex at u = 0.25 (its left texel) in
  // TEXCOORD_0 and 0.75 (its right texel) in TEXCOORD_1. KHR_texture_transform's offset of +0.5,
  // a half turn (with REPEAT), or texCoord 1 each show the right texel instead.
  add_two_texel_texture(model, 10497);
  avatar::Primitive& face = model.meshes[1].primitives[0];
  face.uv0.assign(face.positions_m.size(), glm::vec2(0.25f, 0.5f));
  face.uv1.assign(face.positions_m.size(), glm::vec2(0.75f, 0.5f));
  const View view = front_on(head_m, 1.0f);
  const auto face_red = [&](const avatar::TextureRef& ref) {
    model.materials[1].base_color_texture = ref;
    Scene scene = scene_with({});
    scene.avatars[0].avatar = renderer->add_avatar(model);
    return int(at(render(scene, view, width_px, height_px), view, head_m + glm::vec3(0.0f, 0.05f, 0.05f))[0]);
  };
  avatar::TextureRef plain;
  plain.texture = 0;
  EXPECT_NEAR(face_red(plain), 200, 1) << "the left texel";
  avatar::TextureRef shifted = plain;
  shifted.offset = {0.5f, 0.0f};
  EXPECT_NEAR(face_red(shifted), 30, 1) << "offset";
  avatar::TextureRef turned = plain;
  turned.rotation_rad = glm::pi<float>();
  EXPECT_NEAR(face_red(turned), 30, 1) << "rotation: (0.25, 0.5) → (−0.25, −0.5), repeated";
  avatar::TextureRef second = plain;
  second.uv_set = 1;
  EXPECT_NEAR(face_red(second), 30, 1) << "TEXCOORD_1";
  avatar::TextureRef scaled = plain;
  scaled.uv_scale = {3.0f, 1.0f};
  EXPECT_NEAR(face_red(scaled), 30, 1) << "scale: 0.75";
  // A quarter turn tells R from its transpose: with v = 0.75, u' = cos·u + sin·v = 0.75 (the right
  // texel), where the transpose would give −0.75, repeated to 0.25 (the left one).
  face.uv0.assign(face.positions_m.size(), glm::vec2(0.25f, 0.75f));
  avatar::TextureRef quarter = plain;
  quarter.rotation_rad = glm::half_pi<float>();
  EXPECT_NEAR(face_red(quarter), 30, 1) << "a quarter turn";
  // The order T · R · S: with scale 0.5 and offset u 0.25 the quarter turn gives
  // u' = 0.5 · 0.75 + 0.25 = 0.625 (right); offsetting first (S · R · T) would move v, not u,
  // giving 0.5 · 0.75 = 0.375 (left).
  avatar::TextureRef all = quarter;
  all.uv_scale = {0.5f, 0.5f};
  all.offset = {0.25f, 0.0f};
  EXPECT_NEAR(face_red(all), 30, 1) << "T · R · S";
}

TEST_F(AvatarPixels, ANormalMapTurnsTheShadingNormalAlongTheTangent) {
  // The face's front (normal +Z) with UVs running along +X and down the image along −Y (so its
  // tangent is +X, the image's top +Y) and a 1×1 normal map of tangent-space (1, 0, 0): the
  // shading normal becomes +X. A light from +X with no
  // ambient grazes the bare face (N·L = 0: black) and lights the mapped one; scale 0 (glTF's
  // normalTexture.scale) flattens the map back to the surface's normal.
  avatar::Image flat;
  flat.width = flat.height = 1;
  flat.rgba8 = {255, 128, 128, 255};
  model.images.push_back(flat);
  avatar::Texture texture;
  texture.image = 0;
  model.textures.push_back(texture);
  avatar::Material& face_material = model.materials[1];
  face_material.metallic_factor = 0.0f;
  face_material.roughness_factor = 1.0f;
  avatar::Primitive& face = model.meshes[1].primitives[0];
  face.uv0.clear();
  for (const glm::vec3& p : face.positions_m) face.uv0.emplace_back(p.x, -p.y);
  const View view = front_on(head_m, 1.0f);
  const auto face_red = [&](bool mapped, float scale) {
    face_material.normal_texture.texture = mapped ? 0 : -1;
    face_material.normal_texture.scale = scale;
    Scene scene = scene_with({}, {-1, 0, 0}, 0.0f);
    scene.avatars[0].avatar = renderer->add_avatar(model);
    return int(at(render(scene, view, width_px, height_px), view, head_m + glm::vec3(0.0f, 0.03f, 0.05f))[0]);
  };
  EXPECT_LT(face_red(false, 1.0f), 5) << "no map: the light grazes the face";
  EXPECT_GT(face_red(true, 1.0f), 150) << "mapped: the normal faces the light";
  EXPECT_LT(face_red(true, 0.0f), 5) << "scale 0: the surface's own normal";
  // Green up (glTF: +Y of the map toward the image's top, here the world's +Y): a map of (0, 1, 0)
  // faces a light from above, and not one from below.
  model.images[0].rgba8 = {128, 255, 128, 255};
  const auto lit_from = [&](glm::vec3 travel) {
    face_material.normal_texture = avatar::TextureRef{};
    face_material.normal_texture.texture = 0;
    Scene scene = scene_with({}, travel, 0.0f);
    scene.avatars[0].avatar = renderer->add_avatar(model);
    return int(at(render(scene, view, width_px, height_px), view, head_m + glm::vec3(0.0f, 0.03f, 0.05f))[0]);
  };
  EXPECT_GT(lit_from({0, -1, 0}), 150) << "lit from above";
  EXPECT_LT(lit_from({0, 1, 0}), 5) << "lit from below";
}

TEST_F(AvatarPixels, AFarTextureIsFilteredThroughItsMipLevels) {
  // A 64×64 black-and-white checkerboard repeated ~150 times across the face: many texels a
  // pixel. Through the mip levels (glTF's default minification, trilinear) the face is the grey
  // of linear 0.5 (sRGB code 188) everywhere; with glTF's NEAREST (level 0 only) it aliases into
  // dark and light pixels.
  avatar::Image board;
  board.width = board.height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const uint8_t v = (x + y) % 2 ? 255 : 0;
      board.rgba8.insert(board.rgba8.end(), {v, v, v, 255});
    }
  model.images.push_back(board);
  avatar::Texture trilinear;
  trilinear.image = 0;
  avatar::Texture nearest = trilinear;
  nearest.min_filter = nearest.mag_filter = 9728;
  model.textures = {trilinear, nearest};
  model.materials[1].base_color_factor = glm::vec4(1.0f);
  model.materials[1].unlit = true;
  avatar::Primitive& face = model.meshes[1].primitives[0];
  face.uv0.clear();
  for (const glm::vec3& p : face.positions_m) face.uv0.emplace_back(p.x * 600.0f, p.y * 600.0f);
  const View view = front_on(head_m, 1.0f);
  const auto face_codes = [&](int texture) {
    model.materials[1].base_color_texture.texture = texture;
    Scene scene = scene_with({});
    scene.avatars[0].avatar = renderer->add_avatar(model);
    const RgbaImage image = render(scene, view, width_px, height_px);
    std::vector<int> codes;
    for (const float dx : {-0.03f, -0.015f, 0.0f, 0.015f, 0.03f})
      for (const float dy : {0.02f, 0.04f, 0.06f}) codes.push_back(at(image, view, head_m + glm::vec3(dx, dy, 0.05f))[0]);
    return codes;
  };
  for (const int code : face_codes(0)) EXPECT_NEAR(code, 188, 6) << "trilinear";
  int far_from_grey = 0;
  for (const int code : face_codes(1)) far_from_grey += std::abs(code - 188) > 30;
  EXPECT_GE(far_from_grey, 5) << "NEAREST samples single texels: black or white, not grey";
}

TEST_F(AvatarPixels, MaskedTexelsBelowTheCutoffAreNotDrawn) {
  // glTF alphaMode MASK (§3.9.4): alpha 0.3 under a cutoff of 0.5 leaves the face out; 0.7 over
  // it draws the face opaque (alpha 1 in the target).
  model.materials[1].alpha_mode = avatar::AlphaMode::mask;
  model.materials[1].alpha_cutoff = 0.5f;
  model.materials[1].base_color_factor.a = 0.3f;
  const uint32_t cut = renderer->add_avatar(model);
  model.materials[1].base_color_factor.a = 0.7f;
  const uint32_t kept = renderer->add_avatar(model);
  const View view = front_on(head_m, 1.0f);
  const glm::vec3 face_front = head_m + glm::vec3(0.05f, 0.05f, 0.05f);
  Scene scene = scene_with({});
  scene.avatars[0].avatar = cut;
  EXPECT_TRUE(is_background(at(render(scene, view, width_px, height_px), view, face_front)));
  scene.avatars[0].avatar = kept;
  const uint8_t* p = at(render(scene, view, width_px, height_px), view, face_front);
  EXPECT_FALSE(is_background(p));
  EXPECT_EQ(p[3], 255);
}

TEST_F(AvatarPixels, ScreenOutlineIsAShareOfTheScreenHeight) {
  // outlineWidthMode screenCoordinates: the width is a share of the screen height, here 0.02 of
  // 240 px = 4.8 px, whatever the distance.
  model.materials[0].mtoon->outline_width_mode = avatar::MToon::OutlineWidthMode::screen_coordinates;
  model.materials[0].mtoon->outline_width_factor = 0.02f;
  const uint32_t screen = renderer->add_avatar(model);
  Scene scene = scene_with({});
  scene.avatars[0].avatar = screen;
  for (const float distance_m : {1.0f, 2.0f}) {
    const View view = front_on({0.4f, arm_y_m, 0.0f}, distance_m);
    const RgbaImage image = render(scene, view, width_px, height_px);
    const glm::ivec2 top = pixel_of(view, {0.4f, arm_y_m + arm_radius_m, 0.0f}, width_px, height_px);
    EXPECT_TRUE(has_linear_color(image.pixel(uint32_t(top.x), uint32_t(top.y - 2)), arm_outline_color, 2))
        << "2 px above the arm at " << distance_m << " m";
    EXPECT_TRUE(is_background(image.pixel(uint32_t(top.x), uint32_t(top.y - 7)))) << "7 px above at " << distance_m << " m";
  }
}

TEST_F(AvatarPixels, InstancesOfAvatarsItDoesNotHoldAreRefused) {
  const AvatarInstance bad{handle + 1, {}};
  EXPECT_FALSE(renderer->set_avatars({&bad, 1}));
  EXPECT_EQ(renderer->last_error(), "Renderer::set_avatars: avatar instance 0 names avatar 1 of 1");
  Scene scene = scene_with({});
  scene.avatars.push_back(bad);
  EXPECT_THROW(renderer->set_scene(scene), std::invalid_argument);
}

}  // namespace
}  // namespace mesen::render::test
