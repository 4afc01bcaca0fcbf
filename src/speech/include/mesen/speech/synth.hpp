// Speech synthesis with libespeak-ng, for making labelled test conversations (not for the show:
// it blocks, and it starts a process). A voice is an espeak-ng name, optionally with a variant ("en-us",
// "en-us+f3"), plus base pitch and rate, so two seats sound like two people.
//
// libespeak-ng keeps its synthesis state in global variables: its pitch-flutter phase and wave
// generator carry over from one utterance to the next (the same text synthesized twice comes out
// a few samples apart), no call resets them, and it hangs if initialised again after
// espeak_ng_Terminate. So each utterance is synthesized in a short-lived child process that
// initialises espeak-ng once (synchronous output, a callback collecting the samples), speaks,
// and hands the samples back through a pipe: mesen-espeak (lib/mesen/mesen-espeak beside the
// program, or MESEN_ESPEAK_HELPER), started with posix_spawn, which is safe in a program with
// threads. That makes synthesize() a pure function of its arguments: deterministic wherever and in
// whatever order it is called, from any thread (it blocks: never from an audio callback).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "mesen/speech/audio_clip.hpp"

namespace mesen::speech {

struct SynthError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct VoiceSpec {
  std::string name = "en-us";  // espeak-ng voice, optionally "+variant" (`espeak-ng --voices=en`)
  int pitch = 50;              // espeak's base pitch, 0–100 (50 = the voice's own)
  int rate_wpm = 175;          // words per minute, 80–450
};

struct Utterance {
  AudioClip audio;                   // mono, at espeak-ng's rate (22050 Hz); resample() to 48 kHz
  std::vector<double> word_starts_s; // where each word begins in audio, in order
};

// Synthesizes UTF-8 text (plain text, no SSML) with no pause added at the end. data_path, when
// not empty, is the folder holding espeak-ng-data (default: the installed data, or
// $ESPEAK_DATA_PATH). Throws SynthError naming the voice or the data folder and what to do.
Utterance synthesize(const VoiceSpec& voice, const std::string& text, const std::string& data_path = {});

}  // namespace mesen::speech
