// Live microphones for the show's seats, through PortAudio, wired either way a studio is: one
// multi-channel interface (channel k → seat k) or one device per seat. The show reads 10 ms frames
// per seat without waiting; a device that is missing, refuses the rate or goes away mid-show
// leaves its seat silent with a message for the operator, and is opened again when it returns.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mesen::speech {

// Setup errors: a configuration that cannot work, or PortAudio that cannot start (for listing).
struct CaptureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An input device as PortAudio lists it (`mesen audio-devices`).
struct InputDeviceInfo {
  int index = -1;  // PortAudio's index: stays put while the machine's devices do
  std::string name;
  std::string host_api;  // "ALSA", "JACK Audio Connection Kit", "OSS"
  int max_input_channels = 0;
  double default_rate_hz = 0;
};

// The devices with at least one input channel. Throws CaptureError when PortAudio cannot start.
std::vector<InputDeviceInfo> list_input_devices();

// How the configuration names a device, and the rate to run it at.
struct CaptureDevice {
  std::string name;   // part of the device's name, any case (an exact name wins); used when index < 0
  int index = -1;     // PortAudio's index, as `mesen audio-devices` prints it
  int rate_hz = 0;    // 0: the capture's rate where the device supports it, else the device's default

  static CaptureDevice named(std::string name, int rate_hz = 0) { return {std::move(name), -1, rate_hz}; }
  static CaptureDevice at_index(int index, int rate_hz = 0) { return {{}, index, rate_hz}; }
  // As a user writes it (`--mics`, a show file's device): all digits is an index, else a name.
  static CaptureDevice from_text(const std::string& text);
  std::string describe() const;  // "'USB Mic'" or "#3"
  bool operator==(const CaptureDevice&) const = default;
};

// find_input_device's answer: the device, or why there is none (naming the device and the remedy).
struct DeviceMatch {
  std::optional<InputDeviceInfo> device;
  std::string error;
  bool listed = false;  // without a device: one fits the name or index, but not as asked (ambiguous, channels)
};
// Picks the device `wanted` names among `devices`, which must offer `channels_needed` inputs.
DeviceMatch find_input_device(const std::vector<InputDeviceInfo>& devices, const CaptureDevice& wanted,
                              int channels_needed);

struct SeatSource {
  CaptureDevice device;
  int channel = 0;  // the device's input channel, from 0
};

struct CaptureConfig {
  std::vector<SeatSource> seats;  // seat k captures seats[k]; seats naming the same device share one stream
  int rate_hz = 48000;            // rate of the frames read(): a multiple of 100 in 8000…192000
  double retry_interval_s = 2.0;  // how often a silent seat's device is tried again
  double stall_timeout_s = 1.0;   // a stream that delivers nothing this long is taken as gone
  double buffer_s = 1.0;          // audio that may wait per seat for read() before the newest is dropped

  // One multi-channel interface: channel k → seat k.
  static CaptureConfig one_device(CaptureDevice device, int seats);
  // One device per seat, channel 0 of each.
  static CaptureConfig device_per_seat(std::vector<CaptureDevice> devices);
};

enum class SeatState {
  Running,        // frames flow
  NoDevice,       // no device matches the configuration (not plugged in, wrong name or index)
  DeviceRefused,  // the device is there but would not open as asked (rate, channels, busy)
  DeviceLost,     // the stream stopped delivering (unplugged mid-show)
};
std::string_view to_string(SeatState state);

struct SeatStatus {
  SeatState state = SeatState::NoDevice;
  std::string device;            // the device's name once found, else how the configuration names it
  std::string message;           // when not Running: what is wrong and what to do
  int device_rate_hz = 0;        // while Running
  std::uint64_t dropped_samples = 0;  // lost because read() fell behind by more than buffer_s
  double retry_at_s = 0;         // when not Running: the next attempt
};

// Not thread-safe: construct, update() and read() from one thread (the show's speech thread).
// PortAudio's callback threads only write into per-seat rings. One per process: reconnecting a
// device that was not there at the start restarts PortAudio (the only way it lists new devices).
class AudioCapture {
 public:
  // Opens what it can. Throws CaptureError for a configuration that cannot work; devices that
  // cannot be opened are not errors but seat states, retried from now_s + retry_interval_s.
  AudioCapture(CaptureConfig config, double now_s);
  ~AudioCapture();
  AudioCapture(const AudioCapture&) = delete;
  AudioCapture& operator=(const AudioCapture&) = delete;

  // Watches the streams (stopped, stalled) and retries silent seats whose time has come. Call it
  // every show frame or so; it blocks only while it opens devices (a retry that is due).
  void update(double now_s);

  // The seat's next 10 ms frame (frame_samples() values at config().rate_hz) into `frame`: true;
  // false when no whole frame is waiting (the seat is silent this time, or its device is down).
  // Never blocks.
  bool read(int seat, std::span<float> frame);

  int seat_count() const;
  int frame_samples() const { return config_.rate_hz / 100; }
  const CaptureConfig& config() const { return config_; }
  const SeatStatus& status(int seat) const;

 private:
  struct Impl;
  CaptureConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mesen::speech
