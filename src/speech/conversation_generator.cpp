// Turn-taking timeline generator (see the header). It reuses the gaze layer's seeded Rng so
// one seed means one conversation everywhere.
#include "mesen/speech/conversation_generator.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "mesen/random/rng.hpp"

namespace mesen::speech {

VoiceActivity generate_conversation(const ConversationShape& shape) {
  const int seats = std::max(shape.seats, 1);
  random::Rng rng(random::derive_seed(shape.seed, 0xc0ffee));
  VoiceActivity activity;
  activity.length_s = std::max(shape.length_s, 0.0);
  activity.per_seat.resize(seats);
  for (int k = 0; k < seats; ++k) activity.seat_names.push_back(fmt::format("seat{}", k));

  int speaker = 0;
  double t = rng.uniform(shape.pause_min_s, shape.pause_max_s);
  std::vector<double> last_turn_end_s(static_cast<std::size_t>(seats), -10.0);
  while (t < activity.length_s) {
    const bool long_turn = rng.chance(shape.long_turn_share);
    const double turn_s = long_turn ? rng.uniform(5.0, 20.0) : rng.uniform(1.0, 5.0);
    const double end = std::min(t + turn_s, activity.length_s);
    activity.per_seat[speaker].push_back({t, end});

    // Backchannels from the listeners, kept inside the turn and clear of its edges.
    if (seats > 1) {
      const double expected = shape.backchannels_per_min * turn_s / 60.0;
      const int count = static_cast<int>(expected) + (rng.chance(expected - static_cast<int>(expected)) ? 1 : 0);
      for (int b = 0; b < count; ++b) {
        int who = static_cast<int>(rng.uniform01() * (seats - 1));
        if (who >= speaker) ++who;
        const double length = rng.uniform(shape.backchannel_min_s, shape.backchannel_max_s);
        const double latest = end - length - 0.5;
        if (latest <= t + 1.0) continue;
        const double at = rng.uniform(t + 1.0, latest);
        activity.per_seat[who].push_back({at, at + length});
      }
    }

    last_turn_end_s[static_cast<std::size_t>(speaker)] = end;
    int next = speaker;
    if (seats == 2) {
      next = static_cast<int>(rng.uniform01() * (seats - 1));
      if (next >= speaker) ++next;
    } else if (seats > 2) {
      // With three or more, the floor goes to a seat with a chance that grows with the time since
      // it last had it, so a short show hears everyone (a panel's host brings in the quiet one).
      std::vector<double> weight(static_cast<std::size_t>(seats), 0.0);
      double total = 0.0;
      for (int k = 0; k < seats; ++k) {
        if (k == speaker) continue;
        weight[static_cast<std::size_t>(k)] = end - last_turn_end_s[static_cast<std::size_t>(k)] + 2.0;
        total += weight[static_cast<std::size_t>(k)];
      }
      double pick = rng.uniform01() * total;
      for (int k = 0; k < seats; ++k) {
        if (k == speaker) continue;
        next = k;
        pick -= weight[static_cast<std::size_t>(k)];
        if (pick < 0.0) break;
      }
    }
    const bool overlap = seats > 1 && rng.chance(shape.overlap_share);
    t = overlap ? end - std::min(rng.uniform(shape.overlap_min_s, shape.overlap_max_s), 0.5 * turn_s)
                : end + rng.uniform(shape.pause_min_s, shape.pause_max_s);
    speaker = next;
  }
  for (auto& intervals : activity.per_seat) normalise(intervals);
  return activity;
}

}  // namespace mesen::speech
