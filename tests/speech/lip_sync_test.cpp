// Lip sync on formant vowels of known F1/F2: the matching viseme wins, silence closes the
// mouth, and the weight follows the sound within 50 ms.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesen/speech/lip_sync.hpp"
#include "synthetic_voices.hpp"

using namespace mesen::speech;
using namespace mesen::speech::testing;

namespace {

int argmax(const std::array<float, kVisemeCount>& w) {
  return static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
}

}  // namespace

TEST(Formants, FoundWithinTenPercentOnSyntheticVowels) {
  for (auto [f1, f2] : std::vector<std::pair<double, double>>{{750, 1150}, {300, 2300}, {350, 900}, {550, 1900}}) {
    const auto v = vowel(f1, f2, 0.2, 16000);
    const Formants f = estimate_formants(std::span<const float>(v).subspan(1600, 480), 16000);
    ASSERT_TRUE(f.found) << f1 << "/" << f2;
    SCOPED_TRACE(::testing::Message() << "found " << f.f1_hz << "/" << f.f2_hz);
    EXPECT_NEAR(f.f1_hz, f1, 0.1 * f1);
    EXPECT_NEAR(f.f2_hz, f2, 0.1 * f2);
  }
}

TEST(LipSync, EachVowelDrivesItsViseme) {
  // Peterson & Barney's means for ɑ, i, u, ɛ, ɔ, not the code's table: aa ih ou ee oh.
  const std::vector<std::pair<double, double>> vowels = {{760, 1150}, {280, 2500}, {330, 900}, {560, 2050}, {580, 860}};
  for (int expected = 0; expected < kVisemeCount; ++expected) {
    LipSync lips(kRate);
    const auto v = vowel(vowels[expected].first, vowels[expected].second, 0.5);
    std::array<float, kVisemeCount> w{};
    for (std::size_t i = 0; i + 480 <= v.size(); i += 480) w = lips.push(std::span<const float>(v).subspan(i, 480), true, 25.0);
    EXPECT_EQ(argmax(w), expected) << "vowel " << expected;
    EXPECT_GT(w[expected], 0.4f);
  }
}

TEST(LipSync, MouthClosesWhenTheSeatStopsSpeaking) {
  LipSync lips(kRate);
  const auto v = vowel(760, 1150, 0.3);
  for (std::size_t i = 0; i + 480 <= v.size(); i += 480) lips.push(std::span<const float>(v).subspan(i, 480), true, 25.0);
  std::array<float, kVisemeCount> w{};
  const std::vector<float> silence(480, 0.0f);
  for (int i = 0; i < 30; ++i) w = lips.push(silence, false, -20.0);
  for (float x : w) EXPECT_LT(x, 0.01f);
}

TEST(LipSync, WeightFollowsTheSoundWithinFiftyMilliseconds) {
  LipSync lips(kRate);
  const std::vector<float> silence(480, 0.0f);
  for (int i = 0; i < 20; ++i) lips.push(silence, false, -20.0);
  const auto v = vowel(760, 1150, 0.5);
  std::vector<float> aa;
  for (std::size_t i = 0; i + 480 <= v.size(); i += 480) aa.push_back(lips.push(std::span<const float>(v).subspan(i, 480), true, 25.0)[0]);
  const float settled = aa.back();
  ASSERT_GT(settled, 0.3f);
  // Frame i ends (i + 1) × 10 ms after the sound began.
  int first = -1;
  for (std::size_t i = 0; i < aa.size(); ++i)
    if (aa[i] >= 0.5f * settled) {
      first = static_cast<int>(i);
      break;
    }
  ASSERT_GE(first, 0);
  EXPECT_LE((first + 1) * 10, 50);
}

// A hop of any length is taken safely (the history is 30 ms): one much longer than the history
// (here 200 ms in one push) keeps its newest part and still names the vowel; an empty one and a
// one-sample one change nothing harmful.
TEST(LipSync, HopsOfAnyLengthAreTakenWithinBounds) {
  LipSync lips(kRate);
  const auto v = vowel(760, 1150, 0.5);
  const std::array<float, kVisemeCount> w = lips.push(std::span<const float>(v).subspan(0, size_t(kRate) / 5), true, 25.0);
  EXPECT_EQ(argmax(w), 0);
  lips.push(std::span<const float>(), true, 25.0);
  lips.push(std::span<const float>(v).subspan(0, 1), true, 25.0);
  const std::array<float, kVisemeCount> again = lips.push(std::span<const float>(v).subspan(0, size_t(kRate) / 5), true, 25.0);
  EXPECT_EQ(argmax(again), 0);
}
