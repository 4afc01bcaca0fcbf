// The PortAudio side of capture, private to mesen_speech: one owner for Pa_Initialize/Pa_Terminate
// and one for each stream, and the callback that deals a device's channels out to the seats' rings.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesen/speech/capture.hpp"
#include "mesen/speech/capture_ring.hpp"

namespace mesen::speech::detail {

// Pa_Initialize in the constructor, Pa_Terminate in the destructor. PortAudio lists devices only
// when it starts, so a new session is how the capture sees a device that was plugged in since.
// ALSA's and JACK's own stderr chatter (every probe of an absent card or server) is silenced for
// the process: the errors that matter come back through PortAudio's results.
class PortAudioSession {
 public:
  PortAudioSession();
  ~PortAudioSession();
  PortAudioSession(const PortAudioSession&) = delete;
  PortAudioSession& operator=(const PortAudioSession&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }  // why PortAudio did not start
  std::vector<InputDeviceInfo> input_devices() const;
  // Empty when the device can capture `channels` 16-bit channels at rate_hz, else PortAudio's
  // reason. Quiet, where a failing Pa_OpenStream prints PortAudio's debug trace to stderr.
  std::string check_format(int device_index, int channels, int rate_hz) const;

 private:
  std::string error_;
};

// Where one channel of a stream goes.
struct StreamRoute {
  SampleRing* ring = nullptr;  // owned by the capture, which closes the stream first
  int channel = 0;
};

// What the callback thread shares with the capture: set up before the stream starts, then only
// the counters change.
struct StreamContext {
  int channels = 0;
  std::vector<StreamRoute> routes;
  std::vector<float> scratch;  // one route's samples of one callback
  std::atomic<std::uint64_t> frames{0};  // delivered by PortAudio
  std::vector<std::atomic<std::uint64_t>> dropped;  // per route: samples its full ring refused
};

struct StreamOpening;

// One open, started input stream of 16-bit samples: 16 bits is the format every capture device
// and ALSA plugin offers without conversion, and holds 96 dB, more than a voice at a mic needs.
// The destructor aborts and closes it; that blocks if the driver hangs inside a read, since
// PortAudio's thread cannot be cancelled there.
class InputStream {
 public:
  // Opens and starts.
  static StreamOpening open(const PortAudioSession& session, int device_index, int channels, int rate_hz,
                            std::vector<StreamRoute> routes);
  ~InputStream();
  InputStream(InputStream&& other) noexcept;
  InputStream& operator=(InputStream&& other) noexcept;
  InputStream(const InputStream&) = delete;
  InputStream& operator=(const InputStream&) = delete;

  // False once the callback thread has ended (a device error stops it).
  bool active() const;
  std::uint64_t frames_delivered() const { return context_->frames.load(std::memory_order_acquire); }
  std::uint64_t dropped(std::size_t route) const { return context_->dropped[route].load(std::memory_order_relaxed); }

 private:
  InputStream(void* stream, std::unique_ptr<StreamContext> context);
  void close();
  void* stream_ = nullptr;  // PaStream
  std::unique_ptr<StreamContext> context_;  // the callback's; outlives the stream
};

// InputStream::open's answer: the stream, or PortAudio's reason (and whether it was the rate).
struct StreamOpening {
  std::optional<InputStream> stream;
  std::string error;
  bool rate_refused = false;
};

// Changes when what PortAudio would list may have changed: the sound devices under /dev/snd and
// ALSA's configuration files. Cheap to compute, unlike a new PortAudio session.
std::string device_fingerprint();

}  // namespace mesen::speech::detail
