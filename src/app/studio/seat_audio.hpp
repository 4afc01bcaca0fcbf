// Where each seat's mic comes from: by default channel k of the show's conversation file, or of
// its audio interface (--mics); the show file may give a seat its own: a channel of a file of its
// own, or a channel of an interface (the same device for several seats shares one stream).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mesen/speech/audio_clip.hpp"
#include "mesen/speech/capture.hpp"

namespace mesen::app {

struct SeatAudio {
  // participant: the seat's performer's mic, measured at their PC and sent with its tracking.
  enum class Source { file, interface, participant } source = Source::file;
  std::string file;                          // file: the audio file (absolute, or relative to the cwd)
  std::optional<speech::CaptureDevice> device;  // interface
  int channel = 0;                           // the file's or the device's channel, from 0
};

// The show's audio from files, a channel a seat: seat k takes its own file's channel where it has
// one (own[k], a file source), else channel k of the conversation file. Seats that hear an
// interface instead (own[k] an interface source) are silent in it. Every file at the first file's
// rate (others resampled), as long as the longest. Throws cli::UsageError naming a file that
// cannot be read or lacks the channel asked of it.
speech::AudioClip seats_audio_from_files(const std::string& conversation, const std::vector<std::optional<SeatAudio>>& own);

// The capture a show hears live: seat k from its own interface where it has one, else channel k of
// `all` (the show's interface, if any); capture_seat[k] is seat k's index in the capture's seats,
// or −1 for a seat heard from a file.
struct LiveMics {
  speech::CaptureConfig config;
  std::vector<int> capture_seat;
};
LiveMics live_mics(const std::optional<speech::CaptureDevice>& all, const std::vector<std::optional<SeatAudio>>& own);

}  // namespace mesen::app
