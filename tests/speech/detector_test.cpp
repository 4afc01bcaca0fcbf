// The speaker detector on signals with a known truth: one person's voice never turns the other
// seat on, overlap is seen, onsets are fast; the VAD's hysteresis and hangover.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesen/speech/speaker_detector.hpp"
#include "mesen/speech/vad.hpp"
#include "mesen/speech/vad_evaluation.hpp"
#include "synthetic_voices.hpp"

using namespace mesen::speech;
using namespace mesen::speech::testing;

namespace {

struct Case {
  VoiceActivity truth;
  AudioClip clip;
};

// Alternating turns with a 3 s overlap at 24–27 s, noise 20 dB under the voices.
Case conversation(double crosstalk_db, double delay_ms, double gain0_db = 0, double gain1_db = 0) {
  Case c;
  c.truth.seat_names = {"seat0", "seat1"};
  c.truth.per_seat = {{{1.0, 6.0}, {9.0, 13.5}, {18.0, 27.0}}, {{6.5, 8.5}, {14.0, 17.5}, {24.0, 30.0}}};
  c.truth.length_s = 32.0;
  const auto v0 = voice(c.truth.per_seat[0], 32.0, 1);
  const auto v1 = voice(c.truth.per_seat[1], 32.0, 2);
  c.clip = two_mics(v0, v1, crosstalk_db, delay_ms, 0.01, 3, gain0_db, gain1_db);
  return c;
}

// Detected speech time of seat k inside [a, b).
double detected_s(const Detection& d, int k, double a, double b) {
  double t = 0;
  for (const VoiceFrame& f : d.frames[k])
    if (f.t_s >= a && f.t_s < b && f.speaking) t += kFrameS;
  return t;
}

}  // namespace

TEST(Vad, UnconfirmedSpikeEndsAtOnceConfirmedSpeechHoldsTheHangover) {
  Vad vad(VadConfig{8.0, 4.0, 3, 0.25});
  EXPECT_FALSE(vad.push(0.0));
  EXPECT_TRUE(vad.push(9.0));   // one loud frame starts speech
  EXPECT_FALSE(vad.push(0.0));  // not confirmed: ends at once
  EXPECT_TRUE(vad.push(9.0));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(vad.push(6.0));  // started at 9, stays over 4
  EXPECT_TRUE(vad.push(10.0));
  int held = 0;
  while (vad.push(0.0)) ++held;
  EXPECT_EQ(held, 25);  // 250 ms of hangover
}

TEST(Vad, HangoverEndsWhenAnotherSeatTakesTheFloor) {
  Vad vad;
  for (int i = 0; i < 10; ++i) vad.push(20.0);
  EXPECT_TRUE(vad.push(0.0, OthersSpeech::TookFloor));   // one quiet frame: could be a pause
  EXPECT_TRUE(vad.push(0.0, OthersSpeech::TookFloor));   // two
  EXPECT_FALSE(vad.push(0.0, OthersSpeech::TookFloor));  // then the turn has passed
}

TEST(Vad, OverlapEndsWithAShortHangover) {
  Vad vad;
  for (int i = 0; i < 10; ++i) vad.push(20.0);
  int held = 0;
  while (vad.push(0.0, OthersSpeech::Speaking)) ++held;
  EXPECT_EQ(held, 8);  // 80 ms, not 250
}

TEST(Vad, HysteresisKeepsSpeechBetweenTheThresholds) {
  Vad vad(VadConfig{8.0, 4.0, 3, 0.25});
  EXPECT_FALSE(vad.push(7.0));  // under the on threshold
  EXPECT_TRUE(vad.push(8.5));
  for (int i = 0; i < 50; ++i) EXPECT_TRUE(vad.push(5.0));  // over off, under on
}

TEST(SpeakerDetector, OnePersonNeverTurnsTheOtherSeatOn) {
  for (double crosstalk_db : {-6.0, -12.0, -30.0}) {
    const Case c = conversation(crosstalk_db, 4.0);
    const Detection d = detect(c.clip);
    // 6.5–8.5 and 14–17.5: only seat 1 speaks (after seat 0's hangover has run out).
    EXPECT_LT(detected_s(d, 0, 6.8, 8.5) + detected_s(d, 0, 14.3, 17.5), 0.05) << crosstalk_db << " dB";
    EXPECT_GT(detected_s(d, 1, 6.8, 8.5), 1.6) << crosstalk_db << " dB";
  }
}

TEST(SpeakerDetector, MicGainMismatchDoesNotFoolTheGate) {
  // Mic 1 6 dB hot and mic 0 6 dB cold: seat 0's leakage in mic 1 is louder than it would
  // be with matched mics; the gate learns it.
  const Case c = conversation(-12.0, 3.0, -6.0, 6.0);
  const Detection d = detect(c.clip);
  EXPECT_LT(detected_s(d, 1, 9.3, 13.5) + detected_s(d, 1, 1.3, 6.0), 0.1);
  EXPECT_GT(detected_s(d, 0, 9.3, 13.5), 3.5);
}

TEST(SpeakerDetector, OverlapIsSeenOnBothSeats) {
  const Case c = conversation(-12.0, 4.0);
  const Detection d = detect(c.clip);
  // 2.8 s of overlap; the voices' syllable gaps (30–80 ms) around the short overlap hangover
  // cost a little: both seats must still be on for most of it.
  EXPECT_GT(detected_s(d, 0, 24.2, 27.0), 2.2);
  EXPECT_GT(detected_s(d, 1, 24.2, 27.0), 2.2);
}

TEST(SpeakerDetector, ScoresWellAgainstTheTruth) {
  const Case c = conversation(-12.0, 4.0);
  const Detection d = detect(c.clip);
  const auto scores = score(c.truth, d.activity, c.truth.length_s);
  for (const SeatScore& s : scores) {
    EXPECT_GT(s.f1, 0.95);
    EXPECT_LT(s.crosstalk_false_alarm, 0.01);
    EXPECT_LT(s.onset_median_ms, 30.0);
    EXPECT_EQ(s.onsets_matched, s.onsets_labelled);
  }
}

TEST(SpeakerDetector, SilenceAndDigitalZerosGiveNoSpeech) {
  AudioClip clip;
  clip.channels = 2;
  clip.samples.assign(2 * kRate * 5, 0.0f);
  const Detection d = detect(clip);
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(d.activity.per_seat[k].empty());
}

#ifdef MESEN_ASSETS_DIR
#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/rttm.hpp"

// The bundled sample (−12 dB crosstalk, 20 dB SNR): issue 3's targets, asserted.
TEST(SpeakerDetector, MeetsTheTargetsOnTheBundledSample) {
  const AudioClip clip = read_audio_file(MESEN_ASSETS_DIR "/conversation/two_mics.flac");
  const VoiceActivity labels = read_rttm(MESEN_ASSETS_DIR "/conversation/two_mics.rttm");
  DetectorConfig config;
  config.lip_sync = false;  // not scored here; keeps the ASan run short
  const auto scores = score(labels, detect(clip, config).activity, clip.length_s());
  ASSERT_EQ(scores.size(), 2u);
  for (const SeatScore& s : scores) {
    EXPECT_GE(s.f1, 0.97);
    EXPECT_LE(s.crosstalk_false_alarm, 0.005);
    EXPECT_LE(s.onset_median_ms, 30.0);
    EXPECT_LE(s.onset_p95_ms, 80.0);
    // A labelled onset after a pause just over 250 ms can fall inside the hangover (no new
    // detected onset): most must still be matched.
    EXPECT_GE(s.onsets_matched, 0.9 * s.onsets_labelled);
  }
}
#endif

#include "mesen/speech/file_source.hpp"

TEST(FileSource, PacesHopsByTheCallersClockAndResamples) {
  AudioClip clip;
  clip.sample_rate_hz = 16000;
  clip.channels = 2;
  clip.samples.assign(2 * 16000, 0.25f);  // 1 s
  FileSource source(clip, 48000);
  EXPECT_EQ(source.hop_samples(), 480);
  EXPECT_EQ(source.hops_due(0.0), 0);
  EXPECT_EQ(source.hops_due(0.0299), 2);   // hops ending at 10 and 20 ms
  EXPECT_EQ(source.hops_due(0.030), 3);
  std::vector<std::vector<float>> hops;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(source.next(hops));
  EXPECT_EQ(source.hops_due(0.030), 0);    // taken
  ASSERT_EQ(hops.size(), 2u);
  EXPECT_NEAR(hops[1][200], 0.25f, 1e-3f);  // a constant survives resampling
  int more = 0;
  while (source.next(hops)) ++more;
  EXPECT_NEAR(more, 97, 1);  // 1 s is 100 hops
  EXPECT_EQ(source.hops_due(100.0), 0);
}

TEST(SpeakerDetector, ClippedMicsStillGiveADefinedGoodResult) {
  Case c = conversation(-12.0, 4.0);
  for (float& x : c.clip.samples) x = std::clamp(x * 20.0f, -1.0f, 1.0f);  // hard clipping
  const auto scores = score(c.truth, detect(c.clip).activity, c.truth.length_s);
  for (const SeatScore& s : scores) {
    EXPECT_GT(s.f1, 0.9);
    EXPECT_LT(s.crosstalk_false_alarm, 0.02);
  }
}

// A hop that is not one 10 ms frame is refused by name, before any stage takes it.
TEST(SpeakerDetector, AHopOfTheWrongLengthIsRefused) {
  SpeakerDetector detector(2, 48000);
  const std::vector<float> right(480, 0.0f), long_hop(4800, 0.0f);
  const std::vector<std::span<const float>> good = {right, right}, bad = {right, long_hop};
  EXPECT_NO_THROW(detector.push(good));
  try {
    detector.push(bad);
    ADD_FAILURE() << "took a 4800-sample hop";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seat 1's hop has 4800 samples, not the 480"), std::string::npos) << e.what();
  }
}
