// `mesen demo`: the whole show on one machine, with no hardware (README's main job).
#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "demo/demo_run.hpp"
#include "showrender/data_dir.hpp"
#include "showrender/render_args.hpp"
#include "studio/address.hpp"
#include "studio/show_file.hpp"

namespace mesen::app {

void add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "The whole show on one machine: a studio and two performers on simulated headsets");
  cmd->footer(
      "Runs `mesen studio` and one `mesen participant --studio` per seat as processes of their own, as on a\n"
      "LAN, each participant on the simulated OpenXR runtime with its seat's scenario (assets/simxr/), the\n"
      "bundled two-mic conversation as the studio's audio. On the virtual clock (the default) the studio's\n"
      "tick and each participant's frame go in step, as fast as the machine draws, and the same show gives\n"
      "the same pictures; --real-time runs it on the wall clock instead. Every --frames-every seconds of show\n"
      "it writes each participant's eyes (OUT/seat_a/frame_<n>.png, both eyes side by side) and the program\n"
      "(OUT/program/program_<n>.png). The program, cut by the automatic director, is recorded whole to\n"
      "OUT/show.mp4 (H.264 with the mixed mics as AAC) with its cuts in OUT/cuts.csv and OUT/cuts.edl (CMX\n"
      "3600). It shows the show's progress, and at the end lists what it wrote and\n"
      "sums up: per seat the time in each speech state and the share of time it looked at its partner against\n"
      "the model's, the frames each participant drew, and what the network carried. Frames of an earlier run\n"
      "in OUT's folders are replaced; nothing else there is touched.");
  cmd->add_option("--seconds", o->seconds, "show time to run [s]")->check(cli::finite_in(0.1, 3600.0))->capture_default_str();
  cmd->add_option("--out", o->out, "the folder for frames, the states CSV and the logs")->capture_default_str();
  cmd->add_flag("--real-time", o->real_time, "run on the wall clock (the headsets and the studio at their rate) instead of a virtual one");
  cmd->add_option("--seats", o->seats,
                  "seats in the show: 2, or 3 (the three-seat set, a third avatar and a conversation made for three mics)")
      ->capture_default_str();
  cmd->add_option("--headset-rate", o->headset_rate_hz, "the simulated headsets' display rate, and the studio's [Hz]")
      ->check(cli::finite_in(10.0, 500.0))
      ->capture_default_str();
  cmd->add_option("--frames-every", o->frames_every_s, "write every view's PNG this often [s of show]")
      ->check(cli::finite_in(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--resolution-scale", o->resolution_scale, "the eyes' size, of the simulated headset's 1512x1680")
      ->check(cli::finite_in(0.1, 1.0))
      ->capture_default_str();
  cmd->add_option("--program-camera", o->program_camera,
                  "auto (the director cuts), or a camera held: wide, twoshot, audience, closeup-a, ots-a, closeup-b, ots-b, free")
      ->capture_default_str();
  cmd->add_option("--program-size,--record-size", o->program_size,
                  "the program's size WIDTHxHEIGHT [px] (default: 1920x1080, or 640x360 on a software device)");
  cmd->add_option("--record", o->record, "record the program to this MP4 file (default: OUT/show.mp4)");
  cmd->add_flag("--no-record", o->no_record, "no recording (the PNG frames only)");
  cmd->add_flag("--console", o->console,
                "open the operator console (the studio's window: program, previews, seats; 1-9, 0 preview, Space cut, A "
                "director on/off, R recording on/off, arrows fly the free camera; needs a display)");
  cmd->add_option("--record-fps", o->record_fps, "the recording's frames a second (at most --headset-rate)")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  cmd->add_option("--quality", o->quality, "full or fast for every view (default: fast on a software device)");
  cmd->add_option("--net-impair", o->net_impair,
                  "with --real-time: a bad network on purpose between the studio and the participants, e.g. "
                  "loss=0.1,jitter_ms=50 (keys loss, duplicate, delay_ms, jitter_ms)");
  cmd->add_option("--show-file", o->show_file,
                  "the studio's show file (mesen studio --help has its keys): preset, personalities, names, audio");
  cmd->add_flag("--participant-mics", o->participant_mics,
                "each seat's mic measured by its participant (its channel of the conversation, as a performer's own mic "
                "would be) and sent with its tracking, instead of the studio hearing the conversation");
  cmd->add_option("--sync-flash-at", o->sync_flash_at_s,
                  "a white frame in the recording at this show time [s]: a clapperboard against a click on a mic")
      ->check(cli::finite_in(0.0, 1e7));
  cmd->add_option("--seed", o->seed, "the gaze's random seed")->check(cli::seed_value())->capture_default_str();
  cli::examples(cmd, {"mesen demo", "mesen demo --seconds 60 --out /tmp/show", "mesen demo --real-time --seconds 10",
                      "mesen demo --seats 3 --seconds 10"});
  cmd->callback([o, cmd] {
    if (!o->program_size.empty()) parse_picture_size(o->program_size, "--program-size");  // refused before any process starts
    if (!o->no_record && o->record_fps > o->headset_rate_hz + 1e-9)
      throw cli::UsageError(fmt::format("--record-fps {}: more frames a second than --headset-rate {:g}", o->record_fps,
                                        o->headset_rate_hz));
    if (o->no_record && !o->record.empty()) throw cli::UsageError("--record and --no-record: one or the other");
    if (o->no_record && o->sync_flash_at_s) throw cli::UsageError("--sync-flash-at marks the recording: not with --no-record");
    if (!o->quality.empty() && o->quality != "full" && o->quality != "fast")
      throw cli::UsageError("--quality '" + o->quality + "': expected full or fast");
    if (!o->show_file.empty()) {  // refused here, before any process starts; its seats are the show's
      const ShowFile file = read_show_file(o->show_file);
      if (cmd->count("--seats") && size_t(o->seats) != file.seats.size())
        throw cli::UsageError(fmt::format("--seats {}: the show file '{}' has {} seats", o->seats, o->show_file.string(), file.seats.size()));
      o->seats = int(file.seats.size());
      // A seat whose mic is its participant's plays the conversation's channel: it needs one.
      o->show_has_audio = !file.conversation.empty() || file.mics ||
                          std::all_of(file.seats.begin(), file.seats.end(), [](const ShowSeat& s) {
                            return s.audio && s.audio->source != SeatAudio::Source::participant;
                          });
      o->show_conversation = file.conversation;
      for (const ShowSeat& s : file.seats)
        o->participant_seats.push_back(s.audio && s.audio->source == SeatAudio::Source::participant);
    }
    if (!o->net_impair.empty()) {
      if (!o->real_time)
        throw cli::UsageError("--net-impair: with --real-time only (on the virtual clock every message goes reliably, in step)");
      if (o->net_impair.find("seed=") != std::string::npos)
        throw cli::UsageError("--net-impair: the demo seeds each process's network itself; leave seed out");
      parse_impairment_option(o->net_impair);
    }
    o->manifest = simxr_manifest_path();
    run_demo(*o);
  });
}

}  // namespace mesen::app
