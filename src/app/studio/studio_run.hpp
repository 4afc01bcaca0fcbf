// `mesen studio`: the show's authority. It listens for the participants (src/net over ENet), owns
// the clock and the speech pipeline (the studio's audio: for now a conversation file, channel k
// seat k's mic), runs one gaze controller per seat, and at the show's rate sends every joined
// participant every seat's state: the body its own participant sent (in the world), and the face
// from the gaze and the voice. A seat nobody has joined is seated, its face from the audio.
//
// Its clock is real time, or virtual (mesen demo): tick k is at k / rate seconds of show, and it
// comes once every seat's participant has sent its frame for that time (after all have joined),
// so the show runs as fast as the slowest participant draws and the same show gives the same
// pictures. A participant that does not answer in 2 s is left out of the step, not waited for.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "mesen/net/impairment.hpp"
#include "mesen/speech/capture.hpp"
#include "showrender/show_scene.hpp"
#include "studio/program.hpp"
#include "studio/show_file.hpp"

namespace mesen::app {

struct StudioOptions {
  std::string listen_host = "127.0.0.1";
  uint16_t port = 7480;
  std::string show = "mesen";
  std::string secret;  // the passphrase; empty: loopback only
  std::string conversation;
  std::uint64_t seed = 1;
  std::optional<double> seconds;  // run this long (of show time), then end; none: until Ctrl-C
  double rate_hz = 90.0;
  bool virtual_clock = false;
  double join_limit_s = 60.0;  // virtual clock: how long every seat has to join before the show
  // The broadcast program: the director's cameras to a recording, PNG frames, a cut list.
  std::optional<ProgramOptions> program;
  std::filesystem::path states_csv;  // every tick's speech states and gaze targets, if named
  double progress_every_s = 0.0;     // a progress line every this much show time (0: none)
  std::optional<net::ImpairmentSpec> impairment;  // a bad network on purpose (fault tests)
  // The studio's own audio interface, live (as in the paper): channel k is seat k's mic; none: the
  // conversation file.
  std::optional<speech::CaptureDevice> mics;
  // The gaze preset and each seat's display name and personality (the show file's).
  std::string preset = "natural";
  std::vector<ShowSeat> seats = default_show().seats;
  // The set and each seat's avatar (avatar_paths[k] sits in seat k; one a seat).
  std::string set_path = bundled_set_path();
  std::vector<std::string> avatar_paths = bundled_avatar_paths();
};

// Throws cli::UsageError for options that cannot work (a secretless studio beyond loopback, an
// address in use), std::runtime_error for a failure that ends it.
void run_studio(const StudioOptions& options);

}  // namespace mesen::app
