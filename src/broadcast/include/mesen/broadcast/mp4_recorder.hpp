// The program recorded to an MP4 file: H.264 (libx264 through FFmpeg's libavcodec, preset and CRF
// as OBS has them) with the studio's mixed microphones as AAC. Frames are copied into a fixed
// pool and encoded on a thread of the recorder's own, so the show's loop never waits on the
// encoder unless it asks to (the virtual clock, where every frame must go in). The file is
// fragmented (a fragment a second), so whatever stops the recording — Ctrl-C, a crash of the
// encoder, a full disk — leaves it playable up to the last fragment written.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace mesen::broadcast {

struct RecordingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RecordingOptions {
  std::filesystem::path path;
  uint32_t width_px = 1920, height_px = 1080;  // even
  int fps = 30;
  int crf = 23;                      // x264's constant rate factor, 0 … 51 (lower: better)
  std::string preset = "veryfast";   // x264's speed preset
  int audio_rate_hz = 0;             // mono audio at this rate; 0: no audio stream
  bool drop_when_busy = false;       // the real clock: a frame the encoder cannot take is dropped
  uint32_t queue_frames = 8;         // frames waiting for the encoder at most
};

// Throws RecordingError naming what is wrong (a size that is not even, a frame rate or CRF out of
// range, an unknown preset is found when the encoder opens).
void check_recording_options(const RecordingOptions& options);

class Mp4Recorder {
 public:
  // Opens the file and the encoders (setup). Throws RecordingError naming the file and what failed.
  explicit Mp4Recorder(RecordingOptions options);
  ~Mp4Recorder();  // finish()
  Mp4Recorder(const Mp4Recorder&) = delete;
  Mp4Recorder& operator=(const Mp4Recorder&) = delete;

  // The program's frame `index` (shown at index / fps): width × height × 4 bytes of RGBA, top row
  // first. Copied; encoded later. False when it was not taken: the queue is full on the real
  // clock, or the encoder has stopped (error()). On the virtual clock a full queue is waited for,
  // 30 s at most. Never throws.
  bool add_video(std::span<const uint8_t> rgba, uint64_t index);
  // Mono samples at audio_rate_hz following those before (the first at time 0). Never throws.
  void add_audio(std::span<const float> samples);

  // Encodes what is queued and closes the file. Idempotent. Returns error() (empty: all well).
  std::string finish();

  struct Stats {
    uint64_t frames_encoded = 0, frames_dropped = 0, audio_samples = 0;
    uint64_t bytes = 0;  // the file's size so far
  };
  Stats stats() const;
  std::string error() const;
  const RecordingOptions& options() const { return options_; }

 private:
  struct Codecs;
  struct Queued {
    uint32_t buffer;
    uint64_t index;
  };
  void encode_loop();
  void fail(const std::string& what);

  RecordingOptions options_;
  std::unique_ptr<Codecs> codecs_;
  mutable std::mutex mutex_;
  std::condition_variable work_, room_;
  std::vector<std::vector<uint8_t>> buffers_;
  std::vector<uint32_t> free_;
  std::vector<Queued> queue_;  // in order of arrival
  std::vector<float> audio_in_;
  bool stopping_ = false, stopped_ = false, finished_ = false;
  std::string error_;
  Stats stats_;
  std::thread thread_;
};

}  // namespace mesen::broadcast
