// One avatar's gaze: from its speech state and the seats around it, where it looks and how
// its head and eyes get there (GAZE_MODEL.md). Time comes in as dt; the controller owns no
// clock and no thread; with the same seed and inputs it gives the same outputs.
#pragma once

#include <cstdint>
#include <vector>

#include "mesen/gaze/blink_process.hpp"
#include "mesen/gaze/motion.hpp"
#include "mesen/gaze/preset.hpp"
#include "mesen/random/rng.hpp"
#include "mesen/gaze/types.hpp"

namespace mesen::gaze {

class GazeController {
 public:
  GazeController(GazePreset preset, Personality personality, std::uint64_t seed);

  GazeOutput update(double dt_s, const GazeInputs& in);

  const GazePreset& preset() const { return preset_; }
  const Personality& personality() const { return personality_; }
  // The operator's live edit: α, β and their spread from the next gaze shift on (the shift under
  // way keeps the α', β' it drew).
  void set_personality(const Personality& personality) { personality_ = personality; }
  // The operator's live change of preset: its amounts and durations from the next episode on,
  // its blinks from now (the episode and the shift under way finish as they were drawn).
  void set_preset(const GazePreset& preset) {
    preset_ = preset;
    blinks_ = BlinkProcess(preset_.blink);
  }
  double now_s() const { return now_s_; }

 private:
  struct Resolved {
    glm::dvec3 in_eyes_m;  // the target point relative to the eyes, in torso axes
    Angles2 direction;             // V_x, V_y
  };

  void redecide_episode(const GazeInputs& in, SpeechState state);
  void advance_episodes(const GazeInputs& in, SpeechState state);
  void take_target(const GazeInputs& in, SpeechState state, bool look);
  Resolved resolve(const GazeInputs& in, const GazeTarget& target) const;
  // A world point relative to the eyes (neutral head), in torso axes.
  glm::dvec3 eyes_from_world(const GazeInputs& in, const glm::dvec3& world_m) const;
  void draw_personality();
  void add_vergence(const Resolved& target, GazeOutput& out) const;

  GazePreset preset_;
  Personality personality_;
  random::Rng rng_;
  BlinkProcess blinks_;

  double now_s_ = 0.0;
  bool started_ = false;
  SpeechState state_ = SpeechState::Idle;
  bool looking_ = false;
  double episode_end_s_ = 0.0;
  GazeTarget target_;
  bool target_changed_ = false;
  std::vector<double> last_looked_s_;

  double alpha_ = 1.0;  // this shift's α', β' (§1 step 5)
  double beta_ = 1.0;

  // Current pose and the movements in progress (dynamics).
  Angles2 head_;
  Angles2 eye_;  // cyclopean, relative to the head
  Movement gaze_move_;
  Movement head_move_;
  Movement eye_move_;  // used when VOR is off
  Angles2 last_head_goal_;
};

}  // namespace mesen::gaze
