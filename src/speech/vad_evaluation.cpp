// Frame-level and event-level scoring of voice activity (see vad_evaluation.hpp).
#include "mesen/speech/vad_evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace mesen::speech {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Latency from each reference edge to the first detected edge in [−100 ms, +500 ms].
std::vector<double> latencies_ms(const std::vector<double>& reference, const std::vector<double>& detected) {
  std::vector<double> out;
  std::size_t j = 0;
  for (double r : reference) {
    while (j < detected.size() && detected[j] < r - 0.100) ++j;
    if (j < detected.size() && detected[j] <= r + 0.500) out.push_back(1000.0 * (detected[j] - r));
  }
  return out;
}

}  // namespace

std::vector<std::vector<bool>> frames_of(const VoiceActivity& activity, int seats, long frames, double frame_s) {
  std::vector<std::vector<bool>> out(seats, std::vector<bool>(frames, false));
  for (int k = 0; k < seats && k < activity.seats(); ++k)
    for (const Interval& i : activity.per_seat[k]) {
      const long first = std::max(0L, static_cast<long>(std::ceil(i.start_s / frame_s - 0.5)));
      const long last = std::min(frames, static_cast<long>(std::ceil(i.end_s / frame_s - 0.5)));
      for (long f = first; f < last; ++f) out[k][f] = true;
    }
  return out;
}

std::vector<SeatScore> score(const VoiceActivity& labels, const VoiceActivity& detected, double length_s,
                             double frame_s) {
  const int seats = labels.seats();
  const long frames = static_cast<long>(std::floor(length_s / frame_s));
  const auto truth = frames_of(labels, seats, frames, frame_s);
  const auto guess = frames_of(detected, seats, frames, frame_s);
  std::vector<SeatScore> scores(seats);
  for (int k = 0; k < seats; ++k) {
    long tp = 0, fp = 0, fn = 0, negatives = 0, crosstalk_frames = 0, crosstalk_fp = 0, flips = 0;
    for (long f = 0; f < frames; ++f) {
      const bool t = truth[k][f], g = guess[k][f];
      tp += t && g;
      fp += !t && g;
      fn += t && !g;
      negatives += !t;
      bool other_speaks = false;
      for (int j = 0; j < seats; ++j) other_speaks = other_speaks || (j != k && truth[j][f]);
      if (!t && other_speaks) {
        ++crosstalk_frames;
        crosstalk_fp += g;
      }
      if (f > 0 && guess[k][f] != guess[k][f - 1]) ++flips;
    }
    SeatScore& s = scores[k];
    const auto ratio = [](long a, long b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
    s.precision = ratio(tp, tp + fp);
    s.recall = ratio(tp, tp + fn);
    s.f1 = s.precision + s.recall > 0.0 ? 2.0 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
    s.miss = ratio(fn, tp + fn);
    s.false_alarm = ratio(fp, negatives);
    s.crosstalk_false_alarm = ratio(crosstalk_fp, crosstalk_frames);
    s.flips_per_min = length_s > 0.0 ? static_cast<double>(flips) / (length_s / 60.0) : 0.0;

    std::vector<double> label_on, label_off, detect_on, detect_off;
    for (const Interval& i : labels.per_seat[k]) {
      label_on.push_back(i.start_s);
      label_off.push_back(i.end_s);
    }
    if (k < detected.seats())
      for (const Interval& i : detected.per_seat[k]) {
        detect_on.push_back(i.start_s);
        detect_off.push_back(i.end_s);
      }
    const auto on = latencies_ms(label_on, detect_on);
    const auto off = latencies_ms(label_off, detect_off);
    s.onsets_labelled = static_cast<int>(label_on.size());
    s.onsets_matched = static_cast<int>(on.size());
    s.onset_median_ms = percentile(on, 0.5);
    s.onset_p95_ms = percentile(on, 0.95);
    s.offset_median_ms = percentile(off, 0.5);
    s.offset_p95_ms = percentile(off, 0.95);
  }
  return scores;
}

}  // namespace mesen::speech
