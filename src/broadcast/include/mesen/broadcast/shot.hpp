// A broadcast shot as the director names it: what it shows, and of which seat. A camera rig gives
// each shot its picture (camera_rigs.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace mesen::broadcast {

enum class ShotKind {
  wide,           // the whole set
  twoshot,        // the performers together
  audience,       // the audience's view of the stage
  closeup,        // one performer's head and shoulders
  over_shoulder,  // one performer over the shoulder of the one facing them
  free,           // the operator's own camera, flown with keys, mouse or a gamepad
};

struct Shot {
  ShotKind kind = ShotKind::twoshot;
  int seat = -1;  // closeup and over_shoulder: the performer shown; -1 for the rest

  bool operator==(const Shot&) const = default;
  bool of_seat(int s) const { return seat == s && (kind == ShotKind::closeup || kind == ShotKind::over_shoulder); }
  bool is_group() const { return seat < 0; }
};

// "wide", "twoshot", "audience", "closeup-a", "ots-b" (seat 0 is a), "free".
std::string shot_name(const Shot& shot);
// The inverse; nullopt for a name that is not a shot (or a seat past `seats`).
std::optional<Shot> parse_shot(std::string_view name, int seats);

}  // namespace mesen::broadcast
