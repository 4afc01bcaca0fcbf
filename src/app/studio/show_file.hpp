// The show file (TOML) the studio runs a show by: its name, rate and seed, the gaze preset, the
// set, the studio's audio (a conversation file or its own interface), and each seat's display
// name, avatar and personality (GAZE_MODEL.md §1's α and β, and σ, their spread per shift). With
// no file, the built-in show: two seats, the bundled set, avatars and conversation, preset natural. Every mistake is refused as
// "FILE:LINE:COL: what", and an unknown key is one.
//
//   name = "late-night"        # what participants join by (their --show)
//   rate_hz = 90               # seat states a second (the headsets' rate)
//   seed = 1                   # the gaze's random seed
//   preset = "natural"         # paper | natural
//   set = "my_set.glb"         # the set (relative to this file); default: the bundled set for 2 or 3 seats
//   [audio]
//   source = "file"            # file | interface
//   file = "talk.flac"         # file: channel k is seat k's mic (relative to this file)
//   device = "Scarlett"        # interface: a device's name (part of it) or index; channel k = seat k
//   [[seats]]                  # one table a seat, in seat order (a, b, c, …); 2 to 8
//   name = "Host"
//   avatar = "host.vrm"        # VRM/glTF (relative to this file); default: the bundled host, guest, panelist
//   audio = { source = "file", file = "host.flac", channel = 0 }   # its own mic (else [audio]'s channel k)
//   audio = { source = "interface", device = "Scarlett", channel = 1 }
//   preset = "paper"           # its own gaze preset (else the show's)
//   head = "hmd"               # model | hmd | blend: the gaze model's head, the headset's, or both
//   blend = 0.5                # blend: the share of the model's head turn, 0…1
//   alpha = 1.0                # 0…1.5
//   beta = 1.0                 # 0…1.5
//   sigma = 0.05               # 0…0.5
//   host = false               # camera awareness (preset natural) applies to hosts
//   [director]                 # the automatic director's thresholds [s] (director.hpp)
//   min_shot_s = 2.5           # no cut sooner after the last
//   turn_before_cut_s = 0.8    # a new speaker's turn this old before it is cut to
//   backchannel_s = 0.7        # speech shorter than this never cuts
//   overlap_to_group_s = 2.0   # both speaking this long: the two-shot
//   quiet_to_group_s = 2.0     # nobody speaking this long: the two-shot
//   max_shot_s = 15            # a shot this long gives way to another angle
//   reaction_after_s = 5       # a speaker's shot this long may give way to a listener's reaction
//   reaction_chance = 0.5      # … with this chance
//   wide_every_s = 40          # a turn after this long without a group shot opens wide
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mesen/broadcast/director.hpp"
#include "mesen/gaze/preset.hpp"
#include "mesen/show/body_solver.hpp"
#include "mesen/speech/capture.hpp"
#include "studio/seat_audio.hpp"

namespace mesen::app {

struct ShowSeat {
  std::string name;    // display name
  std::string avatar;  // the avatar file; empty: the bundled one for its seat
  gaze::Personality personality;
  // How its head is posed, by everyone who draws it (show::HeadMode): the headset's by default.
  show::HeadMode head_mode = show::HeadMode::hmd;
  double blend_weight = 0.5;  // blend: the share of the model's head turn over the headset's
  std::optional<SeatAudio> audio;  // its own mic; none: channel k of the show's [audio]
  std::string preset;              // its own gaze preset (paper | natural); empty: the show's
};

struct ShowFile {
  std::string name = "mesen";
  double rate_hz = 90.0;
  std::uint64_t seed = 1;
  std::string preset = "natural";
  std::string set;                          // empty: the bundled set for the number of seats
  std::string conversation;                 // audio = file (empty: the bundled conversation)
  std::optional<speech::CaptureDevice> mics;  // audio = interface
  std::vector<ShowSeat> seats;              // 2 to net::kMaxSeats
  broadcast::DirectorRules director;        // [director]: the automatic director's thresholds
};

// The built-in show: seats "Host", "Guest" (and "Panelist", then "Seat D", …), α = β = 1, σ = 0,
// no camera awareness.
ShowFile default_show(int seats = 2);
// Throws cli::UsageError "FILE:LINE:COL: what" for anything wrong in it (a missing file too).
ShowFile read_show_file(const std::filesystem::path& path);

}  // namespace mesen::app
