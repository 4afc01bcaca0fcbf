// `mesen participant`: one performer in the headset, through OpenXR (the simulated runtime
// without one: XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest)).
#include <cstdlib>
#include <memory>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "participant/participant_run.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"
#include "studio/address.hpp"

namespace mesen::app {
namespace {

struct Args {
  bool solo = false;
  std::string seat = "a";
  std::string conversation = bundled_conversation_path();
  std::uint64_t seed = 1;
  std::string set;  // empty: the bundled set for --seats
  int seats = 2;
  std::vector<std::string> avatars;
  std::string quality;
  std::string head = "hmd";
  double blend = 0.5;
  std::string performer;
  std::optional<double> calibrate_s;
  bool validation = false;
  std::string space = "local";
  double resolution_scale = 1.0;
  std::optional<uint64_t> frames;
  std::string mic, mic_file;
  int mic_channel = 0;
  std::string xr_vulkan;
  std::string studio;
  std::string show = "mesen";
  std::string secret_file;
  bool virtual_clock = false;
  std::string net_impair;
};

std::filesystem::path config_home() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0') return xdg;
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') return std::filesystem::path(home) / ".config";
  return std::filesystem::current_path() / ".config";
}

void run(const Args& a) {
  const char last_seat = char('a' + a.seats - 1);
  if (a.seat.size() != 1 || a.seat[0] < 'a' || a.seat[0] > last_seat)
    throw cli::UsageError(fmt::format("--seat '{}': expected a letter from a to {} (--seats {})", a.seat, last_seat, a.seats));
  if (a.solo == !a.studio.empty())
    throw cli::UsageError(a.solo ? "--solo and --studio: one or the other (alone, or joined to a studio's show)"
                                 : "give --studio HOST:PORT to join a studio's show, or --solo to run alone with the other "
                                   "seat from the bundled conversation");
  ParticipantOptions o;
  if (!a.studio.empty()) {
    StudioLink link;
    const HostPort hp = parse_host_port("--studio", a.studio);
    link.host = hp.host;
    link.port = hp.port;
    link.show = check_show_name("--show", a.show);
    link.performer = a.performer.empty() ? "performer-" + a.seat : a.performer;
    link.seat_wanted = uint8_t(a.seat[0] - 'a');
    if (!a.secret_file.empty()) link.secret = read_secret_file(a.secret_file);
    link.virtual_clock = a.virtual_clock;
    if (!a.net_impair.empty()) link.impairment = parse_impairment_option(a.net_impair);
    o.studio = link;
  } else if (!a.net_impair.empty()) {
    throw cli::UsageError("--net-impair: only joined to a studio (--studio)");
  } else if (a.virtual_clock) {
    throw cli::UsageError("--virtual-clock: only joined to a studio (--studio) that runs on one too");
  }
  o.seat = a.seat[0] - 'a';
  o.conversation = a.conversation;
  o.seed = a.seed;
  o.set = a.set.empty() ? bundled_set_path(a.seats) : a.set;
  o.avatars = a.avatars.empty() ? bundled_avatar_paths(a.seats) : a.avatars;
  if (!a.quality.empty()) {
    o.quality = render::parse_quality(a.quality);
    if (!o.quality) throw cli::UsageError("--quality '" + a.quality + "': expected full or fast");
  }
  const auto mode = show::head_mode_from_name(a.head);
  if (!mode) throw cli::UsageError("--head '" + a.head + "': expected model, hmd or blend");
  o.head_mode = *mode;
  o.blend_weight = a.blend;
  o.performer = a.performer;
  o.calibrate_countdown_s = a.calibrate_s;
  o.config_home = config_home();
  o.validation = a.validation;
  if (a.space != "local" && a.space != "stage") throw cli::UsageError("--space '" + a.space + "': expected local or stage");
  o.base = a.space == "stage" ? xr::BaseSpace::stage : xr::BaseSpace::local;
  o.resolution_scale = a.resolution_scale;
  o.frames = a.frames;
  if (a.xr_vulkan == "enable2") o.xr_vulkan = xr::VulkanExtension::enable2;
  else if (a.xr_vulkan == "enable1") o.xr_vulkan = xr::VulkanExtension::enable1;
  else if (!a.xr_vulkan.empty()) throw cli::UsageError("--xr-vulkan '" + a.xr_vulkan + "': expected enable2 or enable1");
  if (!a.mic.empty() && !a.mic_file.empty()) throw cli::UsageError("--mic and --mic-file: one mic or the other");
  if (!a.mic.empty()) o.mic = speech::CaptureDevice::from_text(a.mic);
  o.mic_file = a.mic_file;
  if (a.mic.empty() && a.mic_file.empty() && a.mic_channel != 0)
    throw cli::UsageError("--mic-channel cannot take effect without --mic or --mic-file");
  o.mic_channel = a.mic_channel;
  run_participant(o);
}

}  // namespace

void add_participant_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("participant", "One performer in the headset: their avatar's body and their view of the show");
  cmd->footer(
      "Reads the headset, the two controllers and the chest tracker through OpenXR, turns them into the\n"
      "performer's avatar (torso from the tracker, arms by IK to the controllers, fingers by trigger and\n"
      "squeeze, head and eyes by --head) and draws the performer's stereo view of the set with the other\n"
      "avatar in it. --solo: the other seat talks and looks as in the conversation file (its mic, and this\n"
      "performer's, from the file). Hold menu 2 s, or give --calibrate S, sitting upright and looking ahead\n"
      "(arms out for the countdown) to calibrate; with --performer NAME it is kept in\n"
      "$XDG_CONFIG_HOME/mesen/performers/NAME.toml. Without a headset: the simulated one,\n"
      "XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest). Runs until the runtime ends the session,\n"
      "--frames, or Ctrl-C; then prints frames drawn and missed, CPU and GPU ms per frame.");
  cmd->add_flag("--solo", args->solo, "one performer alone; the other seat from --conversation");
  cmd->add_option("--studio", args->studio, "HOST:PORT of a `mesen studio` to join (instead of --solo)");
  cmd->add_option("--show", args->show, "with --studio: the show's name")->capture_default_str();
  cmd->add_option("--secret-file", args->secret_file, "with --studio: the file holding the show's passphrase");
  cmd->add_option("--net-impair", args->net_impair,
                  "with --studio: a bad network on purpose for what arrives unreliably, e.g. loss=0.1,jitter_ms=50 (keys "
                  "loss, duplicate, delay_ms, jitter_ms, seed)");
  cmd->add_flag("--virtual-clock", args->virtual_clock,
                "with --studio: the show on the runtime's virtual clock, in step with a studio on --virtual-clock (join "
                "first, then each frame waits for the studio's answer to the one before): deterministic, as in mesen demo");
  cmd->add_option("--seat", args->seat, "which seat this performer takes: a, b (or c with --seats 3)")->capture_default_str();
  cmd->add_option("--seats", args->seats,
                  "seats in the show: 2, or 3 (the bundled three-seat set and avatars; the studio's show must have as many)")
      ->check(cli::integer_in(2, 3))
      ->capture_default_str();
  cmd->add_option("--conversation", args->conversation, "audio with channel k = seat k's mic")->capture_default_str();
  cmd->add_option("--seed", args->seed, "the gaze's random seed")->check(cli::seed_value())->capture_default_str();
  cmd->add_option("--set", args->set, "the set (glTF with seat and camera nodes; default: the bundled one for --seats)");
  cmd->add_option("--avatar", args->avatars, "a VRM/glTF avatar per seat (seat a, then b, …; default: the bundled ones)");
  cmd->add_option("--quality", args->quality, "full or fast (render's); default fast on a software device, else full");
  cmd->add_option("--head", args->head,
                  "model (head and eyes from the gaze model), hmd (head from the headset, eyes from the model), blend; "
                  "joined to a studio, the show's head mode for the seat wins")
      ->capture_default_str();
  cmd->add_option("--blend", args->blend, "with --head blend: the share of the model's head turn added to the headset's")
      ->check(cli::finite_in(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--performer", args->performer, "the performer's name: their calibration is read and kept under it");
  cmd->add_option("--calibrate", args->calibrate_s, "calibrate after this countdown [s] from the first frame")
      ->check(cli::finite_in(0.0, 600.0));
  cmd->add_option("--space", args->space, "local (seated, the default) or stage (the room's floor)")->capture_default_str();
  cmd->add_option("--resolution-scale", args->resolution_scale, "of the runtime's recommended eye size, 0.1 to 1")
      ->check(cli::finite_in(0.1, 1.0))
      ->capture_default_str();
  cmd->add_option("--frames", args->frames, "end the session after this many frames")->check(cli::integer_in(1, 100000000));
  cmd->add_option("--mic", args->mic,
                  "the performer's own mic, live: a device's name (part of it) or index as `mesen audio-devices` lists it; "
                  "without: their channel of --conversation. Joined to a studio, measured here and sent with the "
                  "tracking (the studio uses it for seats whose mic is their participant's)");
  cmd->add_option("--mic-file", args->mic_file,
                  "the performer's mic from an audio file instead, played on the show's clock (tests, rehearsals)");
  cmd->add_option("--mic-channel", args->mic_channel, "the mic's (or the file's) input channel, from 0")
      ->check(cli::integer_in(0, 63));
  cmd->add_option("--xr-vulkan", args->xr_vulkan,
                  "enable2 (XR_KHR_vulkan_enable2) or enable1 (XR_KHR_vulkan_enable); default: enable2 where offered");
  cmd->add_flag("--validation", args->validation, "Vulkan validation on; any message fails the run (exit 1)");
  cli::examples(cmd, {"XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) mesen participant --solo --frames 900",
                      "mesen participant --solo --performer alice --calibrate 5"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
