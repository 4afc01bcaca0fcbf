// The bundled sample (assets/conversation, made by `mesen make-conversation`, see its README):
// two minutes of two mics at 48 kHz whose labels say where each mic's own talker is.
#include <gtest/gtest.h>

#include <cmath>

#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/rttm.hpp"

namespace mesen::speech {
namespace {

const std::string kDir = MESEN_ASSETS_DIR "/conversation/";

TEST(BundledSample, IsTwoMinutesOfTwoMicsAt48kHz) {
  const AudioClip clip = read_audio_file(kDir + "two_mics.flac");
  EXPECT_EQ(clip.channels, 2);
  EXPECT_EQ(clip.sample_rate_hz, 48000);
  EXPECT_NEAR(clip.length_s(), 120.0, 1e-6);
}

// Where only seat k is labelled, mic k is far above the noise of the unlabelled stretches
// (made at 20 dB SNR; 15 dB allows for the pauses inside labelled speech) and above the other
// mic, which hears seat k only as crosstalk.
TEST(BundledSample, LabelsSayWhereEachMicsTalkerIs) {
  const AudioClip clip = read_audio_file(kDir + "two_mics.flac");
  const VoiceActivity labels = read_rttm(kDir + "two_mics.rttm");
  ASSERT_EQ(labels.seats(), 2);
  EXPECT_EQ(labels.seat_names, (std::vector<std::string>{"seat0", "seat1"}));
  ActivityCursor cursor(labels);
  const std::size_t frame = 480;
  double alone[2][2] = {}, quiet[2] = {};
  double n_alone[2] = {}, n_quiet = 0;  // frames
  for (std::size_t f = 0; (f + 1) * frame <= clip.frames(); ++f) {
    const double t = (static_cast<double>(f) + 0.5) * 0.01;
    const bool s0 = cursor.speaking(0, t), s1 = cursor.speaking(1, t);
    double power[2] = {};
    for (std::size_t i = f * frame; i < (f + 1) * frame; ++i)
      for (int c = 0; c < 2; ++c) power[c] += static_cast<double>(clip.at(i, c)) * clip.at(i, c) / static_cast<double>(frame);
    if (s0 != s1) {
      const int k = s0 ? 0 : 1;
      for (int c = 0; c < 2; ++c) alone[k][c] += power[c];
      ++n_alone[k];
    } else if (!s0) {
      for (int c = 0; c < 2; ++c) quiet[c] += power[c];
      ++n_quiet;
    }
  }
  ASSERT_GT(n_quiet, 100);
  for (int k = 0; k < 2; ++k) {
    ASSERT_GT(n_alone[k], 500) << "seat " << k;
    const double own = 10.0 * std::log10(alone[k][k] / n_alone[k]);
    const double noise = 10.0 * std::log10(quiet[k] / n_quiet);
    const double other_mic = 10.0 * std::log10(alone[k][1 - k] / n_alone[k]);
    EXPECT_GT(own - noise, 15.0) << "mic " << k;
    // −12 dB crosstalk with mics that differ by at most 6 dB: at least 6 dB down in the other mic.
    EXPECT_GT(own - other_mic, 6.0 - 0.5) << "seat " << k;
  }
}

}  // namespace
}  // namespace mesen::speech
