// `mesen render`: one picture of the talk show (the set and its seated avatars) from one of the
// set's broadcast cameras, written as PNG.
#include <cmath>
#include <cstdint>
#include <optional>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/interrupt_cleanup.hpp"
#include "cli/outputs.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/png_file.hpp"
#include "mesen/render/quality.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/render/vk_check.hpp"
#include "showrender/render_args.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::vector<std::string> avatars;
  std::string set = bundled_set_path();
  std::string camera = "wide";
  std::string expressions;
  std::string size = "1280x720";
  std::string out;
  std::optional<double> time_s;
  std::string conversation = bundled_conversation_path();
  std::uint64_t seed = 1;
  std::optional<float> look_yaw_deg, look_pitch_deg;
  bool software = false;
  std::string quality;
};

void run(const Args& args) {
  // Every argument is checked before the GPU is touched: a typo costs no device start-up.
  cli::check_output_file("--out", args.out, {".png"});
  const PictureSize size = parse_picture_size(args.size);
  std::optional<render::Quality> asked_quality;
  if (!args.quality.empty()) {
    asked_quality = render::parse_quality(args.quality);
    if (!asked_quality) throw cli::UsageError("--quality '" + args.quality + "': expected full or fast");
  }
  PoseOptions pose_options;
  if (!args.expressions.empty()) pose_options.expressions = parse_expression_list(args.expressions);
  pose_options.look_yaw_deg = args.look_yaw_deg;
  pose_options.look_pitch_deg = args.look_pitch_deg;
  if (args.time_s) pose_options.moment = ShowMoment{*args.time_s, args.conversation, args.seed};

  const ShowModels models = load_show_models(args.set, args.avatars.empty() ? bundled_avatar_paths() : args.avatars);
  const broadcast::CameraPreset& camera = broadcast::find_preset(models.cameras, args.camera);
  check_expressions(models, pose_options);
  std::vector<SeatAtMoment> seats_at_moment;
  const std::vector<avatar::AvatarPose> poses = seated_poses(models, pose_options, &seats_at_moment);  // reads --time's conversation
  if (args.time_s) fmt::print("{}", describe_moment(*args.time_s, seats_at_moment));

  render::DeviceOptions device_options;
  if (args.software) device_options.preference = render::DevicePreference::software_only;
  render::Device device(device_options);
  const render::Quality quality = render::choose_quality(asked_quality, device.is_software());
  if (!asked_quality && quality == render::Quality::fast)
    fmt::print("quality fast, the default on a software device ({}); --quality full for the reference picture\n",
               device.name());
  render::Renderer renderer(device, quality);
  // One still picture, up to 8192² at full on a CPU rasteriser: minutes, not a hang.
  renderer.set_frame_timeout_ms(10 * 60 * 1000);
  renderer.set_scene(upload_show(renderer, models, poses));
  const render::OffscreenTarget target(device,
                                       {size.width_px, size.height_px, render::quality_settings(quality).samples});
  const render::ViewTarget view{broadcast::preset_view(camera, float(size.width_px) / float(size.height_px)), &target};
  if (const VkResult r = renderer.render({&view, 1}); r != VK_SUCCESS) throw std::runtime_error(renderer.last_error());
  if (const VkResult r = renderer.finish(); r != VK_SUCCESS) throw std::runtime_error(renderer.last_error());
  const cli::RemovedOnInterrupt partial(args.out + ".partial");  // write_png's temporary name
  render::write_png(args.out, render::read_rgba8(device, target));
  fmt::print("wrote {} ({}x{}, camera {}, {} avatar{}, quality {}) on {}\n", args.out, size.width_px, size.height_px,
             camera.name, models.avatars.size(), models.avatars.size() == 1 ? "" : "s", render::quality_name(quality),
             device.name());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "Render one picture of the talk show from a broadcast camera to PNG");
  cmd->footer(
      "Without --avatar it seats the bundled host (seat a) and guest (seat b) on the bundled set; one --avatar\n"
      "puts that avatar alone in seat a, a second one goes to seat b. Each sits with its hips on its seat's\n"
      "hips anchor, facing its partner. --time T plays the conversation's two mics from the start through the\n"
      "show's speaker detection, speech states and gaze, and poses heads, eyes, lids and mouths as they are at T.\n"
      "--expression and --look-* apply to every avatar, over --time's. Cameras are the\n"
      "set's glTF camera nodes camera_<name> (closeup-a frames seat a). An existing --out file is replaced\n"
      "(re-rendering a frame is the usual case).");
  cmd->add_option("--avatar", args->avatars, "a VRM/glTF avatar; once per seat to fill (seat a, then b, then c where the set has it)");
  cmd->add_option("--set", args->set, "the set (glTF with seat_a, seat_b and camera nodes)")->capture_default_str();
  cmd->add_option("--camera", args->camera, "wide, twoshot, closeup-a, closeup-b (the set's cameras)")->capture_default_str();
  cmd->add_option("--time", args->time_s,
                  "a moment of the conversation [s]: the avatars' gaze, lids and mouths then (without: still, looking ahead)")
      ->check(cli::finite_in(0.0, 1e6));
  cmd->add_option("--conversation", args->conversation, "the conversation for --time: audio with channel k = seat k's mic")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "the gaze's random seed for --time")->check(cli::seed_value())->capture_default_str();
  cmd->add_option("--expression", args->expressions, "expression weights name=weight,… (0…1), as in aa=0.8,blink=1");
  cmd->add_option("--look-yaw", args->look_yaw_deg, "eyes' yaw from the head [deg], + to the avatar's left (lookAt range maps apply)")
      ->check(cli::finite_in(-90.0, 90.0));
  cmd->add_option("--look-pitch", args->look_pitch_deg, "eyes' pitch from the head [deg], + up")->check(cli::finite_in(-90.0, 90.0));
  cmd->add_option("--size", args->size, "picture size WIDTHxHEIGHT [px], each side 1…8192")->capture_default_str();
  cmd->add_option("--quality", args->quality,
                  "full (4x MSAA, 2048² shadow map, 3x3 shadow taps) or fast (1 sample, 1024², 1 tap); default: fast on a "
                  "software device, else full");
  cmd->add_option("--out", args->out, "the PNG to write (its folder must exist; an existing file is replaced)")->required();
  cmd->add_flag("--software", args->software, "render on the CPU (lavapipe), the device golden images are made on");
  cli::examples(cmd, {"mesen render --camera wide --size 1280x720 --out wide.png", "mesen render --time 5 --camera closeup-a --size 640x360 --out closeup.png"});
  cmd->callback([args, cmd] {
    for (const char* needs_time : {"--conversation", "--seed"})
      if (cmd->count(needs_time) && !args->time_s)
        throw cli::UsageError(fmt::format("{} cannot take effect without --time (it is the moment's)", needs_time));
    run(*args);
  });
}

}  // namespace mesen::app
