// The detection pipeline, live (push) and over a file (detect).
#include "mesen/speech/speaker_detector.hpp"

#include <stdexcept>
#include <string>

#include <algorithm>

#include <fmt/format.h>

namespace mesen::speech {

SpeakerDetector::SpeakerDetector(int seats, int sample_rate_hz, DetectorConfig config)
    : seats_(seats),
      hop_(sample_rate_hz / 100),
      config_(config),
      gate_(seats, config.gate),
      power_now_(seats),
      floor_now_(seats),
      own_now_(seats),
      heard_now_(seats, true),
      high_power_now_(seats),
      high_previous_power_(seats),
      high_floor_now_(seats),
      high_own_now_(seats),
      others_(seats, OthersSpeech::Silent),
      onset_frame_(seats, 0),
      frames_(seats) {
  for (int k = 0; k < seats; ++k) {
    power_.emplace_back(sample_rate_hz);
    floor_.emplace_back(config.noise_window_s);
    high_floor_.emplace_back(config.noise_window_s);
    vad_.emplace_back(config.vad);
    lips_.emplace_back(sample_rate_hz);
  }
}

std::span<const VoiceFrame> SpeakerDetector::push(std::span<const std::span<const float>> hops) {
  // Every stage after this takes a hop as one 10 ms frame (lip sync's history among them).
  for (size_t k = 0; k < hops.size() && k < size_t(seats_); ++k)
    if (hops[k].size() != size_t(hop_samples()))
      throw std::invalid_argument("SpeakerDetector::push: seat " + std::to_string(k) + "'s hop has " +
                                  std::to_string(hops[k].size()) + " samples, not the " + std::to_string(hop_samples()) +
                                  " of one 10 ms frame");
  for (int k = 0; k < seats_; ++k) {
    const bool heard = k < static_cast<int>(hops.size());
    power_now_[k] = heard ? power_[k].push(hops[k]) : 0.0;
    high_power_now_[k] = heard ? power_[k].high_band() : 0.0;
  }
  return decide([&](int k, const VoiceFrame& f) {
    return k < static_cast<int>(hops.size()) ? lips_[k].push(hops[k], f.speaking, f.own_snr_db) : f.visemes;
  });
}

std::span<const VoiceFrame> SpeakerDetector::push_frames(std::span<const MicFrame> frames) {
  if (frames.size() != size_t(seats_))
    throw std::invalid_argument("SpeakerDetector::push_frames: " + std::to_string(frames.size()) + " mic frames for " +
                                std::to_string(seats_) + " seats");
  for (int k = 0; k < seats_; ++k) {
    heard_now_[k] = frames[size_t(k)].heard;
    power_now_[k] = frames[size_t(k)].power;
    high_power_now_[k] = frames[size_t(k)].high_power;
  }
  const std::span<const VoiceFrame> out =
      decide([&](int k, const VoiceFrame& f) { return lips_[k].push_vowel(frames[size_t(k)].vowel, f.speaking, f.own_snr_db); });
  std::fill(heard_now_.begin(), heard_now_.end(), true);
  return out;
}

template <typename Lips>
std::span<const VoiceFrame> SpeakerDetector::decide(Lips lips) {
  const double min_floor = db_to_power(config_.min_floor_dbfs);
  for (int k = 0; k < seats_; ++k) {
    if (!heard_now_[k]) {  // held floors, and the seat at them: quiet, and the floors unmoved
      floor_now_[k] = std::max(floor_now_[k], min_floor);
      high_floor_now_[k] = std::max(high_floor_now_[k], min_floor);
      power_now_[k] = floor_now_[k];
      high_power_now_[k] = high_floor_now_[k];
      continue;
    }
    floor_now_[k] = std::max(floor_[k].push(power_now_[k]), min_floor);
    high_floor_now_[k] = std::max(high_floor_[k].push(high_power_now_[k]), min_floor);
  }
  if (config_.gate_enabled) {
    // The high band first: the gate learns from this frame's full band as it pushes it.
    gate_.remove_leakage(high_power_now_, high_previous_power_, high_floor_now_, high_own_now_);
    gate_.push(power_now_, floor_now_, own_now_);
  } else {
    for (int k = 0; k < seats_; ++k) {
      own_now_[k] = std::max(0.0, power_now_[k] - floor_now_[k]);
      high_own_now_[k] = std::max(0.0, high_power_now_[k] - high_floor_now_[k]);
    }
  }
  for (int k = 0; k < seats_; ++k) {
    // From the previous frame's decisions: did someone begin speaking after k went quiet?
    const long quiet_since = frame_ - 1 - vad_[k].quiet_frames();
    OthersSpeech others = OthersSpeech::Silent;
    for (int j = 0; j < seats_; ++j) {
      if (j == k || !frames_[j].speaking) continue;
      if (onset_frame_[j] > quiet_since) others = OthersSpeech::TookFloor;
      else if (others == OthersSpeech::Silent) others = OthersSpeech::Speaking;
    }
    others_[k] = others;
  }
  for (int k = 0; k < seats_; ++k) {
    VoiceFrame& f = frames_[k];
    f.t_s = static_cast<double>(frame_) * kFrameS;
    f.level_dbfs = power_to_db(power_now_[k]);
    f.noise_floor_dbfs = power_to_db(floor_now_[k]);
    f.own_snr_db = power_to_db(own_now_[k] / floor_now_[k]);
    f.high_snr_db = power_to_db(high_own_now_[k] / high_floor_now_[k]);
    const double vad_snr_db =
        config_.high_band ? std::max(f.own_snr_db, f.high_snr_db - config_.high_band_margin_db) : f.own_snr_db;
    const bool was_speaking = f.speaking;
    f.speaking = vad_[k].push(vad_snr_db, others_[k]);
    if (f.speaking && vad_snr_db >= config_.vad.off_snr_db) f.voiced_until_s = f.t_s + kFrameS;
    if (f.speaking && !was_speaking) onset_frame_[k] = frame_;
    if (config_.lip_sync) f.visemes = lips(k, f);
  }
  high_previous_power_ = high_power_now_;  // same size: no allocation
  ++frame_;
  return frames_;
}

VoiceActivity activity_from_flags(const std::vector<std::vector<bool>>& flags, double frame_s) {
  VoiceActivity activity;
  for (std::size_t k = 0; k < flags.size(); ++k) {
    activity.seat_names.push_back(fmt::format("seat{}", k));
    std::vector<Interval> intervals;
    long start = -1;
    const long n = static_cast<long>(flags[k].size());
    for (long i = 0; i <= n; ++i) {
      const bool on = i < n && flags[k][i];
      if (on && start < 0) start = i;
      if (!on && start >= 0) {
        intervals.push_back({static_cast<double>(start) * frame_s, static_cast<double>(i) * frame_s});
        start = -1;
      }
    }
    activity.per_seat.push_back(std::move(intervals));
    activity.length_s = std::max(activity.length_s, static_cast<double>(n) * frame_s);
  }
  return activity;
}

Detection detect(const AudioClip& clip, const DetectorConfig& config) {
  SpeakerDetector detector(clip.channels, clip.sample_rate_hz, config);
  const int hop = detector.hop_samples();
  const std::size_t frames = clip.frames() / hop;
  Detection out;
  out.frames.assign(clip.channels, {});
  out.activity.length_s = static_cast<double>(frames) * kFrameS;
  out.activity.per_seat.assign(clip.channels, {});
  for (int k = 0; k < clip.channels; ++k) out.activity.seat_names.push_back(fmt::format("seat{}", k));
  std::vector<std::vector<float>> hop_samples(clip.channels, std::vector<float>(hop));
  std::vector<std::span<const float>> hops(clip.channels);
  std::vector<double> onset_s(clip.channels, -1.0);
  for (std::size_t f = 0; f < frames; ++f) {
    for (int k = 0; k < clip.channels; ++k) {
      for (int i = 0; i < hop; ++i) hop_samples[k][i] = clip.at(f * hop + i, k);
      hops[k] = hop_samples[k];
    }
    const auto result = detector.push(hops);
    for (int k = 0; k < clip.channels; ++k) {
      const VoiceFrame& v = result[k];
      out.frames[k].push_back(v);
      // An utterance runs from its onset to where its voice ended, plus a short tail.
      if (v.speaking && onset_s[k] < 0.0) onset_s[k] = v.t_s;
      const bool last_frame = f + 1 == frames;
      if (onset_s[k] >= 0.0 && (!v.speaking || last_frame)) {
        const double end_s = last_frame && v.speaking ? v.t_s + kFrameS
                                                      : std::min(v.voiced_until_s + config.end_pad_s, v.t_s);
        out.activity.per_seat[k].push_back({onset_s[k], std::max(end_s, onset_s[k] + kFrameS)});
        onset_s[k] = -1.0;
      }
    }
  }
  return out;
}

}  // namespace mesen::speech
