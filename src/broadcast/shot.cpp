#include "mesen/broadcast/shot.hpp"

namespace mesen::broadcast {

std::string shot_name(const Shot& shot) {
  const std::string seat(1, static_cast<char>('a' + shot.seat));
  switch (shot.kind) {
    case ShotKind::wide: return "wide";
    case ShotKind::twoshot: return "twoshot";
    case ShotKind::audience: return "audience";
    case ShotKind::closeup: return "closeup-" + seat;
    case ShotKind::over_shoulder: return "ots-" + seat;
    case ShotKind::free: return "free";
  }
  return "?";
}

std::optional<Shot> parse_shot(std::string_view name, int seats) {
  if (name == "wide") return Shot{ShotKind::wide};
  if (name == "twoshot") return Shot{ShotKind::twoshot};
  if (name == "audience") return Shot{ShotKind::audience};
  if (name == "free") return Shot{ShotKind::free};
  const auto seat_after = [&](std::string_view prefix) -> int {
    if (!name.starts_with(prefix) || name.size() != prefix.size() + 1) return -1;
    const int seat = name.back() - 'a';
    return seat >= 0 && seat < seats ? seat : -1;
  };
  if (const int s = seat_after("closeup-"); s >= 0) return Shot{ShotKind::closeup, s};
  if (const int s = seat_after("ots-"); s >= 0) return Shot{ShotKind::over_shoulder, s};
  return std::nullopt;
}

}  // namespace mesen::broadcast
