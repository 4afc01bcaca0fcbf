// `mesen studio`: the show's authority, which the participants join (mesen participant --studio).
#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/render/quality.hpp"
#include "showrender/render_args.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"
#include "studio/address.hpp"
#include "studio/show_file.hpp"
#include "studio/studio_run.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::string listen = "127.0.0.1:7480";
  std::string show = "mesen";
  std::string secret_file;
  std::string conversation = bundled_conversation_path();
  std::uint64_t seed = 1;
  std::optional<double> seconds;
  double rate_hz = 90.0;
  bool virtual_clock = false;
  std::string program_dir;
  std::string program_camera = "auto";
  std::string program_size;
  double program_every_s = 1.0;
  std::string quality;
  std::string record;
  int record_fps = 30;
  int crf = 23;
  std::string x264_preset = "veryfast";
  std::string cut_list;
  std::string states_csv;
  double progress_every_s = 0.0;
  std::string net_impair;
  std::string mics;
  bool participant_mics = false;
  std::optional<double> sync_flash_at_s;
  std::string show_file;
  int seats = 2;
  bool console = false;
  std::string program_window;
};

// What the command line gives explicitly wins over the show file; the file over the defaults.
void run(const Args& a, const CLI::App& cmd) {
  StudioOptions o;
  const auto given = [&cmd](const char* option) { return cmd.count(option) > 0; };
  const ShowFile file = a.show_file.empty() ? default_show(a.seats) : read_show_file(a.show_file);
  if (given("--seats") && !a.show_file.empty() && size_t(a.seats) != file.seats.size())
    throw cli::UsageError(fmt::format("--seats {}: the show file '{}' has {} seats ([[seats]] tables)", a.seats, a.show_file,
                                      file.seats.size()));
  const int seats = int(file.seats.size());
  const bool every_seat_own = std::all_of(file.seats.begin(), file.seats.end(), [](const ShowSeat& s) { return s.audio.has_value(); });
  if (!given("--conversation") && !given("--mics") && file.conversation.empty() && !file.mics && seats != 2 && !every_seat_own && !a.participant_mics)
    throw cli::UsageError(fmt::format("{} seats: the bundled conversation has two mics; give --conversation with a channel a "
                                      "seat (`mesen make-conversation --seats {}` makes one) or --mics",
                                      seats, seats));
  o.set_path = file.set.empty() ? bundled_set_path(seats) : file.set;
  const std::vector<std::string> bundled = bundled_avatar_paths(std::min(seats, 3));
  o.avatar_paths.clear();
  for (int k = 0; k < seats; ++k)
    o.avatar_paths.push_back(file.seats[size_t(k)].avatar.empty() ? bundled[size_t(k)] : file.seats[size_t(k)].avatar);
  const HostPort hp = parse_host_port("--listen", a.listen, true);
  o.listen_host = hp.host;
  o.port = hp.port;
  o.show = given("--show") || a.show_file.empty() ? check_show_name("--show", a.show) : file.name;
  if (!a.secret_file.empty()) o.secret = read_secret_file(a.secret_file);
  o.conversation = given("--conversation") || file.conversation.empty() ? a.conversation : file.conversation;
  o.seed = given("--seed") || a.show_file.empty() ? a.seed : file.seed;
  o.seconds = a.seconds;
  o.rate_hz = given("--rate") || a.show_file.empty() ? a.rate_hz : file.rate_hz;
  o.preset = file.preset;
  o.seats = file.seats;
  if (a.participant_mics)  // every seat without a mic of its own in the show file: its performer's
    for (ShowSeat& seat : o.seats)
      if (!seat.audio) seat.audio = SeatAudio{SeatAudio::Source::participant, {}, {}, 0};
  if (file.mics && !given("--conversation") && !given("--mics")) o.mics = file.mics;
  o.virtual_clock = a.virtual_clock;
  if (!a.program_dir.empty() || !a.record.empty() || !a.cut_list.empty() || a.console || !a.program_window.empty()) {
    ProgramOptions p;
    p.frames_dir = a.program_dir;
    p.frames_every_s = a.program_every_s;
    p.camera = a.program_camera;
    if (!a.program_size.empty()) p.size = parse_picture_size(a.program_size, "--program-size");
    if (!a.quality.empty()) {
      p.quality = render::parse_quality(a.quality);
      if (!p.quality) throw cli::UsageError("--quality '" + a.quality + "': expected full or fast");
    }
    if (!a.record.empty()) p.record = RecordSpec{a.record, a.record_fps, a.crf, a.x264_preset};
    p.cut_list = a.cut_list;
    if (a.sync_flash_at_s) {
      if (a.record.empty()) throw cli::UsageError("--sync-flash-at: marks the recording: give --record too");
      p.sync_flash_at_s = a.sync_flash_at_s;
    }
    p.rules = file.director;
    p.console = a.console;
    if (!a.program_window.empty()) p.program_window = parse_picture_size(a.program_window, "--program-window");
    o.program = p;
  }
  o.states_csv = a.states_csv;
  o.progress_every_s = a.progress_every_s;
  if (!a.net_impair.empty()) o.impairment = parse_impairment_option(a.net_impair);
  if (o.mics && a.virtual_clock) throw cli::UsageError("the show file's audio interface runs on the real clock, not with --virtual-clock");
  if (!a.mics.empty()) {
    if (a.virtual_clock) throw cli::UsageError("--mics: live mics run on the real clock, not with --virtual-clock");
    o.mics = speech::CaptureDevice::from_text(a.mics);
  }
  run_studio(o);
}

}  // namespace

void add_studio_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("studio", "The show's authority: the participants join it over the network");
  cmd->footer(
      "Listens for `mesen participant --studio HOST:PORT`, gives each performer a seat (the same one again\n"
      "when they come back), takes their tracking and, 90 times a second, sends every participant every\n"
      "seat's state: the body its performer sent and the face from the studio's gaze and voice. The audio\n"
      "is the studio's: its audio interface live (--mics, channel k is seat k's mic, as in the paper), or a\n"
      "conversation file (channel k is seat k's mic); a seat nobody has joined\n"
      "sits and talks as in the file. Without --secret-file it listens on this machine only; with one\n"
      "(a file holding a long random passphrase, the same on every participant's PC), a participant proves\n"
      "it knows the secret without sending it, and every packet after is authenticated. Runs until Ctrl-C\n"
      "or --seconds, then prints what it sent, received and refused.\n"
      "\n"
      "The show file (--show-file, TOML; every key optional; options given on the command line win):\n"
      "  name = \"late-night\"      # what participants join by (their --show)\n"
      "  rate_hz = 90             # seat states a second, 10 to 500\n"
      "  seed = 1                 # the gaze's random seed\n"
      "  preset = \"natural\"       # the gaze preset: paper or natural\n"
      "  [audio]\n"
      "  source = \"file\"          # file or interface\n"
      "  file = \"talk.flac\"       # file: channel k is seat k's mic (relative to the show file)\n"
      "  device = \"Scarlett\"      # interface: a device's name (part of it) or index; channel k = seat k\n"
      "  set = \"my_set.glb\"       # the set (relative to the show file); default: the bundled one for 2 or 3\n"
      "  [[seats]]                # one table a seat, a then b then c ... (2 to 8; more than 3 need a set)\n"
      "  name = \"Host\"            # display name, 1 to 32 characters\n"
      "  avatar = \"host.vrm\"      # VRM/glTF (relative to the show file); default: host, guest, panelist\n"
      "  audio = { source = \"file\", file = \"ann.flac\", channel = 0 }  # its own mic; or source =\n"
      "                           # \"interface\" with device and channel (else [audio]'s channel k), or\n"
      "                           # \"participant\": the performer's own (mesen participant --mic/--mic-file)\n"
      "  preset = \"paper\"         # its own gaze preset (else the show's)\n"
      "  head = \"hmd\"             # model, hmd or blend: how everyone draws this seat's head\n"
      "  blend = 0.5              # blend: the share of the gaze model's head turn, 0 to 1\n"
      "  alpha = 1.0              # eye share, 0 to 1.5 (GAZE_MODEL.md section 1)\n"
      "  beta = 1.0               # head gain, 0 to 1.5\n"
      "  sigma = 0.0              # spread of alpha and beta per shift, 0 to 0.5\n"
      "  host = false             # camera awareness (preset natural) applies to hosts\n"
      "  [director]               # the automatic director's thresholds, in seconds\n"
      "  min_shot_s = 2.5         # no cut sooner after the last\n"
      "  turn_before_cut_s = 0.8  # a new speaker's turn this old before it is cut to\n"
      "  backchannel_s = 0.7      # speech shorter than this never cuts\n"
      "  overlap_to_group_s = 2   # both speaking this long: the two-shot\n"
      "  quiet_to_group_s = 2     # nobody speaking this long: the two-shot\n"
      "  max_shot_s = 15          # a shot this long gives way to another angle\n"
      "  reaction_after_s = 5     # a speaker's shot this long may give way to a listener's reaction\n"
      "  reaction_chance = 0.5    # ... with this chance, 0 to 1\n"
      "  wide_every_s = 40        # a turn after this long without a group shot opens wide\n"
      "  dissolve_s = 0           # its changes dissolve over this long (0: it cuts); the console's Enter too\n"
      "Mistakes are refused as FILE:LINE:COL: what; an unknown key is one.");
  cmd->add_option("--show-file", args->show_file,
                  "the show (TOML): name, rate_hz, seed, preset, set, [audio] source/file/device, [[seats]] name/avatar/"
                  "alpha/beta/sigma/host; what the command line gives wins (see the footer)");
  cmd->add_option("--seats", args->seats,
                  "seats in the show without a show file: 2, or 3 (the bundled three-seat set and a third avatar)")
      ->check(cli::integer_in(2, 3))
      ->capture_default_str();
  cmd->add_option("--listen", args->listen, "HOST:PORT to listen on (127.0.0.1 without a secret; * for every address; port 0: any free one)")
      ->capture_default_str();
  cmd->add_option("--show", args->show, "the show's name, which participants join by")->capture_default_str();
  cmd->add_option("--secret-file", args->secret_file, "a file whose first line is the show's passphrase (16 characters or more)");
  cmd->add_option("--conversation", args->conversation, "the studio's audio: channel k = seat k's mic")->capture_default_str();
  cmd->add_option("--mics", args->mics,
                  "the studio's audio interface, live, instead of --conversation: channel k = seat k's mic (a device's "
                  "name, part of it, or its index as `mesen audio-devices` lists it)");
  cmd->add_flag("--participant-mics", args->participant_mics,
                "every seat's mic is its performer's, measured at their PC (mesen participant --mic or --mic-file) "
                "and sent with their tracking; seats the show file gives a mic keep it");
  cmd->add_option("--seed", args->seed, "the gaze's random seed")->check(cli::seed_value())->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "end after this much show time")->check(cli::finite_in(0.1, 1e7));
  cmd->add_option("--rate", args->rate_hz, "seat states sent a second (the headsets' rate) [Hz]")
      ->check(cli::finite_in(10.0, 500.0))
      ->capture_default_str();
  cmd->add_flag("--virtual-clock", args->virtual_clock,
                "the show on a virtual clock: it starts when every seat has joined, and tick k (k / rate s) comes when "
                "every participant (on --virtual-clock too) has sent its frame for it: deterministic, as fast as they draw");
  cmd->add_option("--record", args->record,
                  "record the program to this MP4 file (H.264 and the mixed mics as AAC; playable however the show ends)");
  cmd->add_option("--record-fps", args->record_fps, "the recording's frames a second")->check(CLI::Range(1, 120))->capture_default_str();
  cmd->add_option("--crf", args->crf, "x264's constant rate factor, 0 (lossless) to 51")->check(CLI::Range(0, 51))->capture_default_str();
  cmd->add_option("--x264-preset", args->x264_preset, "x264's speed preset (ultrafast … placebo)")->capture_default_str();
  cmd->add_option("--program-dir", args->program_dir, "write the program's frames there as program_<n>.png");
  cmd->add_option("--program-camera", args->program_camera,
                  "auto (the director cuts), or a camera held: wide, twoshot, audience, closeup-a, ots-a, closeup-b, ots-b, free")
      ->capture_default_str();
  cmd->add_option("--program-size,--record-size", args->program_size,
                  "the program's size WIDTHxHEIGHT [px], recorded and in PNG (default: 1920x1080, or 640x360 on a software "
                  "device)");
  cmd->add_option("--program-every", args->program_every_s, "a PNG program frame every this much show time [s]")
      ->check(cli::finite_in(0.001, 3600.0))
      ->capture_default_str();
  cmd->add_flag("--console", args->console,
                "the operator console: a window with the program, every camera's preview and the seats' meters (keys 1-9, 0 "
                "preview, Space cut, Enter dissolve, A director on/off, R recording on/off, arrows fly the free camera; needs a display)");
  cmd->add_option("--program-window", args->program_window,
                  "a clean window of the program alone, WIDTHxHEIGHT (e.g. 1920x1080), for a streaming tool's window capture "
                  "(needs a display)");
  cmd->add_option("--sync-flash-at", args->sync_flash_at_s,
                  "a white frame in the recording at this show time [s], a clapperboard against a click on a mic at the "
                  "same time, to check the recording's sound and picture are in step")
      ->check(cli::finite_in(0.0, 1e7));
  cmd->add_option("--cut-list", args->cut_list, "write the director's cuts to this CSV file, and as a CMX 3600 EDL beside it (.edl)");
  cmd->add_option("--quality", args->quality, "the program's quality: full or fast (default: fast on a software device)");
  cmd->add_option("--states-csv", args->states_csv,
                  "write every tick's speech state, speaking flag and gaze target per seat to this CSV file");
  cmd->add_option("--net-impair", args->net_impair,
                  "a bad network on purpose for what arrives unreliably, e.g. loss=0.1,jitter_ms=50 (keys loss, duplicate, "
                  "delay_ms, jitter_ms, seed)");
  cmd->add_option("--progress-every", args->progress_every_s, "a progress line on stderr every this much show time [s] (0: none)")
      ->check(cli::finite_in(0.0, 3600.0));
  cli::examples(cmd, {"mesen studio --seconds 60",
                      "mesen studio --listen '*:7480' --secret-file ~/.config/mesen/show.secret"});
  cmd->callback([args, cmd] { run(*args, *cmd); });
}

}  // namespace mesen::app
