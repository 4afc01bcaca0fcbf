// Cuts a seat's captured audio (mono, at whatever rate its device runs) into the show's 10 ms
// frames at the configured rate, resampling with libsamplerate where the two rates differ.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

struct SRC_STATE_tag;  // libsamplerate's converter state (SRC_STATE)

namespace mesen::speech {

class CaptureFramer {
 public:
  // Throws std::invalid_argument unless both rates are positive and output_rate_hz is a multiple
  // of 100 (a 10 ms frame is a whole number of samples).
  CaptureFramer(int input_rate_hz, int output_rate_hz);
  ~CaptureFramer();
  CaptureFramer(CaptureFramer&&) noexcept;
  CaptureFramer& operator=(CaptureFramer&&) noexcept;

  // Samples at the input rate, oldest first. Equal rates pass samples through untouched.
  void push(std::span<const float> samples);
  bool has_frame() const { return pending_.size() - pending_begin_ >= static_cast<std::size_t>(frame_samples()); }
  // Copies the next frame into `frame` (frame_samples() values) and returns true; false (and
  // `frame` untouched) when a whole frame is not there yet or `frame` has the wrong size.
  bool pop(std::span<float> frame);

  int frame_samples() const { return output_rate_hz_ / 100; }
  int input_rate_hz() const { return input_rate_hz_; }
  int output_rate_hz() const { return output_rate_hz_; }
  bool resamples() const { return converter_ != nullptr; }

 private:
  struct ConverterDeleter {
    void operator()(SRC_STATE_tag* state) const;
  };
  int input_rate_hz_;
  int output_rate_hz_;
  std::unique_ptr<SRC_STATE_tag, ConverterDeleter> converter_;  // null when the rates are equal
  std::vector<float> pending_;  // output-rate samples not yet handed out, from pending_begin_
  std::size_t pending_begin_ = 0;
  std::vector<float> converted_;  // scratch for one libsamplerate call
};

}  // namespace mesen::speech
