// `mesen studio`: the show's authority. It listens for the participants (src/net over ENet), owns
// the clock and the speech pipeline (the studio's audio: for now a conversation file, channel k
// seat k's mic), runs one gaze controller per seat, and 90 times a second sends every joined
// participant every seat's state: the body its own participant sent (in the world), and the face
// from the gaze and the voice. A seat nobody has joined is seated, its face from the audio.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace mesen::app {

struct StudioOptions {
  std::string listen_host = "127.0.0.1";
  uint16_t port = 7480;
  std::string show = "mesen";
  std::string secret;  // the passphrase; empty: loopback only
  std::string conversation;
  std::uint64_t seed = 1;
  std::optional<double> seconds;  // run this long, then end; none: until Ctrl-C
  double rate_hz = 90.0;
};

// Throws cli::UsageError for options that cannot work (a secretless studio beyond loopback, an
// address in use), std::runtime_error for a failure that ends it.
void run_studio(const StudioOptions& options);

}  // namespace mesen::app
