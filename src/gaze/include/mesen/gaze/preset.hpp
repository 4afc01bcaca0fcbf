// Gaze presets: `paper` is the paper exactly (Table 1, no extras); `natural` switches on the
// extras of GAZE_MODEL.md §4 and is tuned against the human figures of §5.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesen/gaze/episodes.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::gaze {

struct StateGaze {
  double share_R = 0.5;       // gaze amount: share of time looking at the partner
  double mean_look_ms = 1000;  // L: mean length of one look at the partner
};

// Averted targets [ours]: 10–25° off the partner direction, below or to the side more often
// than above.
struct AvertLaw {
  double min_deg = 10.0;
  double max_deg = 25.0;
  double weight_below = 0.4;
  double weight_side = 0.4;  // left and right together
  double weight_above = 0.2;
};

// Saccades on the main sequence and head movements with a latency (GAZE_MODEL.md §4, §5).
struct Dynamics {
  double saccade_base_ms = 25.0;     // duration = base + per_deg · amplitude
  double saccade_ms_per_deg = 2.4;
  double head_latency_ms = 50.0;     // head starts after the eyes
  double head_base_ms = 200.0;       // head movement duration = base + per_deg · amplitude
  double head_ms_per_deg = 4.0;
  bool vor = true;                   // vestibulo-ocular reflex: eyes hold the target while the head moves
  double eye_yaw_limit_deg = 55.0;   // oculomotor range, relative to the head
  double eye_pitch_up_limit_deg = 40.0;
  double eye_pitch_down_limit_deg = 50.0;
};

struct Blinks {
  double conversation_per_min = 26.0;  // Bentivoglio et al. 1997
  double rest_per_min = 17.0;          // used while idle
  double interval_floor_ms = 250.0;    // no two spontaneous blinks closer than this
  double interval_gamma_shape = 2.0;
  double evoked_threshold_deg = 33.0;  // Evinger et al. 1994: ≈97% of shifts over 33°
  double evoked_probability = 0.97;
  double closing_ms = 100.0;           // Stern et al. 1984
  double closed_ms = 50.0;
  double opening_ms = 100.0;
  double lid_follows_pitch = 0.4;      // lid closure per unit of downward eye travel (of the range)
};

struct GazePreset {
  std::string name;
  std::array<StateGaze, kSpeechStateCount> table;  // indexed by SpeechState
  EpisodeLaw episodes;
  double face_probability = 0.7;  // a look at the partner goes to the face, else the upper body
  AvertLaw avert;

  // GAZE_MODEL.md §4 switches; all off in `paper`.
  bool turn_yielding = false;
  bool dynamics = false;
  bool vergence = false;
  bool blinks = false;
  bool camera_awareness = false;
  bool measured_eyes = false;

  double yielding_s = 1.0;                 // length of the yielding state
  double yielding_min_utterance_s = 1.0;   // shorter utterances (backchannels) do not yield
  double camera_look_probability = 0.15;  // share of a host's averted episodes at the camera
  double interpupillary_m = 0.063;
  Dynamics dyn;
  Blinks blink;

  const StateGaze& gaze_for(SpeechState state) const {
    return table[static_cast<int>(state)];
  }
};

GazePreset preset_paper();
GazePreset preset_natural();
std::optional<GazePreset> preset_by_name(std::string_view name);
std::vector<std::string> preset_names();

// Per-avatar personality (§1 step 5): eye share α, head gain β, drawn per shift from N(·, σ).
struct Personality {
  double alpha = 1.0;
  double beta = 1.0;
  double sigma_alpha = 0.0;
  double sigma_beta = 0.0;
  bool is_host = false;  // camera awareness applies to host seats only
};

}  // namespace mesen::gaze
