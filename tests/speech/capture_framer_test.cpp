// CaptureFramer: 10 ms frames whatever the chunks, samples untouched at equal rates, and a
// resampled signal that matches the same signal computed at the output rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "mesen/speech/capture_framer.hpp"

using mesen::speech::CaptureFramer;

namespace {

// Pushes `in` in chunks of the sizes in `chunks` (cycled) and returns every whole frame.
std::vector<float> frames_of(CaptureFramer& framer, const std::vector<float>& in, const std::vector<std::size_t>& chunks) {
  std::vector<float> out, frame(static_cast<std::size_t>(framer.frame_samples()));
  std::size_t at = 0;
  for (std::size_t c = 0; at < in.size(); ++c) {
    const std::size_t n = std::min(chunks[c % chunks.size()], in.size() - at);
    framer.push(std::span<const float>(in.data() + at, n));
    at += n;
    while (framer.pop(frame)) out.insert(out.end(), frame.begin(), frame.end());
  }
  return out;
}

}  // namespace

TEST(CaptureFramer, EqualRatesPassSamplesThroughInWholeFrames) {
  CaptureFramer framer(48000, 48000);
  EXPECT_FALSE(framer.resamples());
  ASSERT_EQ(framer.frame_samples(), 480);
  std::vector<float> in(4800 + 123);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<float>(i) / 8192.0f;
  const std::vector<float> out = frames_of(framer, in, {7, 1000, 13, 480, 1});
  ASSERT_EQ(out.size(), 4800u);  // ten frames; the 123 left wait for more
  for (std::size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out[i], in[i]) << i;
}

TEST(CaptureFramer, PopWantsAWholeFrameOfTheRightSize) {
  CaptureFramer framer(16000, 16000);
  std::vector<float> frame(160), wrong(100);
  framer.push(std::vector<float>(159, 0.5f));
  EXPECT_FALSE(framer.pop(frame));
  framer.push(std::vector<float>(1, 0.5f));
  EXPECT_FALSE(framer.pop(wrong));
  EXPECT_TRUE(framer.pop(frame));
  EXPECT_FALSE(framer.pop(frame));
}

TEST(CaptureFramer, ResampledSineMatchesTheSineAtTheOutputRate) {
  // 16 kHz in, 48 kHz out: 440 Hz at amplitude 0.5, fed in uneven chunks. The truth is the same
  // sine evaluated at 48 kHz. libsamplerate's sinc converters keep the input's time origin (no
  // delay to undo); the first and last few milliseconds are the filter filling and are left out.
  const double f_hz = 440.0;
  std::vector<float> in(16000);
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i] = static_cast<float>(0.5 * std::sin(2 * std::numbers::pi * f_hz * static_cast<double>(i) / 16000.0));
  CaptureFramer framer(16000, 48000);
  EXPECT_TRUE(framer.resamples());
  const std::vector<float> out = frames_of(framer, in, {160, 37, 1601, 5});
  ASSERT_GE(out.size(), 47000u);  // about three times the input, less the converter's look-ahead
  ASSERT_EQ(out.size() % 480, 0u);
  double worst = 0;
  for (std::size_t n = 480; n + 480 < out.size(); ++n) {
    const double truth = 0.5 * std::sin(2 * std::numbers::pi * f_hz * static_cast<double>(n) / 48000.0);
    worst = std::max(worst, std::abs(out[n] - truth));
  }
  EXPECT_LT(worst, 1e-3);  // −54 dB below the signal; the converter promises far better in band
}

TEST(CaptureFramer, BadRatesAreRefused) {
  EXPECT_THROW(CaptureFramer(0, 48000), std::invalid_argument);
  EXPECT_THROW(CaptureFramer(48000, 44110), std::invalid_argument);  // 441.1 samples a frame
  EXPECT_NO_THROW(CaptureFramer(44100, 48000));
}
