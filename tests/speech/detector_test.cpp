// The speaker detector on signals with a known truth: one person's voice never turns the other
// seat on, overlap is seen, onsets are fast; the VAD's hysteresis and hangover.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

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

double rms(const std::vector<float>& x) {
  double sum = 0.0;
  for (const float v : x) sum += double(v) * v;
  return std::sqrt(sum / double(std::max<std::size_t>(x.size(), 1)));
}

// Utterances that open with 250 ms of /s/ (white noise above 4 kHz, 24 dB under the vowel that
// follows) under a room's rumble (brown noise 20 dB under the vowels, nearly all of it below
// 500 Hz, so louder than the /s/ over the whole band): seat 0 speaks, mic 1 hears it 12 dB down
// and 4 ms late. Returns the clip; starts_s gets each /s/'s start.
AudioClip fricative_onsets(std::vector<double>& starts_s) {
  const double length_s = 15.0;
  const auto n = std::size_t(length_s * kRate);
  std::vector<float> talker(n, 0.0f);
  mesen::random::Rng rng(7);
  starts_s = {4.0, 6.5, 9.0, 11.5, 14.0};  // after 3 s of noise alone: the floors have settled
  for (const double start_s : starts_s) {
    HighPass2 hp1(4000.0, kRate), hp2(4000.0, kRate);
    std::vector<float> hiss(std::size_t(0.25 * kRate));
    for (float& x : hiss) x = float(hp2.push(hp1.push(rng.normal(0.0, 1.0))));
    const std::vector<float> vowel_part = vowel(700.0, 1200.0, 0.6);
    const double hiss_gain = 0.063 * rms(vowel_part) / rms(hiss);  // −24 dB
    const auto at = std::size_t(start_s * kRate);
    for (std::size_t i = 0; i < hiss.size(); ++i) talker[at + i] += float(hiss_gain * hiss[i]);
    for (std::size_t i = 0; i < vowel_part.size(); ++i) talker[at + hiss.size() + i] += vowel_part[i];
  }
  const double voice_rms = 0.03;
  const double scale = voice_rms / rms(vowel(700.0, 1200.0, 0.6));
  for (float& x : talker) x = float(x * scale);
  AudioClip clip;
  clip.sample_rate_hz = kRate;
  clip.channels = 2;
  clip.samples.resize(2 * n);
  const double g = std::pow(10.0, -12.0 / 20.0);
  const auto delay = std::size_t(0.004 * kRate);
  constexpr double kPole = 0.982;  // brown: −6 dB/octave above 140 Hz
  std::array<double, 2> rumble = {rng.normal(0.0, 1.0 / std::sqrt(1.0 - kPole * kPole)),
                                  rng.normal(0.0, 1.0 / std::sqrt(1.0 - kPole * kPole))};  // already steady
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      rumble[k] = kPole * rumble[k] + rng.normal(0.0, 1.0);
      const double noise = 0.00057 * rumble[k];             // RMS 0.003, 20 dB under the vowels
      const double own = k == 0 ? talker[i] : (i >= delay ? g * talker[i - delay] : 0.0);
      clip.at(i, k) = float(own + noise);
    }
  return clip;
}

// The first frame of speech at or after t_s (−1 if none within 1 s).
double onset_after(const Detection& d, int seat, double t_s) {
  for (const VoiceFrame& f : d.frames[size_t(seat)])
    if (f.t_s >= t_s - 0.05 && f.t_s < t_s + 1.0 && f.speaking) return f.t_s;
  return -1.0;
}

}  // namespace

// The high band finds a fricative onset under low rumble as it starts; the full band alone only
// at its vowel, 250 ms on. The other mic, hearing the same hiss 12 dB down, stays off either way.
TEST(SpeakerDetector, FricativeOnsetsUnderRumbleAreFoundByTheHighBand) {
  std::vector<double> starts_s;
  const AudioClip clip = fricative_onsets(starts_s);
  DetectorConfig full_band_only;
  full_band_only.high_band = false;
  const Detection with = detect(clip), without = detect(clip, full_band_only);
  for (const double start_s : starts_s) {
    const double found_s = onset_after(with, 0, start_s), late_s = onset_after(without, 0, start_s);
    std::printf("/s/ at %.2f s: found %.0f ms on with the high band, %.0f ms on with the full band alone\n", start_s,
                1e3 * (found_s - start_s), 1e3 * (late_s - start_s));
    ASSERT_GE(found_s, 0.0) << start_s;
    EXPECT_LE(found_s - start_s, 0.04) << start_s;
    ASSERT_GE(late_s, 0.0) << start_s;
    EXPECT_GE(late_s - start_s, 0.2) << "the full band alone finds it at the vowel: " << start_s;
  }
  for (const Detection* d : {&with, &without})
    for (const VoiceFrame& f : d->frames[1])
      if (f.t_s >= 3.0) {
        EXPECT_FALSE(f.speaking) << "crosstalk turned the silent seat on at " << f.t_s;
      }
}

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

// A mic measured elsewhere (MicAnalyser, as a performer's PC does) and its frames given to the
// detector decide exactly what its hops would: the same speaking flags, SNRs and visemes.
TEST(SpeakerDetector, MicFramesFromAnAnalyserDecideAsTheHopsDo) {
  const Case c = conversation(-12.0, 3.0);
  SpeakerDetector from_hops(2, kRate), from_frames(2, kRate);
  std::vector<MicAnalyser> analysers(2, MicAnalyser(kRate));
  const int hop = from_hops.hop_samples();
  std::vector<std::vector<float>> samples(2, std::vector<float>(size_t(hop)));
  std::vector<std::span<const float>> hops(2);
  std::vector<MicFrame> frames(2);
  long speaking = 0, mouth_open = 0;
  for (size_t f = 0; f < c.clip.frames() / size_t(hop); ++f) {
    for (int k = 0; k < 2; ++k) {
      for (int i = 0; i < hop; ++i) samples[size_t(k)][size_t(i)] = c.clip.at(f * size_t(hop) + size_t(i), k);
      hops[size_t(k)] = samples[size_t(k)];
      frames[size_t(k)] = analysers[size_t(k)].push(hops[size_t(k)]);
    }
    const std::span<const VoiceFrame> pushed = from_hops.push(hops);
    const std::vector<VoiceFrame> want(pushed.begin(), pushed.end());
    const std::span<const VoiceFrame> got = from_frames.push_frames(frames);
    for (size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(got[k].speaking, want[k].speaking) << "frame " << f << " seat " << k;
      ASSERT_EQ(got[k].own_snr_db, want[k].own_snr_db) << "frame " << f << " seat " << k;
      ASSERT_EQ(got[k].high_snr_db, want[k].high_snr_db) << "frame " << f << " seat " << k;
      ASSERT_EQ(got[k].visemes, want[k].visemes) << "frame " << f << " seat " << k;
      speaking += want[k].speaking ? 1 : 0;
      mouth_open += want[k].visemes[0] + want[k].visemes[1] + want[k].visemes[2] + want[k].visemes[3] + want[k].visemes[4] > 0.1f;
    }
  }
  EXPECT_GT(speaking, 1000);  // the comparison saw speech, and mouths that moved
  EXPECT_GT(mouth_open, 500);
  EXPECT_THROW(from_frames.push_frames(std::span(frames).first(1)), std::invalid_argument);
}

// Frames that never came (heard = false) leave a seat quiet with its noise floor held; had they
// been taken as silence, the floor would fall and the room's noise after them read as speech.
TEST(SpeakerDetector, UnheardFramesHoldTheFloorWhereSilenceWouldDropIt) {
  enum class Gap { none, unheard, silence };
  const auto run = [](Gap gap) {
    SpeakerDetector detector(2, kRate);
    std::vector<MicAnalyser> mics(2, MicAnalyser(kRate));
    std::mt19937 rng(4);
    std::normal_distribution<float> n(0.0f, 0.003f);  // about −50 dBFS of room noise, each mic its own
    std::vector<float> hop(size_t(detector.hop_samples()));
    std::vector<MicFrame> frames(2);
    double floor_after_db = 0.0;
    long spoke_after = 0;
    for (int f = 0; f < 900; ++f) {
      for (size_t k = 0; k < 2; ++k) {
        for (float& x : hop) x = n(rng);
        frames[k] = mics[k].push(hop);
      }
      if (f >= 300 && f < 400 && gap != Gap::none)  // one second of seat 1 missing
        frames[1] = gap == Gap::unheard ? MicFrame{.heard = false} : MicFrame{};
      const std::span<const VoiceFrame> out = detector.push_frames(frames);
      if (f == 420) floor_after_db = out[1].noise_floor_dbfs;
      if (f >= 400) spoke_after += out[1].speaking ? 1 : 0;
    }
    return std::pair{floor_after_db, spoke_after};
  };
  const auto [floor_db, spoke] = run(Gap::none);
  const auto [held_db, held_spoke] = run(Gap::unheard);
  EXPECT_NEAR(held_db, floor_db, 1.0);
  EXPECT_EQ(spoke, 0);
  EXPECT_EQ(held_spoke, 0);
  const auto [dropped_db, dropped_spoke] = run(Gap::silence);  // the control: silence drops it
  EXPECT_LT(dropped_db, floor_db - 20.0);
  EXPECT_GT(dropped_spoke, 10);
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
