// Reading and writing audio files (WAV, FLAC, anything libsndfile reads) and resampling
// (libsamplerate). Errors name the file and what is wrong.
#pragma once

#include <stdexcept>
#include <string>

#include "mesen/speech/audio_clip.hpp"

namespace mesen::speech {

struct AudioFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the whole file. Throws AudioFileError for a missing, unreadable, empty or corrupt
// file, or one whose samples are not finite.
AudioClip read_audio_file(const std::string& path);

enum class AudioFormat { Wav16, Flac16, WavFloat };
void write_audio_file(const std::string& path, const AudioClip& clip, AudioFormat format);

// Converts to another rate (libsamplerate's best sinc converter). Same rate: a copy.
AudioClip resample(const AudioClip& clip, int sample_rate_hz);

}  // namespace mesen::speech
