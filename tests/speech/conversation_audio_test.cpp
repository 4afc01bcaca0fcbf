// The test conversation (two seats, and three) against the model it promises (conversation_audio.hpp):
// crosstalk level and delay, mic gains, SNR and labels are measured back from the samples with
// the test's own arithmetic, not read from the generator's figures.
#include "mesen/speech/conversation_audio.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesen/speech/rttm.hpp"

namespace mesen::speech {
namespace {

constexpr std::size_t kFrame = 480;  // 10 ms at 48 kHz

ConversationAudioParams short_params(double crosstalk_db = -12.0, double snr_db = 20.0) {
  ConversationAudioParams p;
  p.shape.length_s = 16.0;
  p.shape.seed = 4;  // both seats talk alone for several seconds, and they overlap once
  p.crosstalk_db = crosstalk_db;
  p.snr_db = snr_db;
  return p;
}

const ConversationAudio& conversation() {
  static const ConversationAudio audio = make_conversation_audio(short_params());
  return audio;
}

// Three seats, a mic each: every seat talks alone for a while in 24 s with this seed.
const ConversationAudio& three_seats() {
  static const ConversationAudio audio = [] {
    ConversationAudioParams p = short_params();
    p.shape.seats = 3;
    p.shape.length_s = 24.0;
    p.shape.seed = 4;
    return make_conversation_audio(p);
  }();
  return audio;
}

int seats_of(const ConversationAudio& a) { return static_cast<int>(a.dry.size()); }

double db(double power) { return 10.0 * std::log10(power); }

double frame_power(const AudioClip& clip, int channel, std::size_t f) {
  double sum = 0.0;
  for (std::size_t i = f * kFrame; i < (f + 1) * kFrame; ++i) sum += static_cast<double>(clip.at(i, channel)) * clip.at(i, channel);
  return sum / kFrame;
}

// Frames where seat `talker`'s dry voice is loud (within 20 dB of the track's peak frame) and
// every other dry track is silent (below −100 dBFS) in this frame and the two around it.
std::vector<std::size_t> single_talk_frames(const ConversationAudio& a, int talker) {
  const AudioClip& own = a.dry[talker];
  const std::size_t frames = own.frames() / kFrame;
  double peak = 0.0;
  for (std::size_t f = 0; f < frames; ++f) peak = std::max(peak, frame_power(own, 0, f));
  std::vector<std::size_t> out;
  for (std::size_t f = 1; f + 1 < frames; ++f) {
    bool others_silent = true;
    for (int j = 0; j < seats_of(a) && others_silent; ++j)
      if (j != talker)
        others_silent = frame_power(a.dry[j], 0, f - 1) < 1e-10 && frame_power(a.dry[j], 0, f) < 1e-10 &&
                        frame_power(a.dry[j], 0, f + 1) < 1e-10;
    if (others_silent && frame_power(own, 0, f) > peak * 1e-2) out.push_back(f);
  }
  return out;
}

// Frames where both dry tracks are silent (below −100 dBFS) here and in the next three frames:
// only noise is in the mics.
std::vector<std::size_t> silent_frames(const ConversationAudio& a) {
  std::vector<std::size_t> out;
  const std::size_t frames = a.dry[0].frames() / kFrame;
  for (std::size_t f = 0; f + 3 < frames; ++f) {
    bool silent = true;
    for (std::size_t g = f; g <= f + 3 && silent; ++g)
      for (const AudioClip& dry : a.dry) silent = silent && frame_power(dry, 0, g) < 1e-10;
    if (silent) out.push_back(f);
  }
  return out;
}

double mean_power(const AudioClip& clip, int channel, const std::vector<std::size_t>& frames) {
  double sum = 0.0;
  for (const std::size_t f : frames) sum += frame_power(clip, channel, f);
  return sum / static_cast<double>(frames.size());
}

// ITU-T P.56's idea computed another way than the library: sort the 10 ms frame powers, and
// take the largest set of loudest frames whose quietest member is within 15.9 dB of its mean.
double active_level_db(const std::vector<float>& x, double gain) {
  std::vector<double> powers;
  for (std::size_t f = 0; (f + 1) * kFrame <= x.size(); ++f) {
    double sum = 0.0;
    for (std::size_t i = f * kFrame; i < (f + 1) * kFrame; ++i) sum += static_cast<double>(x[i]) * x[i];
    if (sum > 0.0) powers.push_back(gain * gain * sum / kFrame);
  }
  std::sort(powers.rbegin(), powers.rend());
  double sum = 0.0, level = 0.0;
  for (std::size_t n = 0; n < powers.size(); ++n) {
    sum += powers[n];
    const double mean = sum / static_cast<double>(n + 1);
    if (powers[n] < mean * std::pow(10.0, -1.59)) break;
    level = mean;
  }
  return db(level);
}

double gain_of(double db_value) { return std::pow(10.0, db_value / 20.0); }

void expect_shape(const ConversationAudio& a, std::size_t seconds) {
  EXPECT_EQ(a.mix.channels, seats_of(a));
  EXPECT_EQ(a.mix.sample_rate_hz, 48000);
  EXPECT_EQ(a.mix.frames(), seconds * 48000u);
  for (const AudioClip& d : a.dry) {
    EXPECT_EQ(d.channels, 1);
    EXPECT_EQ(d.frames(), a.mix.frames());
  }
  std::vector<std::string> names;
  for (int k = 0; k < seats_of(a); ++k) names.push_back("seat" + std::to_string(k));
  EXPECT_EQ(a.labels.seat_names, names);
  for (const float x : a.mix.samples) ASSERT_TRUE(std::isfinite(x) && std::abs(x) < 1.0f);
  // Each dry voice at the requested active level (−30 dBFS), by the test's own measure.
  for (int k = 0; k < seats_of(a); ++k) EXPECT_NEAR(active_level_db(a.dry[k].samples, 1.0), -30.0, 0.5) << "seat " << k;
  // Mic gains within ±mismatch/2, so the mics differ by at most 6 dB.
  for (const double g : a.mic_gain_db) EXPECT_LE(std::abs(g), 3.0);
}

TEST(ConversationAudio, ShapeOfTheResult) {
  ASSERT_EQ(seats_of(conversation()), 2);
  expect_shape(conversation(), 16);
}

TEST(ConversationAudio, ThreeSeatsThreeMics) {
  ASSERT_EQ(seats_of(three_seats()), 3);
  expect_shape(three_seats(), 24);
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(three_seats().labels.per_seat[k].empty()) << "seat " << k << " never speaks";
}

void expect_mic_gains(const ConversationAudio& a) {
  for (int k = 0; k < seats_of(a); ++k) {
    // Least squares of mic k on dry k where only seat k talks; noise is independent of it.
    double xy = 0.0, xx = 0.0;
    for (const std::size_t f : single_talk_frames(a, k))
      for (std::size_t i = f * kFrame; i < (f + 1) * kFrame; ++i) {
        xy += static_cast<double>(a.mix.at(i, k)) * a.dry[k].samples[i];
        xx += static_cast<double>(a.dry[k].samples[i]) * a.dry[k].samples[i];
      }
    ASSERT_GT(xx, 0.0);
    EXPECT_NEAR(20.0 * std::log10(xy / xx), a.mic_gain_db[k], 0.2) << "mic " << k;
  }
}

TEST(ConversationAudio, MicGainIsTheOwnVoicesScale) { expect_mic_gains(conversation()); }
TEST(ConversationAudio, MicGainIsTheOwnVoicesScaleWithThreeSeats) { expect_mic_gains(three_seats()); }

// Another seat's voice in mic k, while only it talks, against the same voice in its own mic: g
// plus the two mics' gain difference (noise power measured in silence and taken off both).
void expect_crosstalk(const ConversationAudio& a, double g_db) {
  const std::vector<std::size_t> quiet = silent_frames(a);
  ASSERT_GT(quiet.size(), 20u);
  for (int k = 0; k < seats_of(a); ++k)
  for (int j = 0; j < seats_of(a); ++j) {
    if (j == k) continue;
    const std::vector<std::size_t> frames = single_talk_frames(a, j);
    ASSERT_GT(frames.size(), 50u) << "seat " << j << " never talks alone";
    const double in_k = mean_power(a.mix, k, frames) - mean_power(a.mix, k, quiet);
    const double in_j = mean_power(a.mix, j, frames) - mean_power(a.mix, j, quiet);
    ASSERT_GT(in_k, 0.0);
    const double measured = db(in_k / in_j);
    const double expected = g_db + a.mic_gain_db[k] - a.mic_gain_db[j];
    EXPECT_NEAR(measured, expected, 1.5) << "mic " << k;
    // And against the dry voice itself: g + G_k.
    EXPECT_NEAR(db(in_k / mean_power(a.dry[j], 0, frames)), g_db + a.mic_gain_db[k], 1.5) << "mic " << k;
  }
}

TEST(ConversationAudio, CrosstalkIsGDownInTheOtherMic) { expect_crosstalk(conversation(), -12.0); }
TEST(ConversationAudio, CrosstalkIsGDownInEveryOtherMicWithThreeSeats) { expect_crosstalk(three_seats(), -12.0); }

TEST(ConversationAudio, CrosstalkAtTheEdgesOfItsRange) {
  expect_crosstalk(make_conversation_audio(short_params(-6.0, 30.0)), -6.0);
  expect_crosstalk(make_conversation_audio(short_params(-30.0, 30.0)), -30.0);
}

// The lag of the peak of the cross-correlation between mic k and another seat's dry voice,
// over 0–10 ms, where only that seat talks.
void expect_crosstalk_delays(const ConversationAudio& a) {
  for (int k = 0; k < seats_of(a); ++k)
  for (int j = 0; j < seats_of(a); ++j) {
    if (j == k) continue;
    const std::vector<std::size_t> frames = single_talk_frames(a, j);
    std::size_t best_lag = 0;
    double best = -1e30;
    for (std::size_t lag = 0; lag <= 480; ++lag) {
      double r = 0.0;
      for (const std::size_t f : frames)
        for (std::size_t i = f * kFrame; i < (f + 1) * kFrame; ++i)
          if (i >= lag) r += static_cast<double>(a.mix.at(i, k)) * a.dry[j].samples[i - lag];
      if (r > best) {
        best = r;
        best_lag = lag;
      }
    }
    const double lag_ms = static_cast<double>(best_lag) / 48.0;
    EXPECT_GE(lag_ms, 2.0) << "mic " << k;
    EXPECT_LE(lag_ms, 6.0) << "mic " << k;
    EXPECT_NEAR(lag_ms, a.crosstalk_delay_ms[k][j], 1.0 / 48.0) << "mic " << k << " from seat " << j;
  }
}

TEST(ConversationAudio, CrosstalkArrivesTwoToSixMsLate) { expect_crosstalk_delays(conversation()); }
TEST(ConversationAudio, CrosstalkArrivesTwoToSixMsLateWithThreeSeats) { expect_crosstalk_delays(three_seats()); }

// Noise in silence against the own voice's active level in that mic (G_k · dry_k).
void expect_snr(const ConversationAudio& a, double snr_db) {
  const std::vector<std::size_t> quiet = silent_frames(a);
  ASSERT_GT(quiet.size(), 20u);
  for (int k = 0; k < seats_of(a); ++k) {
    const double speech = active_level_db(a.dry[k].samples, gain_of(a.mic_gain_db[k]));
    const double noise = db(mean_power(a.mix, k, quiet));
    EXPECT_NEAR(speech - noise, snr_db, 1.5) << "mic " << k;
  }
}

TEST(ConversationAudio, NoiseIsSnrBelowTheOwnVoice) { expect_snr(conversation(), 20.0); }
TEST(ConversationAudio, NoiseIsSnrBelowTheOwnVoiceWithThreeSeats) { expect_snr(three_seats(), 20.0); }

TEST(ConversationAudio, SnrAtTheEdgesOfItsRange) {
  expect_snr(make_conversation_audio(short_params(-12.0, 10.0)), 10.0);
  expect_snr(make_conversation_audio(short_params(-12.0, 30.0)), 30.0);
}

TEST(ConversationAudio, NothingIsLabelledWhereTheDryTrackIsSilent) {
  const ConversationAudio& a = conversation();
  for (int k = 0; k < 2; ++k) {
    const AudioClip& dry = a.dry[k];
    const std::vector<Interval>& labels = a.labels.per_seat[k];
    ASSERT_FALSE(labels.empty());
    const std::size_t frames = dry.frames() / kFrame;
    // Runs of frames below −90 dBFS longer than 250 ms: no label reaches into them (10 ms of
    // slack at each end for the frame grid).
    std::size_t run_start = 0;
    for (std::size_t f = 0; f <= frames; ++f) {
      const bool silent = f < frames && frame_power(dry, 0, f) < 1e-9;
      if (silent) continue;
      if (f - run_start > 25) {
        const double from = static_cast<double>(run_start + 1) * 0.01, to = static_cast<double>(f - 1) * 0.01;
        for (const Interval& i : labels)
          EXPECT_FALSE(i.start_s < to && i.end_s > from)
              << "seat " << k << " labelled " << i.start_s << "–" << i.end_s << " in silence " << from << "–" << to;
      }
      run_start = f + 1;
    }
    // Every loud frame (within 20 dB of the active level) is labelled.
    const double loud = std::pow(10.0, (-30.0 - 20.0) / 10.0);
    for (std::size_t f = 0; f < frames; ++f) {
      if (frame_power(dry, 0, f) < loud) continue;
      const double t = (static_cast<double>(f) + 0.5) * 0.01;
      EXPECT_TRUE(std::any_of(labels.begin(), labels.end(), [t](const Interval& i) { return i.start_s <= t && t < i.end_s; }))
          << "seat " << k << " speaks at " << t << " s unlabelled";
    }
    // Gaps under 250 ms are filled and islands under 60 ms dropped.
    for (std::size_t i = 0; i < labels.size(); ++i) {
      EXPECT_GE(labels[i].length_s(), 0.06 - 1e-9);
      if (i > 0) {
        EXPECT_GE(labels[i].start_s - labels[i - 1].end_s, 0.25 - 1e-9);
      }
    }
  }
}

TEST(ConversationAudio, LabelsSurviveRttm) {
  const ConversationAudio& a = conversation();
  std::stringstream text;
  write_rttm(text, a.labels, "two_mics");
  const VoiceActivity back = parse_rttm(text, "memory");
  ASSERT_EQ(back.seats(), 2);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(back.per_seat[k].size(), a.labels.per_seat[k].size());
    for (std::size_t i = 0; i < back.per_seat[k].size(); ++i) {
      EXPECT_NEAR(back.per_seat[k][i].start_s, a.labels.per_seat[k][i].start_s, 1e-3);
      EXPECT_NEAR(back.per_seat[k][i].end_s, a.labels.per_seat[k][i].end_s, 1e-3);
    }
  }
}

TEST(ConversationAudio, TurnsKeepToThePlan) {
  const ConversationAudio& a = conversation();
  ASSERT_FALSE(a.turns.empty());
  for (const RenderedTurn& t : a.turns) {
    EXPECT_GT(t.end_s, t.start_s);
    EXPECT_FALSE(t.text.empty());
    const auto& plan = a.plan.per_seat[t.seat];
    const auto planned = std::find_if(plan.begin(), plan.end(), [&](const Interval& i) { return i.start_s == t.start_s; });
    ASSERT_NE(planned, plan.end()) << "turn at " << t.start_s << " s is not in the plan";
    if (!t.backchannel) {
      EXPECT_LE(t.end_s, planned->end_s + 1e-6) << "turn at " << t.start_s << " s overruns";
    }
  }
}

// A turn the other seat breaks into (its planned start inside this turn's planned interval)
// is still talking the generator's shortest overlap (0.2 s) after the other starts, or up to its
// own planned end if that comes first.
TEST(ConversationAudio, PlannedOverlapsAreHeard) {
  for (const std::uint64_t seed : {2u, 10u, 29u}) {  // seeds whose 16 s plan has an overlapping turn
    ConversationAudioParams p = short_params();
    p.shape.seed = seed;
    const ConversationAudio a = make_conversation_audio(p);
    int overlaps = 0;
    for (const RenderedTurn& t : a.turns) {
      if (t.backchannel) continue;
      const auto& plan = a.plan.per_seat[t.seat];
      const auto planned = std::find_if(plan.begin(), plan.end(), [&](const Interval& i) { return i.start_s == t.start_s; });
      ASSERT_NE(planned, plan.end());
      for (const Interval& o : a.plan.per_seat[1 - t.seat]) {
        if (o.length_s() < 1.0 || o.start_s <= planned->start_s || o.start_s >= planned->end_s) continue;
        ++overlaps;
        EXPECT_GE(t.end_s, std::min(o.start_s + 0.2, planned->end_s) - 1e-3)
            << "seed " << seed << ": seat " << t.seat << " stops at " << t.end_s << " s, the other starts at "
            << o.start_s << " s";
      }
    }
    EXPECT_GT(overlaps, 0) << "seed " << seed << " plans no overlap to check";
  }
}

TEST(ConversationAudio, SameSeedSameSamplesOtherSeedOthers) {
  const ConversationAudio again = make_conversation_audio(short_params());
  EXPECT_EQ(again.mix.samples, conversation().mix.samples);
  EXPECT_EQ(again.labels.per_seat.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(again.labels.per_seat[k].size(), conversation().labels.per_seat[k].size());
    for (std::size_t i = 0; i < again.labels.per_seat[k].size(); ++i)
      EXPECT_EQ(again.labels.per_seat[k][i].start_s, conversation().labels.per_seat[k][i].start_s);
  }
  ConversationAudioParams other = short_params();
  other.shape.seed = 8;
  other.shape.length_s = 4.0;
  const ConversationAudio different = make_conversation_audio(other);
  EXPECT_FALSE(std::equal(different.mix.samples.begin(), different.mix.samples.end(), again.mix.samples.begin()));
}

// Two tone bursts 100 ms apart (one label), silence, a 30 ms blip (dropped), silence, a burst.
TEST(LabelSpeech, FillsShortGapsAndDropsShortIslands) {
  AudioClip clip{48000, 1, std::vector<float>(48000 * 4, 0.0f)};
  auto tone = [&](double from_s, double to_s) {
    for (auto i = static_cast<std::size_t>(from_s * 48000); i < static_cast<std::size_t>(to_s * 48000); ++i)
      clip.samples[i] = 0.1f * static_cast<float>(std::sin(2.0 * M_PI * 200.0 * static_cast<double>(i) / 48000.0));
  };
  tone(0.5, 1.0);
  tone(1.1, 1.6);
  tone(2.0, 2.03);
  tone(3.0, 3.5);
  const std::vector<Interval> labels = label_speech(clip, SpeechLabelling{});
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_NEAR(labels[0].start_s, 0.5, 1e-9);
  EXPECT_NEAR(labels[0].end_s, 1.6, 1e-9);
  EXPECT_NEAR(labels[1].start_s, 3.0, 1e-9);
  EXPECT_NEAR(labels[1].end_s, 3.5, 1e-9);
}

// A sine of amplitude A that sounds half the time: P.56 leaves the silence out, A²/2.
TEST(ActiveSpeechLevel, IgnoresSilence) {
  std::vector<float> x(48000 * 2, 0.0f);
  for (std::size_t i = 0; i < 48000; ++i) x[i] = 0.25f * static_cast<float>(std::sin(2.0 * M_PI * 250.0 * static_cast<double>(i) / 48000.0));
  EXPECT_NEAR(active_speech_level_dbfs(x, 48000), 20.0 * std::log10(0.25 / std::sqrt(2.0)), 0.05);
  EXPECT_EQ(active_speech_level_dbfs(std::vector<float>(4800, 0.0f), 48000), -200.0);
}

TEST(ConversationSummary, SharesFromTheLabels) {
  ConversationAudio a;
  a.labels.length_s = 4.0;
  a.labels.seat_names = {"seat0", "seat1"};
  a.labels.per_seat = {{{0.0, 2.0}}, {{1.0, 3.0}}};
  a.turns = {{0, 0.0, 6.0, false, "a"}, {1, 1.0, 3.0, false, "b"}, {0, 2.5, 2.8, true, "yeah"}};
  const ConversationSummary s = summarise(a);
  EXPECT_DOUBLE_EQ(s.speech_share[0], 0.5);
  EXPECT_DOUBLE_EQ(s.speech_share[1], 0.5);
  EXPECT_DOUBLE_EQ(s.overlap_share, 1.0 / 3.0);
  EXPECT_EQ(s.turns, 2);
  EXPECT_EQ(s.turns_over_5s, 1);
  EXPECT_EQ(s.overlapping_turn_changes, 1);
  EXPECT_EQ(s.backchannels, 1);
}

// Three seats: seat0 0–2 s, seat1 1–3 s, seat2 2.5–4 s: someone speaks 4 s of it, two or more
// 1.5 s (1–2 s and 2.5–3 s).
TEST(ConversationSummary, OverlapWithThreeSeats) {
  ConversationAudio a;
  a.labels.length_s = 8.0;
  a.labels.seat_names = {"seat0", "seat1", "seat2"};
  a.labels.per_seat = {{{0.0, 2.0}}, {{1.0, 3.0}}, {{2.5, 4.0}}};
  const ConversationSummary s = summarise(a);
  ASSERT_EQ(s.speech_share.size(), 3u);
  EXPECT_DOUBLE_EQ(s.speech_share[2], 1.5 / 8.0);
  EXPECT_DOUBLE_EQ(s.overlap_share, 1.5 / 4.0);
}

TEST(ConversationAudio, BadParametersNameTheProblem) {
  auto message_of = [](ConversationAudioParams p) {
    try {
      make_conversation_audio(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  ConversationAudioParams p = short_params();
  p.crosstalk_db = 5.0;
  EXPECT_NE(message_of(p).find("crosstalk 5 dB"), std::string::npos) << message_of(p);
  p = short_params();
  p.shape.seats = 5;
  EXPECT_NE(message_of(p).find("5 seats; it is made for 2 to 4"), std::string::npos) << message_of(p);
  p = short_params();
  p.shape.seats = 3;
  p.voices.resize(2);
  EXPECT_NE(message_of(p).find("2 voices for 3 seats"), std::string::npos) << message_of(p);
  p = short_params();
  p.delay_min_ms = 7.0;
  p.delay_max_ms = 3.0;
  EXPECT_NE(message_of(p).find("delay"), std::string::npos);
}

}  // namespace
}  // namespace mesen::speech
