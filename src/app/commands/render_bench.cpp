// `mesen render-bench`: how fast the renderer draws the talk show (the set, two seated avatars)
// on the device it runs on: frames per second and the render thread's CPU milliseconds a frame.
#include <array>
#include <chrono>
#include <ctime>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "commands/commands.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/render_args.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::string size;
  bool stereo = false;
  int frames = 60;
  bool software = false;
};

struct Case {
  std::string name;
  PictureSize size;
  bool stereo = false;
};

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void check(render::Renderer& renderer, VkResult r) {
  if (r != VK_SUCCESS) throw std::runtime_error(renderer.last_error());
}

void run_case(render::Device& device, render::Renderer& renderer, const ShowModels& models,
              const std::vector<render::AvatarInstance>& avatars, const Case& c, int frames) {
  const float aspect = float(c.size.width_px) / float(c.size.height_px);
  const render::View twoshot = broadcast::preset_view(broadcast::find_preset(models.cameras, "twoshot"), aspect);
  // Stereo: one two-layer target (multiview where the device's is sound, Renderer::StereoMode),
  // the two-shot camera moved half of a 64 mm eye distance to each side.
  const render::OffscreenTarget target(
      device, render::TargetDesc{c.size.width_px, c.size.height_px, VK_SAMPLE_COUNT_4_BIT, c.stereo ? 2u : 1u});
  std::array<render::ViewTarget, 2> views{};
  for (uint32_t eye = 0; eye < (c.stereo ? 2u : 1u); ++eye) {
    render::View view = twoshot;
    if (c.stereo) view.world_from_view.position_m += view.world_from_view.orientation * glm::vec3(eye == 0 ? -0.032f : 0.032f, 0, 0);
    view.target_layer = eye;
    views[eye] = {view, &target};
  }
  const std::span<const render::ViewTarget> frame_views(views.data(), c.stereo ? 2 : 1);
  for (int k = 0; k < 3; ++k) check(renderer, renderer.render(frame_views));  // warm-up: pipelines, caches
  check(renderer, renderer.finish());
  double cpu_s = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    const double cpu_before_s = thread_cpu_s();
    // A live show poses every avatar every frame: hand the poses over again each time.
    if (!renderer.set_avatars(avatars)) throw std::runtime_error(renderer.last_error());
    check(renderer, renderer.render(frame_views));
    cpu_s += thread_cpu_s() - cpu_before_s;
  }
  check(renderer, renderer.finish());
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{:<28} {:>8.1f} {:>10.2f} {:>10.2f}\n", c.name, frames / wall_s, 1e3 * wall_s / frames, 1e3 * cpu_s / frames);
}

void run(const Args& args) {
  std::vector<Case> cases;
  if (!args.size.empty()) {
    const PictureSize s = parse_picture_size(args.size);
    cases.push_back({fmt::format("{}x{}", s.width_px, s.height_px), s, false});
  }
  if (args.stereo) cases.push_back({"stereo 2x1512x1680", {1512, 1680}, true});
  if (cases.empty())
    cases = {{"1280x720", {1280, 720}, false}, {"1920x1080", {1920, 1080}, false}, {"stereo 2x1512x1680", {1512, 1680}, true}};

  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  render::DeviceOptions device_options;
  if (args.software) device_options.preference = render::DevicePreference::software_only;
  render::Device device(device_options);
  render::Renderer renderer(device);
  const render::Scene scene = upload_show(renderer, models, seated_poses(models, {}));
  renderer.set_scene(scene);
  fmt::print("render-bench on {}: the set and two avatars, 4x MSAA, {} frames a case; stereo {}\n", device.name(),
             args.frames, renderer.stereo_mode() == render::StereoMode::multiview ? "by multiview" : "layer by layer");
  fmt::print("{:<28} {:>8} {:>10} {:>10}\n", "case", "fps", "ms/frame", "CPU ms");
  for (const Case& c : cases) run_case(device, renderer, models, scene.avatars, c, args.frames);
}

}  // namespace

void add_render_bench_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render-bench", "Frames per second drawing the set with two avatars");
  cmd->footer(
      "Without --size or --stereo: 1280x720, 1920x1080 and stereo 2x1512x1680 (the Vive's per-eye size),\n"
      "all from the two-shot camera with 4x MSAA. fps counts frames finished per wall-clock second with two\n"
      "frames in flight; CPU ms is the render thread's own CPU time a frame (posing, recording, submitting;\n"
      "waits for the GPU do not count). Stereo is one two-layer target drawn by multiview, or layer by layer\n"
      "where the renderer's automatic mode says the device's multiview is not sound (lavapipe).");
  cmd->add_option("--size", args->size, "one size WIDTHxHEIGHT [px] only");
  cmd->add_flag("--stereo", args->stereo, "the stereo case only (2 views of 1512x1680)");
  cmd->add_option("--frames", args->frames, "frames timed per case")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_flag("--software", args->software, "on the CPU (lavapipe)");
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
