// The show file (TOML) the studio runs a show by: its name, rate and seed, the gaze preset, the
// studio's audio (a conversation file or its own interface), and each seat's display name and
// personality (GAZE_MODEL.md §1's α and β, and σ, their spread per shift). With no file, the
// built-in show: two seats, the bundled conversation, preset natural. Every mistake is refused as
// "FILE:LINE:COL: what", and an unknown key is one.
//
//   name = "late-night"        # what participants join by (their --show)
//   rate_hz = 90               # seat states a second (the headsets' rate)
//   seed = 1                   # the gaze's random seed
//   preset = "natural"         # paper | natural
//   [audio]
//   source = "file"            # file | interface
//   file = "talk.flac"         # file: channel k is seat k's mic (relative to this file)
//   device = "Scarlett"        # interface: a device's name (part of it) or index; channel k = seat k
//   [[seats]]                  # one table a seat, in seat order (a, b); two for now
//   name = "Host"
//   alpha = 1.0                # 0…1.5
//   beta = 1.0                 # 0…1.5
//   sigma = 0.05               # 0…0.5
//   host = false               # camera awareness (preset natural) applies to hosts
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mesen/gaze/preset.hpp"
#include "mesen/speech/capture.hpp"

namespace mesen::app {

struct ShowSeat {
  std::string name;  // display name
  gaze::Personality personality;
};

struct ShowFile {
  std::string name = "mesen";
  double rate_hz = 90.0;
  std::uint64_t seed = 1;
  std::string preset = "natural";
  std::string conversation;                 // audio = file (empty: the bundled conversation)
  std::optional<speech::CaptureDevice> mics;  // audio = interface
  std::vector<ShowSeat> seats;              // two
};

// The built-in show: seats "Host" and "Guest", α = β = 1, σ = 0, no camera awareness.
ShowFile default_show();
// Throws cli::UsageError "FILE:LINE:COL: what" for anything wrong in it (a missing file too).
ShowFile read_show_file(const std::filesystem::path& path);

}  // namespace mesen::app
