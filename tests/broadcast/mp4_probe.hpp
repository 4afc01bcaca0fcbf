// An MP4 file read back through FFmpeg's libraries for the tests: every video frame's time and a
// small picture of it, and the audio decoded to mono.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mesen::broadcast::testing {

struct ProbedFrame {
  double time_s = 0.0;
  std::vector<uint8_t> thumb_rgb;  // kThumbWidth × kThumbHeight × 3
};

struct Probed {
  std::string video_codec, audio_codec;
  int width_px = 0, height_px = 0;
  double fps = 0.0;
  std::vector<ProbedFrame> frames;
  int audio_rate_hz = 0;
  std::vector<float> audio;  // mono (the first channel)
  double audio_start_s = 0.0;  // the first decoded sample's time, on the video frames' clock
  double video_duration_s() const { return fps > 0.0 ? double(frames.size()) / fps : 0.0; }
  // From the first frame's time to the end of the last: the length with any dropped frames.
  double video_span_s() const { return frames.empty() || fps <= 0.0 ? 0.0 : frames.back().time_s - frames.front().time_s + 1.0 / fps; }
  double audio_time_s(size_t sample) const { return audio_start_s + double(sample) / audio_rate_hz; }
  double audio_duration_s() const { return audio_rate_hz > 0 ? double(audio.size()) / audio_rate_hz : 0.0; }
};

inline constexpr int kThumbWidth = 32, kThumbHeight = 18;

// Throws std::runtime_error naming the file when it cannot be opened or decoded.
Probed probe_mp4(const std::string& path);

// Mean absolute difference of two thumbnails, 0 … 255.
double thumb_difference(const ProbedFrame& a, const ProbedFrame& b);

}  // namespace mesen::broadcast::testing
