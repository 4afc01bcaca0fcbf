// The automatic director: which shot is on program, from who holds a turn, with the idioms of TV
// talk shows (He, Cohen & Salesin's virtual cinematographer, 1996; audio-driven switchers): the
// speaker who holds the floor in close-up or over the shoulder, the group when both speak or
// nobody does, a listener's reaction now and then, a wide shot now and then in a long exchange,
// and never twitchy: a shot lasts at least min_shot_s, a turn cuts only once it has lasted
// turn_before_cut_s (so a backchannel never cuts), no shot outlasts max_shot_s.
// Deterministic: time is the caller's, and the reactions' chance comes from an explicit seed.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mesen/broadcast/shot.hpp"
#include "mesen/random/rng.hpp"

namespace mesen::broadcast {

struct DirectorRules {
  double min_shot_s = 2.5;            // no cut comes sooner after the last
  double turn_before_cut_s = 0.8;     // a new speaker's turn this old before it is cut to
  double backchannel_s = 0.7;         // speech shorter than this never cuts (≤ turn_before_cut_s)
  double overlap_to_group_s = 2.0;    // two speaking together this long: the two-shot
  double quiet_to_group_s = 2.0;      // nobody speaking this long: the two-shot
  double max_shot_s = 15.0;           // a shot this long gives way to another angle
  double reaction_after_s = 5.0;      // a speaker's shot this long may give way to a listener's
  double reaction_chance = 0.5;       // … with this chance, drawn once a shot
  double wide_every_s = 40.0;         // a turn after this long without a group shot opens wide
  double dissolve_s = 0.0;            // its changes dissolve over this long (0: it cuts; ≤ min_shot_s)
  uint64_t seed = 1;
};

// Throws std::invalid_argument naming the rule that is out of range or contradicts another.
void check_rules(const DirectorRules& rules);

struct Cut {
  double time_s = 0.0;  // where the change starts
  Shot shot;
  std::string reason;
  double dissolve_s = 0.0;  // a dissolve from the shot before over this long; 0: a cut
  bool operator==(const Cut&) const = default;
};

class Director {
 public:
  // seats ≥ 2. Throws std::invalid_argument for bad rules or seats.
  Director(int seats, DirectorRules rules, Shot first = Shot{ShotKind::twoshot});

  // Per tick, times never going back; speaking[k]: seat k holds a turn now (its speech state is
  // one of speaking). Returns the shot on program after this tick.
  const Shot& update(double time_s, std::span<const bool> speaking);
  const Shot& program() const { return program_; }
  double shot_age_s(double time_s) const { return time_s - shot_since_s_; }

  // What the director would take now, were the shot's minimum length over (the console's
  // "next"); nothing when it would stay.
  std::optional<Cut> next(double time_s) const;

  // The operator's cut (or dissolve over dissolve_s): taken at once, and the director pauses
  // until resume().
  void take(double time_s, Shot shot, double dissolve_s = 0.0);
  void resume() { automatic_ = true; }
  void pause() { automatic_ = false; }  // the program stays until the operator cuts or resumes
  bool automatic() const { return automatic_; }

  const std::vector<Cut>& cuts() const { return cuts_; }
  const DirectorRules& rules() const { return rules_; }

 private:
  struct Decision {
    Shot shot;
    const char* reason;
  };
  struct Run {
    bool on = false;
    double since_s = 0.0;
  };
  std::optional<Decision> decide(double time_s) const;
  int solo_speaker(double time_s) const;
  double overlap_s(double time_s) const;
  double quiet_s(double time_s) const;
  Shot group_shot() const;
  Shot next_group(const Shot& shot) const;
  Shot speaker_shot(int seat) const;
  void cut(double time_s, const Shot& shot, const char* reason, double dissolve_s);

  int seats_;
  DirectorRules rules_;
  random::Rng rng_;
  std::vector<Run> runs_;
  Shot program_;
  double shot_since_s_ = 0.0, last_group_s_ = 0.0, last_voice_s_ = 0.0;
  bool started_ = false, automatic_ = true;
  bool reaction_drawn_ = false, reaction_wanted_ = false, in_reaction_ = false;
  int reaction_seat_ = -1;
  int turns_ = 0;  // turns cut to so far: the speaker's angle alternates with them
  std::vector<Cut> cuts_;
};

}  // namespace mesen::broadcast
