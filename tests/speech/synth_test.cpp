// libespeak-ng behind synthesize(): real speech of a plausible length, two voices that differ
// in pitch as their voice files say, the same samples every time, and errors that name the cause.
#include "mesen/speech/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mesen::speech {
namespace {

const std::string kSentence = "The library near the station opens early on Monday mornings.";  // 10 words

double rms_dbfs(const std::vector<float>& x) {
  double sum = 0.0;
  for (const float v : x) sum += static_cast<double>(v) * v;
  return 10.0 * std::log10(sum / static_cast<double>(x.size()) + 1e-30);
}

// Median F0 over voiced 40 ms frames: the lag of the normalised autocorrelation's peak within
// 60–400 Hz, where that peak is above 0.6 (a periodic frame).
double median_f0_hz(const AudioClip& clip) {
  const int rate = clip.sample_rate_hz;
  const auto frame = static_cast<std::size_t>(0.04 * rate);
  const auto min_lag = static_cast<std::size_t>(rate / 400), max_lag = static_cast<std::size_t>(rate / 60);
  std::vector<double> f0;
  for (std::size_t at = 0; at + frame + max_lag < clip.samples.size(); at += frame / 2) {
    const float* x = clip.samples.data() + at;
    double energy = 0.0;
    for (std::size_t i = 0; i < frame; ++i) energy += static_cast<double>(x[i]) * x[i];
    if (energy / static_cast<double>(frame) < 1e-4) continue;  // below −40 dBFS: not voiced
    double best = 0.0;
    std::size_t best_lag = 0;
    for (std::size_t lag = min_lag; lag <= max_lag; ++lag) {
      double r = 0.0, e2 = 0.0;
      for (std::size_t i = 0; i < frame; ++i) {
        r += static_cast<double>(x[i]) * x[i + lag];
        e2 += static_cast<double>(x[i + lag]) * x[i + lag];
      }
      const double normalised = r / std::sqrt(energy * e2 + 1e-30);
      if (normalised > best) {
        best = normalised;
        best_lag = lag;
      }
    }
    if (best > 0.6) f0.push_back(static_cast<double>(rate) / static_cast<double>(best_lag));
  }
  if (f0.empty()) return 0.0;
  std::nth_element(f0.begin(), f0.begin() + static_cast<std::ptrdiff_t>(f0.size() / 2), f0.end());
  return f0[f0.size() / 2];
}

TEST(Synth, SpeaksASentenceOfPlausibleLength) {
  const Utterance u = synthesize({"en-us", 50, 175}, kSentence);
  EXPECT_EQ(u.audio.sample_rate_hz, 22050);
  EXPECT_EQ(u.audio.channels, 1);
  // 10 words at 175 words/min is 3.4 s; espeak-ng says them somewhat faster or slower.
  EXPECT_GT(u.audio.length_s(), 1.7);
  EXPECT_LT(u.audio.length_s(), 6.0);
  EXPECT_GT(rms_dbfs(u.audio.samples), -40.0);
  EXPECT_LE(*std::max_element(u.audio.samples.begin(), u.audio.samples.end()), 1.0f);
  ASSERT_EQ(u.word_starts_s.size(), 10u);
  EXPECT_TRUE(std::is_sorted(u.word_starts_s.begin(), u.word_starts_s.end()));
  EXPECT_LT(u.word_starts_s.back(), u.audio.length_s());
}

TEST(Synth, FasterRateIsShorter) {
  const double slow = synthesize({"en-us", 50, 130}, kSentence).audio.length_s();
  const double fast = synthesize({"en-us", 50, 260}, kSentence).audio.length_s();
  EXPECT_LT(fast, 0.75 * slow);
}

// espeak-ng's voice files: the English male voice has a base pitch of 82–118 Hz, variant f3
// ("female3") 140–240 Hz.
TEST(Synth, TwoSeatVoicesDifferInPitch) {
  const double male = median_f0_hz(synthesize({"en-us", 40, 165}, kSentence).audio);
  const double female = median_f0_hz(synthesize({"en-us+f3", 62, 185}, kSentence).audio);
  EXPECT_GT(male, 60.0);
  EXPECT_LT(male, 150.0);
  EXPECT_GT(female, 150.0);
  EXPECT_LT(female, 320.0);
  EXPECT_GT(female / male, 1.4);
}

// libespeak-ng alone carries state from one utterance to the next; synthesize() must not.
TEST(Synth, SameTextSameSamples) {
  const VoiceSpec voice{"en-us+f3", 62, 185};
  const Utterance a = synthesize(voice, kSentence);
  synthesize({"en-us", 30, 200}, "Something else in between, to disturb any state.");
  const Utterance b = synthesize(voice, kSentence);
  EXPECT_EQ(a.audio.samples, b.audio.samples);
  EXPECT_EQ(a.word_starts_s, b.word_starts_s);
}

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SynthError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Synth, UnknownVoiceNamesTheVoiceAndTheRemedy) {
  const std::string message = error_of([] { synthesize({"xx-nope", 50, 175}, "Hello."); });
  EXPECT_NE(message.find("voice 'xx-nope'"), std::string::npos) << message;
  EXPECT_NE(message.find("--voices"), std::string::npos) << message;
}

TEST(Synth, MissingDataNamesTheFolder) {
  const std::string message = error_of([] { synthesize({}, "Hello.", "/nonexistent/espeak"); });
  EXPECT_NE(message.find("'/nonexistent/espeak'"), std::string::npos) << message;
}

TEST(Synth, BadSettingsAndEmptyTextAreRefused) {
  EXPECT_NE(error_of([] { synthesize({"en-us", 120, 175}, "Hello."); }).find("pitch 120"), std::string::npos);
  EXPECT_NE(error_of([] { synthesize({"en-us", 50, 20}, "Hello."); }).find("rate 20"), std::string::npos);
  EXPECT_NE(error_of([] { synthesize({"en-us", 50, 175}, "  "); }).find("nothing to say"), std::string::npos);
}

}  // namespace
}  // namespace mesen::speech
