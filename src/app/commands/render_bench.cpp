// `mesen render-bench`: how fast the renderer draws the talk show (the set, two seated avatars)
// on the device it runs on, per view and quality level: frames per second, the render thread's
// CPU milliseconds a frame, and the GPU milliseconds of each pass (timestamp queries).
#include <array>
#include <chrono>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/progress.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/frame_readback.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/quality.hpp"
#include "mesen/render/renderer.hpp"
#include "showrender/render_args.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::string size;
  bool stereo = false;
  bool show = false;
  int frames = 60;
  bool software = false;
  std::string quality;
  bool json = false;
  bool quiet = false;
};

// One view of a case: a target of this size and layers, looking from the two-shot camera (a
// stereo target's eyes half of a 64 mm eye distance to each side).
struct CaseView {
  PictureSize size;
  uint32_t layers = 1;
};

struct Case {
  std::string name;
  std::vector<CaseView> views;
  bool read_back_program = false;  // the first view's frames to the host, as the recorder takes them
};

struct Result {
  std::string view;
  uint32_t width_px = 0, height_px = 0, layers = 0;
  render::Quality quality = render::Quality::full;
  double fps = 0.0, ms_per_frame = 0.0, cpu_ms = 0.0;
  render::PassTimes gpu;
};

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void check(render::Renderer& renderer, VkResult r) {
  if (r != VK_SUCCESS) throw std::runtime_error(renderer.last_error());
}

// The show's case: the program, both eyes of one performer and four operator previews drawn
// from one prepared world each frame.
Case show_case() {
  Case c{"show: 1280x720 + stereo + 4x320x180", {{{1280, 720}, 1}, {{1512, 1680}, 2}}, true};
  for (int k = 0; k < 4; ++k) c.views.push_back({{320, 180}, 1});
  return c;
}

// on_frame(fraction of the case done) after each timed frame, outside the time measured.
Result run_case(render::Device& device, render::Renderer& renderer, const ShowModels& models,
                const std::vector<render::AvatarInstance>& avatars, const Case& c, int frames,
                const std::function<void(double)>& on_frame) {
  const VkSampleCountFlagBits samples = render::quality_settings(renderer.quality()).samples;
  std::vector<std::unique_ptr<render::OffscreenTarget>> targets;
  std::vector<render::ViewTarget> views;
  for (const CaseView& v : c.views) {
    targets.push_back(std::make_unique<render::OffscreenTarget>(
        device, render::TargetDesc{v.size.width_px, v.size.height_px, samples, v.layers}));
    const float aspect = float(v.size.width_px) / float(v.size.height_px);
    const render::View twoshot = broadcast::preset_view(broadcast::find_preset(models.cameras, "twoshot"), aspect);
    for (uint32_t eye = 0; eye < v.layers; ++eye) {
      render::View view = twoshot;
      if (v.layers == 2)
        view.world_from_view.position_m += view.world_from_view.orientation * glm::vec3(eye == 0 ? -0.032f : 0.032f, 0, 0);
      view.target_layer = eye;
      views.push_back({view, targets.back().get()});
    }
  }
  // The program read back through a ring, as the recorder will: taken when finished, never waited for.
  std::optional<render::FrameReadback> ring;
  if (c.read_back_program) ring.emplace(device, *targets.front());
  std::vector<render::FrameReadback*> readbacks;
  if (ring) readbacks.push_back(&*ring);
  auto take_finished = [&] {
    if (!ring) return;
    while (ring->take(renderer.completed_frame())) ring->release();
  };
  renderer.set_pass_timing(false);
  for (int k = 0; k < 3; ++k) check(renderer, renderer.render(views, readbacks));  // warm-up: pipelines, caches
  check(renderer, renderer.finish());
  take_finished();
  double cpu_s = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    const double cpu_before_s = thread_cpu_s();
    // A live show poses every avatar every frame: hand the poses over again each time.
    if (!renderer.set_avatars(avatars)) throw std::runtime_error(renderer.last_error());
    check(renderer, renderer.render(views, readbacks));
    take_finished();
    cpu_s += thread_cpu_s() - cpu_before_s;
    on_frame(static_cast<double>(k + 1) / frames);
  }
  check(renderer, renderer.finish());
  take_finished();
  if (ring && ring->dropped() > 0)
    fmt::print(stderr, "render-bench: {} of the program's frames dropped by the readback ring\n", ring->dropped());
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The passes' times from frames of their own: a timestamp costs lavapipe a flush, which the
  // frame rate above should not pay.
  renderer.set_pass_timing(true);
  check(renderer, renderer.render(views));
  check(renderer, renderer.finish());
  renderer.set_pass_timing(false);

  Result r;
  r.view = c.name;
  r.width_px = c.views[0].size.width_px;
  r.height_px = c.views[0].size.height_px;
  for (const CaseView& v : c.views) r.layers += v.layers;
  r.quality = renderer.quality();
  r.fps = frames / wall_s;
  r.ms_per_frame = 1e3 * wall_s / frames;
  r.cpu_ms = 1e3 * cpu_s / frames;
  r.gpu = renderer.pass_times();
  return r;
}

std::string gpu_json(const render::PassTimes& t) {
  if (!t.measured) return "null";
  std::string out = "{";
  for (size_t p = 0; p < render::render_pass_count; ++p)
    out += fmt::format("{}\"{}\": {:.3f}", p ? ", " : "", render::render_pass_name(render::RenderPass(p)), t.ms[p]);
  return out + fmt::format(", \"total\": {:.3f}}}", t.total_ms());
}

void print_row(const Result& r) {
  std::string passes;
  for (size_t p = 0; p < render::render_pass_count; ++p)
    passes += r.gpu.measured ? fmt::format(" {:>8.2f}", r.gpu.ms[p]) : fmt::format(" {:>8}", "-");
  fmt::print("{:<36} {:<5} {:>7.1f} {:>9.1f} {:>7.2f} {:>8}{}\n", r.view, render::quality_name(r.quality), r.fps,
             r.ms_per_frame, r.cpu_ms, r.gpu.measured ? fmt::format("{:.1f}", r.gpu.total_ms()) : "-", passes);
}

void run(const Args& args) {
  std::optional<render::Quality> asked;
  if (!args.quality.empty()) {
    asked = render::parse_quality(args.quality);
    if (!asked) throw cli::UsageError("--quality '" + args.quality + "': expected full or fast");
  }
  std::vector<Case> cases;
  // What was asked, and only that: --size alone is one view of that size; with --stereo it is the
  // size of each eye; the show's sizes are its own.
  if (!args.size.empty() && args.show)
    throw cli::UsageError("--size cannot take effect with --show (the show's views are 1280x720, 2x1512x1680 and 4x320x180)");
  const std::optional<PictureSize> size =
      args.size.empty() ? std::nullopt : std::optional<PictureSize>(parse_picture_size(args.size));
  if (size && !args.stereo) cases.push_back({fmt::format("{}x{}", size->width_px, size->height_px), {{*size, 1}}});
  if (args.stereo) {
    const PictureSize eye = size.value_or(PictureSize{1512, 1680});
    cases.push_back({fmt::format("stereo 2x{}x{}", eye.width_px, eye.height_px), {{eye, 2}}});
  }
  if (args.show) cases.push_back(show_case());
  if (cases.empty())
    cases = {{"1280x720", {{{1280, 720}, 1}}},
             {"1920x1080", {{{1920, 1080}, 1}}},
             {"stereo 2x1512x1680", {{{1512, 1680}, 2}}},
             show_case()};

  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  render::DeviceOptions device_options;
  if (args.software) device_options.preference = render::DevicePreference::software_only;
  render::Device device(device_options);
  const std::vector<render::Quality> qualities =
      asked ? std::vector<render::Quality>{*asked} : std::vector<render::Quality>{render::Quality::full, render::Quality::fast};
  std::vector<Result> results;
  if (!args.json)
    fmt::print("render-bench on {}: the set and two avatars, two-shot camera, {} frames a case\n", device.name(),
               args.frames);
  cli::Progress progress = cli::Progress::on_stderr("render-bench", args.quiet);
  const double case_count = static_cast<double>(qualities.size() * cases.size());
  for (const render::Quality quality : qualities) {
    render::Renderer renderer(device, quality);
    const render::Scene scene = upload_show(renderer, models, seated_poses(models, {}));
    renderer.set_scene(scene);
    if (!args.json) {
      const render::QualitySettings q = render::quality_settings(quality);
      const std::string coarse =
          q.coarse_error_px > 0.0f ? fmt::format("coarser avatars where their error is {} px or less", q.coarse_error_px)
                                   : std::string("full avatars");
      fmt::print("\nquality {}: {}x MSAA, {}² shadow map, {} shadow taps, {}; stereo {}\n", render::quality_name(quality),
                 int(q.samples), q.shadow_map_px, q.shadow_kernel_radius ? "3x3" : "1", coarse,
                 renderer.stereo_mode() == render::StereoMode::multiview ? "by multiview" : "layer by layer");
      std::string header = fmt::format("{:<36} {:<5} {:>7} {:>9} {:>7} {:>8}", "view", "qual", "fps", "ms/frame",
                                       "CPU ms", "GPU ms");
      for (size_t p = 0; p < render::render_pass_count; ++p)
        header += fmt::format(" {:>8}", render::render_pass_name(render::RenderPass(p)));
      fmt::print("{}\n", header);
    }
    for (const Case& c : cases) {
      const double cases_done = static_cast<double>(results.size());
      results.push_back(run_case(device, renderer, models, scene.avatars, c, args.frames,
                                 [&](double f) { progress.update((cases_done + f) / case_count); }));
      progress.clear();  // the row prints on stdout, which may be the same terminal
      if (!args.json) print_row(results.back());
    }
  }
  progress.finish();
  if (args.json) {
    fmt::print("[\n");
    for (size_t i = 0; i < results.size(); ++i) {
      const Result& r = results[i];
      fmt::print(
          "  {{\"view\": \"{}\", \"width\": {}, \"height\": {}, \"layers\": {}, \"quality\": \"{}\", \"fps\": {:.3f}, "
          "\"ms_per_frame\": {:.3f}, \"cpu_ms\": {:.3f}, \"gpu_ms\": {}, \"device\": \"{}\"}}{}\n",
          r.view, r.width_px, r.height_px, r.layers, render::quality_name(r.quality), r.fps, r.ms_per_frame, r.cpu_ms,
          gpu_json(r.gpu), device.name(), i + 1 < results.size() ? "," : "");
    }
    fmt::print("]\n");
  }
}

}  // namespace

void add_render_bench_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render-bench", "Frames per second drawing the set with two avatars");
  cmd->footer(
      "Without --size, --stereo or --show: 1280x720, 1920x1080, stereo 2x1512x1680 (the Vive's per-eye size) and\n"
      "the show (a 1280x720 program read back to the host as a recorder would, a stereo pair and four 320x180\n"
      "previews, drawn from one prepared world), all\n"
      "from the two-shot camera, at both quality levels unless --quality picks one. fps counts frames finished\n"
      "per wall-clock second with two frames in flight; CPU ms is the render thread's own CPU time a frame\n"
      "(posing, recording, submitting; waits for the GPU do not count); GPU ms per pass comes from timestamp\n"
      "queries on a frame of its own (skinning and the shadow map once; then per view: opaque colour with the\n"
      "set's depth pre-pass, outlines, blended, resolve).\n"
      "Stereo is one two-layer target drawn by multiview, or layer by layer where the renderer's automatic mode\n"
      "says the device's multiview is not sound (lavapipe).");
  cmd->add_option("--size", args->size, "one view of WIDTHxHEIGHT [px] only; with --stereo, each eye's size");
  cmd->add_flag("--quiet", args->quiet, "no progress line on stderr");
  cmd->add_flag("--stereo", args->stereo, "the stereo case only (2 views of 1512x1680, or of --size)");
  cmd->add_flag("--show", args->show, "the show case only (program, stereo and 4 previews)");
  cmd->add_option("--frames", args->frames, "frames timed per case")->check(cli::integer_in(1, 100000))->capture_default_str();
  cmd->add_option("--quality", args->quality, "full or fast (default: both)");
  cmd->add_flag("--software", args->software, "on the CPU (lavapipe)");
  cmd->add_flag("--json", args->json, "print the table as a JSON list of objects");
  cli::examples(cmd, {"mesen render-bench --software --frames 6", "mesen render-bench --size 1280x720 --quality fast --json"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
