// Who speaks when: per-seat speech intervals, as read from RTTM, made by the conversation
// generator or (later) detected by the VAD.
#pragma once

#include <string>
#include <vector>

namespace mesen::speech {

struct Interval {
  double start_s = 0.0;
  double end_s = 0.0;
  double length_s() const { return end_s - start_s; }
};

struct VoiceActivity {
  std::vector<std::string> seat_names;          // seat k's name (RTTM speaker name)
  std::vector<std::vector<Interval>> per_seat;  // sorted, disjoint intervals per seat
  double length_s = 0.0;                        // the timeline's length (≥ the last end)

  int seats() const { return static_cast<int>(per_seat.size()); }
};

// Sorts and merges overlapping or touching intervals in place.
void normalise(std::vector<Interval>& intervals);

// Steps through a timeline in increasing time, answering "does seat k speak at t?" in O(1)
// amortised per call.
class ActivityCursor {
 public:
  explicit ActivityCursor(const VoiceActivity& activity);
  bool speaking(int seat, double t_s);

 private:
  const VoiceActivity* activity_;
  std::vector<std::size_t> next_;
};

}  // namespace mesen::speech
