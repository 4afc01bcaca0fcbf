// The render tests' scenes, views and fixture (test_scenes.hpp).
#include "test_scenes.hpp"

#include "mesen/render/shapes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace mesen::render::test {

Scene lit_box_scene() {
  Scene scene;
  scene.meshes.push_back(make_box(glm::vec3(1.0f)));
  scene.materials.push_back({glm::vec4(1.0f)});
  scene.instances.push_back({0, 0, glm::mat4(1.0f)});
  scene.light.direction_world = glm::normalize(lit_box_light_travel);
  scene.light.color = glm::vec3(0.8f);
  scene.light.ambient = glm::vec3(lit_box_ambient);
  scene.clear_color = lit_box_clear;
  return scene;
}

Scene boxes_on_ground_scene() {
  Scene scene;
  scene.meshes.push_back(make_ground_plane(8.0f));
  scene.meshes.push_back(make_box(glm::vec3(1.0f)));
  Mesh tall = make_box(glm::vec3(0.5f, 1.5f, 0.5f));
  // Vertex colours: a gradient from dark at the bottom to full at the top, for the vertex stream.
  for (const glm::vec3& p : tall.positions_object) tall.colors.emplace_back(glm::vec3(0.4f + 0.4f * p.y), 1.0f);
  scene.meshes.push_back(std::move(tall));
  scene.materials = {{glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)},
                     {glm::vec4(0.8f, 0.1f, 0.1f, 1.0f)},
                     {glm::vec4(0.1f, 0.7f, 0.2f, 1.0f)},
                     {glm::vec4(0.2f, 0.3f, 0.9f, 1.0f)}};
  scene.instances.push_back({0, 0, glm::mat4(1.0f)});
  scene.instances.push_back({1, 1, glm::translate(glm::mat4(1.0f), {-1.0f, 0.5f, 0.0f})});
  scene.instances.push_back({1, 2,
                             glm::scale(glm::translate(glm::mat4(1.0f), {0.9f, 0.35f, -0.7f}), glm::vec3(0.7f))});
  scene.instances.push_back({2, 3,
                             glm::rotate(glm::translate(glm::mat4(1.0f), {0.3f, 0.75f, 1.1f}), glm::radians(30.0f),
                                         glm::vec3(0.0f, 1.0f, 0.0f))});
  scene.light.direction_world = glm::normalize(glm::vec3(-1.0f, -3.0f, -2.0f));
  scene.light.color = glm::vec3(0.9f);
  scene.light.ambient = glm::vec3(0.15f);
  scene.clear_color = glm::vec4(0.05f, 0.05f, 0.08f, 1.0f);
  return scene;
}

View front_view(float aspect) {
  View v;
  v.world_from_view = look_at({3.0f, 2.5f, 5.0f}, {0.0f, 0.4f, 0.0f});
  v.fov = symmetric_fov(glm::radians(45.0f), aspect);
  return v;
}

View back_view(float aspect) {
  View v;
  v.world_from_view = look_at({-3.5f, 4.0f, -3.0f}, {0.0f, 0.3f, 0.3f});
  const float up = 0.45f;
  const float down = -0.55f;
  const float half_h = std::atan(std::tan(0.5f * (up - down)) * aspect);
  v.fov = {-half_h * 1.1f, half_h * 0.9f, up, down};
  return v;
}

void RenderTest::SetUp() {
  DeviceOptions options;
  options.app_name = "render_gpu_tests";
  options.preference = DevicePreference::software_only;  // goldens are lavapipe's
  options.validation = true;
  device = std::make_unique<Device>(options);
  renderer = std::make_unique<Renderer>(*device);
}

void RenderTest::TearDown() {
  renderer.reset();  // its destruction is checked too
  std::vector<std::string> messages = device->validation_messages();
  device.reset();
  std::string all;
  for (const std::string& m : messages) all += "\n  " + m;
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s):" << all;
}

RgbaImage RenderTest::render(const Scene& scene, const View& view, uint32_t width_px, uint32_t height_px,
                             VkSampleCountFlagBits samples) {
  OffscreenTarget target(*device, {width_px, height_px, samples});
  renderer->set_scene(scene);
  const ViewTarget vt{view, &target};
  EXPECT_EQ(renderer->render({&vt, 1}), VK_SUCCESS) << renderer->last_error();
  EXPECT_EQ(renderer->finish(), VK_SUCCESS) << renderer->last_error();
  return read_rgba8(*device, target);
}

glm::ivec2 pixel_of(const View& view, const glm::vec3& p_world, uint32_t width_px, uint32_t height_px) {
  const glm::vec4 clip = clip_from_view(view.fov, view.near_m, view.far_m) * view_from_world(view.world_from_view) *
                         glm::vec4(p_world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::ivec2((ndc.x * 0.5f + 0.5f) * float(width_px), (ndc.y * 0.5f + 0.5f) * float(height_px));
}

int srgb_code(float linear) {
  const float l = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
  return static_cast<int>(std::lround(encoded * 255.0f));
}

}  // namespace mesen::render::test
