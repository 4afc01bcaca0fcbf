#include "mesen/broadcast/director.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mesen::broadcast {

void check_rules(const DirectorRules& r) {
  const auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("director: ") + what);
  };
  need(r.min_shot_s > 0.0, "min_shot_s must be above 0");
  need(r.backchannel_s >= 0.0, "backchannel_s must not be negative");
  need(r.turn_before_cut_s >= r.backchannel_s, "turn_before_cut_s must be at least backchannel_s (a backchannel would cut)");
  need(r.overlap_to_group_s >= 0.0 && r.quiet_to_group_s >= 0.0, "overlap_to_group_s and quiet_to_group_s must not be negative");
  need(r.max_shot_s > r.min_shot_s, "max_shot_s must be longer than min_shot_s");
  need(r.reaction_after_s >= r.min_shot_s && r.reaction_after_s <= r.max_shot_s,
       "reaction_after_s must lie between min_shot_s and max_shot_s");
  need(r.reaction_chance >= 0.0 && r.reaction_chance <= 1.0, "reaction_chance must lie in 0 … 1");
  need(r.wide_every_s > 0.0, "wide_every_s must be above 0");
  need(r.dissolve_s >= 0.0 && r.dissolve_s <= r.min_shot_s, "dissolve_s must lie between 0 and min_shot_s");
}

Director::Director(int seats, DirectorRules rules, Shot first)
    : seats_(seats), rules_(rules), rng_(random::derive_seed(rules.seed, 0xD12EC7)), program_(first) {
  if (seats < 2) throw std::invalid_argument("director: a show has at least 2 seats");
  check_rules(rules_);
  runs_.resize(size_t(seats));
}

int Director::solo_speaker(double t_s) const {
  // The floor is the longest-running turn among those old enough to cut to; a second voice that
  // has not yet overlapped for overlap_to_group_s leaves it there.
  int floor = -1;
  for (int k = 0; k < seats_; ++k) {
    const Run& run = runs_[size_t(k)];
    if (!run.on || t_s - run.since_s < rules_.turn_before_cut_s) continue;
    if (floor < 0 || run.since_s < runs_[size_t(floor)].since_s) floor = k;
  }
  return floor;
}

double Director::overlap_s(double t_s) const {
  // Since the second of the voices now on began.
  double first = 1e300, second = 1e300;
  for (const Run& run : runs_) {
    if (!run.on) continue;
    if (run.since_s < first) {
      second = first;
      first = run.since_s;
    } else if (run.since_s < second) {
      second = run.since_s;
    }
  }
  return second > 1e299 ? 0.0 : t_s - second;
}

double Director::quiet_s(double t_s) const {
  for (const Run& run : runs_)
    if (run.on) return 0.0;
  return t_s - last_voice_s_;
}

Shot Director::group_shot() const { return seats_ == 2 ? Shot{ShotKind::twoshot} : Shot{ShotKind::wide}; }

Shot Director::next_group(const Shot& shot) const {
  switch (shot.kind) {
    case ShotKind::twoshot: return Shot{ShotKind::wide};
    case ShotKind::wide: return Shot{ShotKind::audience};
    default: return Shot{ShotKind::twoshot};
  }
}

Shot Director::speaker_shot(int seat) const {
  return Shot{turns_ % 2 == 0 ? ShotKind::closeup : ShotKind::over_shoulder, seat};
}

std::optional<Director::Decision> Director::decide(double t_s) const {
  const double age_s = t_s - shot_since_s_;
  const bool longest = age_s >= rules_.max_shot_s;
  const Shot other_angle = program_.is_group() ? next_group(program_)
                                                : Shot{program_.kind == ShotKind::closeup ? ShotKind::over_shoulder : ShotKind::closeup,
                                                       program_.seat};
  if (overlap_s(t_s) >= rules_.overlap_to_group_s) {
    if (!program_.is_group()) return Decision{group_shot(), "both speak"};
    if (longest) return Decision{next_group(program_), "longest shot"};
    return std::nullopt;
  }
  if (const int s = solo_speaker(t_s); s >= 0) {
    if (in_reaction_) return Decision{speaker_shot(s), "back to the speaker"};
    if (program_.of_seat(s)) {
      if (reaction_wanted_) return Decision{Shot{ShotKind::closeup, reaction_seat_}, "reaction"};
      if (longest) return Decision{other_angle, "longest shot"};
      return std::nullopt;
    }
    if (t_s - last_group_s_ >= rules_.wide_every_s) return Decision{Shot{ShotKind::wide}, "a long exchange"};
    return Decision{speaker_shot(s), "a new turn"};
  }
  if (quiet_s(t_s) >= rules_.quiet_to_group_s) {
    if (!program_.is_group()) return Decision{group_shot(), "nobody speaks"};
    if (longest) return Decision{next_group(program_), "longest shot"};
    return std::nullopt;
  }
  if (longest) return Decision{other_angle, "longest shot"};
  return std::nullopt;
}

std::optional<Cut> Director::next(double t_s) const {
  const std::optional<Decision> d = decide(t_s);
  if (!d || d->shot == program_) return std::nullopt;
  return Cut{t_s, d->shot, d->reason};
}

void Director::cut(double t_s, const Shot& shot, const char* reason, double dissolve_s) {
  if (program_.is_group()) last_group_s_ = t_s;
  // The first shot is there from the start: nothing to dissolve from.
  if (shot != program_ || cuts_.empty()) cuts_.push_back(Cut{t_s, shot, reason, cuts_.empty() ? 0.0 : dissolve_s});
  const bool to_reaction = std::string_view(reason) == "reaction";
  if (!shot.is_group() && !to_reaction && !program_.of_seat(shot.seat)) ++turns_;
  program_ = shot;
  shot_since_s_ = t_s;
  in_reaction_ = to_reaction;
  reaction_drawn_ = reaction_wanted_ = false;
}

void Director::take(double t_s, Shot shot, double dissolve_s) {
  automatic_ = false;
  cut(t_s, shot, "operator", dissolve_s);
}

const Shot& Director::update(double t_s, std::span<const bool> speaking) {
  for (int k = 0; k < seats_ && size_t(k) < speaking.size(); ++k) {
    Run& run = runs_[size_t(k)];
    if (run.on && !speaking[size_t(k)]) last_voice_s_ = t_s;
    if (run.on != speaking[size_t(k)]) run = Run{speaking[size_t(k)], t_s};
  }
  if (!started_) {
    started_ = true;
    last_group_s_ = last_voice_s_ = t_s;
    cut(t_s, program_, "start", 0.0);
    return program_;
  }
  if (program_.is_group()) last_group_s_ = t_s;
  if (!automatic_) return program_;
  // A speaker's shot that has run reaction_after_s draws once whether a listener's reaction follows.
  const int floor = solo_speaker(t_s);
  if (!reaction_drawn_ && !in_reaction_ && floor >= 0 && program_.of_seat(floor) &&
      shot_age_s(t_s) >= rules_.reaction_after_s) {
    reaction_drawn_ = true;
    reaction_wanted_ = rng_.chance(rules_.reaction_chance);
    const int listener = int(rng_.next_u64() % uint64_t(seats_ - 1));
    reaction_seat_ = listener >= floor ? listener + 1 : listener;
  }
  if (shot_age_s(t_s) < rules_.min_shot_s) return program_;
  if (const std::optional<Decision> d = decide(t_s); d && d->shot != program_) cut(t_s, d->shot, d->reason, rules_.dissolve_s);
  return program_;
}

}  // namespace mesen::broadcast
