// The two presets. `paper` is Table 1 of the paper; `natural`'s numbers are tuned with
// `mesen gaze-sim --preset natural` against GAZE_MODEL.md §5 (the comparison it prints).
#include "mesen/gaze/preset.hpp"

namespace mesen::gaze {
namespace {

void set(GazePreset& preset, SpeechState state, double share_R, double mean_look_ms) {
  preset.table[static_cast<int>(state)] = {share_R, mean_look_ms};
}

}  // namespace

GazePreset preset_paper() {
  GazePreset p;
  p.name = "paper";
  set(p, SpeechState::SpeechStart, 0.75, 1500);
  set(p, SpeechState::SpeakingLong, 0.75, 1000);
  set(p, SpeechState::SpeakingShort, 0.50, 1000);
  set(p, SpeechState::Listening, 0.75, 1500);
  set(p, SpeechState::Idle, 0.50, 1000);
  // Not in the paper and never entered with turn_yielding off; listed so the table is total.
  set(p, SpeechState::Yielding, 0.75, 1500);
  return p;
}

GazePreset preset_natural() {
  GazePreset p = preset_paper();
  p.name = "natural";
  // Kendon 1967: long utterances begin with the speaker looking away.
  set(p, SpeechState::SpeechStart, 0.15, 800);
  // Argyle & Cook 1976: the speaker looks at the listener ≈41% of the time.
  set(p, SpeechState::SpeakingShort, 0.40, 1000);
  set(p, SpeechState::SpeakingLong, 0.47, 1200);
  // ... and the listener at the speaker ≈75%.
  set(p, SpeechState::Listening, 0.75, 1800);
  set(p, SpeechState::Idle, 0.50, 1000);
  // Kendon 1967: long utterances end with the speaker looking at the listener.
  set(p, SpeechState::Yielding, 0.92, 1500);
  p.turn_yielding = true;
  p.dynamics = true;
  p.vergence = true;
  p.blinks = true;
  p.camera_awareness = true;
  p.measured_eyes = true;
  return p;
}

std::optional<GazePreset> preset_by_name(std::string_view name) {
  if (name == "paper") return preset_paper();
  if (name == "natural") return preset_natural();
  return std::nullopt;
}

std::vector<std::string> preset_names() { return {"paper", "natural"}; }

}  // namespace mesen::gaze
