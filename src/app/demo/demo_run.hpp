// `mesen demo`: a whole show on one machine with no hardware. The studio and one participant
// per seat run as processes of their own (as on a LAN), each participant on the simulated OpenXR
// runtime with its seat's scenario, the bundled two-mic conversation as the studio's audio (with
// three seats, the three-seat set and a conversation made for three mics), on a
// virtual clock by default: the same show gives the same pictures. It records the program (the
// director's cameras, the mixed mics) to OUT/show.mp4 with its cut list, writes each participant's
// eye view and the program's frames as PNG now and then, shows its progress, and at the end says
// what it wrote and sums the show up.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mesen::app {

struct DemoOptions {
  double seconds = 20.0;
  std::filesystem::path out = "out/demo";
  bool real_time = false;
  int seats = 2;
  double headset_rate_hz = 30.0;  // the simulated headsets' display rate (and the studio's)
  double frames_every_s = 1.0;    // a PNG of every view this often
  double resolution_scale = 0.2;  // of the simulated headset's 1512×1680 per eye
  std::string program_camera = "auto";  // the director; or a camera held
  std::string program_size;             // empty: the studio's (640x360 on a software device)
  std::filesystem::path record;         // the program's MP4; empty: OUT/show.mp4
  bool no_record = false;
  int record_fps = 30;
  bool console = false;  // the studio's operator console (a display is needed)
  std::string quality;  // full | fast; empty: each process's default
  std::uint64_t seed = 1;
  std::filesystem::path manifest;  // the simulated runtime's OpenXR manifest
  std::string net_impair;          // given to the studio and every participant (--real-time only)
  std::filesystem::path show_file; // the studio's (its presets, personalities, names, audio)
  bool show_has_audio = false;     // the show file gives the audio (else, with 3 seats, one is made)
  std::filesystem::path show_conversation;  // the show file's conversation, if it names one
  // Seats whose mic is measured by their participant (--participant-mics, or the show file's
  // source = "participant"): the participant plays the conversation's channel k as its mic.
  bool participant_mics = false;
  std::vector<bool> participant_seats;  // from the show file
  std::optional<double> sync_flash_at_s;  // the studio's --sync-flash-at
};

// Exit code: 0 when every process ended well; throws cli::UsageError for options that cannot work,
// std::runtime_error when a process failed (naming it and its log).
void run_demo(const DemoOptions& options);

}  // namespace mesen::app
