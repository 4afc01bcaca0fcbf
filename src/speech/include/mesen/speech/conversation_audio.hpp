// Labelled test conversations, one mic per seat (issue 3, "Test data"; N seats for the
// three-seat show): a generated turn-taking timeline filled with espeak-ng speech, one dry track
// per seat, then one microphone per seat that hears its own talker, every other talker down by
// a crosstalk gain and a delay, and noise; labels come from the dry tracks, so they are the truth
// a VAD is scored against.
//
//   mic k = G_k · (dry_k + g · Σ_{j≠k} dry_j(t − d_kj)) + noise_k
//
// G_k: mic gain (the mics differ by up to mic_mismatch_db), g: crosstalk gain, d_kj: the extra
// path from seat j's mouth to mic k, noise_k: white or pink noise in the voices' band (up to
// espeak-ng's 11 kHz) at snr_db below the own voice's active speech level in that mic.
// Deterministic for a seed: every random draw comes from random::Rng streams derived from
// shape.seed, and synthesize() is a pure function.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "mesen/speech/audio_clip.hpp"
#include "mesen/speech/conversation_generator.hpp"
#include "mesen/speech/synth.hpp"
#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech {

// Pink: about −3 dB/octave over the speech band. Brown: −6 dB/octave, a room's rumble, HVAC and
// traffic, most of its power below 500 Hz (where a fricative has none).
enum class NoiseColour { White, Pink, Brown };

// What the talkers say: everyday small talk, or sentences that all begin with an unvoiced
// fricative ("So…", "Honestly…", "Fine…"), for testing onsets a broadband detector finds late.
enum class LineSet { small_talk, fricative_starts };

// How speech labels are read off a dry track: 10 ms frames whose RMS is above the track's
// active level − below_active_db (and above floor_dbfs), short gaps filled, short islands dropped.
struct SpeechLabelling {
  double frame_s = 0.010;
  double below_active_db = 30.0;
  double floor_dbfs = -70.0;
  double fill_gap_s = 0.250;
  double min_island_s = 0.060;
};

struct ConversationAudioParams {
  ConversationShape shape{.length_s = 120.0};  // 2–4 seats; shape.seed seeds everything
  // Seat k speaks with voices[k]; there must be one for every seat.
  std::vector<VoiceSpec> voices{VoiceSpec{"en-us", 40, 165}, VoiceSpec{"en-us+f3", 62, 185},
                                VoiceSpec{"en-us+m3", 52, 175}, VoiceSpec{"en-us+f2", 70, 170}};
  int sample_rate_hz = 48000;
  double speech_level_dbfs = -30.0;  // each dry track's active speech level
  double crosstalk_db = -12.0;       // g, the range −30…−6 dB
  double delay_min_ms = 2.0;         // d_k drawn per mic in [min, max]; equal for a fixed delay
  double delay_max_ms = 6.0;
  double mic_mismatch_db = 6.0;      // G_k drawn in ±mismatch/2, so |G_0 − G_1| ≤ mismatch
  double snr_db = 20.0;              // own voice's active level in the mic over the noise RMS
  NoiseColour noise = NoiseColour::Pink;
  LineSet lines = LineSet::small_talk;
  double sentence_pause_min_s = 0.15;  // between sentences within a turn
  double sentence_pause_max_s = 0.45;
  SpeechLabelling labelling;
  std::string espeak_data_path;  // empty: the installed espeak-ng data
  // Told the fraction done (0…1) as the work goes (each turn spoken, then the mix); may be empty.
  std::function<void(double fraction)> on_progress;
};

struct RenderedTurn {
  int seat = 0;
  double start_s = 0.0;
  double end_s = 0.0;  // where its speech ends (the speech decides, not the plan)
  bool backchannel = false;
  std::string text;
};

struct ConversationAudio {
  AudioClip mix;                  // one channel per seat at sample_rate_hz: channel k is mic k (seat k)
  std::vector<AudioClip> dry;     // mono, each seat's voice alone at speech_level_dbfs
  VoiceActivity labels;           // read off the dry tracks; seats seat0, seat1, …
  VoiceActivity plan;             // the generated timeline the speech was fitted into
  std::vector<RenderedTurn> turns;  // in order of start
  std::vector<double> mic_gain_db;
  // [k][j]: the delay of seat j's voice into mic k, whole samples (0 for j = k).
  std::vector<std::vector<double>> crosstalk_delay_ms;
  std::vector<double> noise_dbfs;  // noise RMS in mic k
  double crosstalk_db = 0.0;
  double snr_db = 0.0;
};

// Throws std::invalid_argument for parameters out of range, SynthError when espeak-ng fails.
ConversationAudio make_conversation_audio(const ConversationAudioParams& params);

// Active speech level in dBFS, after ITU-T P.56 (method B) simplified to a gate on 10 ms frames:
// the mean power of the frames within 15.9 dB of that mean. −200 for a silent signal.
double active_speech_level_dbfs(std::span<const float> mono, int sample_rate_hz);

// Speech intervals of one dry (mono) track, as SpeechLabelling describes.
std::vector<Interval> label_speech(const AudioClip& dry, const SpeechLabelling& labelling);

struct ConversationSummary {
  double length_s = 0.0;
  std::vector<double> speech_share;  // labelled time of seat k / length
  double overlap_share = 0.0;        // time two or more are labelled / time any is
  int turns = 0;                         // not counting backchannels
  int turns_over_5s = 0;
  int overlapping_turn_changes = 0;      // a turn that starts before the other's turn ends
  int backchannels = 0;
};
ConversationSummary summarise(const ConversationAudio& audio);

}  // namespace mesen::speech
