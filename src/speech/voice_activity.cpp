// Interval bookkeeping for voice-activity timelines.
#include "mesen/speech/voice_activity.hpp"

#include <algorithm>

namespace mesen::speech {

void normalise(std::vector<Interval>& intervals) {
  std::erase_if(intervals, [](const Interval& i) { return !(i.end_s > i.start_s); });
  std::sort(intervals.begin(), intervals.end(),
            [](const Interval& a, const Interval& b) { return a.start_s < b.start_s; });
  std::vector<Interval> merged;
  merged.reserve(intervals.size());
  for (const Interval& i : intervals) {
    if (!merged.empty() && i.start_s <= merged.back().end_s)
      merged.back().end_s = std::max(merged.back().end_s, i.end_s);
    else
      merged.push_back(i);
  }
  intervals = std::move(merged);
}

ActivityCursor::ActivityCursor(const VoiceActivity& activity)
    : activity_(&activity), next_(activity.per_seat.size(), 0) {}

bool ActivityCursor::speaking(int seat, double t_s) {
  if (seat < 0 || seat >= static_cast<int>(next_.size())) return false;
  const auto& intervals = activity_->per_seat[seat];
  std::size_t& i = next_[seat];
  while (i < intervals.size() && intervals[i].end_s <= t_s) ++i;
  return i < intervals.size() && intervals[i].start_s <= t_s;
}

}  // namespace mesen::speech
