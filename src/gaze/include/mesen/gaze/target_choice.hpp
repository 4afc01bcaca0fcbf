// Which seat is "the partner" for an episode, and which point of it (or off it) is looked at:
// GAZE_MODEL.md §2 (face or upper body, averted points) and §3 (many people).
#pragma once

#include <span>

#include "mesen/gaze/preset.hpp"
#include "mesen/random/rng.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::gaze {

// Whether seat `other` may be the partner of `self` in `self_state` (§3): while listening, a
// person who speaks or yields; while speaking, a listener; when idle, anyone present.
// Falls back to any present seat when nobody fits, so a partner exists whenever anyone is there.
bool is_eligible_partner(std::span<const SeatPoints> seats, int self, SpeechState self_state,
                         int other);

// Picks a partner among the eligible seats, or -1 when the seat is alone. While speaking, a
// listener looked at less recently is favoured: weight = 0.5 s + time since the last look
// (capped at 10 s). last_looked_s[k] is when seat k was last looked at.
int choose_partner(std::span<const SeatPoints> seats, int self, SpeechState self_state,
                   std::span<const double> last_looked_s, double now_s, random::Rng& rng);

// A look at `partner`: the face with the preset's probability, else the upper body.
GazeTarget choose_look(int partner, const GazePreset& preset, random::Rng& rng);

// An averted point near `partner`'s direction (AvertLaw). Hosts with camera awareness on and
// a camera present look at the camera for some of their averted episodes instead.
GazeTarget choose_averted(int partner, const GazePreset& preset, const Personality& who,
                          bool camera_present, random::Rng& rng);

}  // namespace mesen::gaze
