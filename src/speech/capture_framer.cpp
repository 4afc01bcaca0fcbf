// 10 ms frames at the show's rate from a device's samples; libsamplerate's streaming converter
// where the rates differ (its state carries across calls, so chunk boundaries leave no seams).
#include "mesen/speech/capture_framer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <samplerate.h>

namespace mesen::speech {

void CaptureFramer::ConverterDeleter::operator()(SRC_STATE_tag* state) const { src_delete(state); }

CaptureFramer::CaptureFramer(int input_rate_hz, int output_rate_hz)
    : input_rate_hz_(input_rate_hz), output_rate_hz_(output_rate_hz) {
  if (input_rate_hz <= 0 || output_rate_hz <= 0 || output_rate_hz % 100 != 0)
    throw std::invalid_argument("CaptureFramer: rates must be positive and the output rate a multiple of 100 Hz, not " +
                                std::to_string(input_rate_hz) + " → " + std::to_string(output_rate_hz) + " Hz");
  if (input_rate_hz != output_rate_hz) {
    int error = 0;
    // Medium quality: 97 dB SNR and 90% bandwidth (libsamplerate's documentation), more than speech
    // detection and lip sync can use, at a third of the best converter's cost.
    converter_.reset(src_new(SRC_SINC_MEDIUM_QUALITY, 1, &error));
    if (!converter_)
      throw std::runtime_error(std::string("libsamplerate: cannot make a converter: ") + src_strerror(error));
  }
}

CaptureFramer::~CaptureFramer() = default;
CaptureFramer::CaptureFramer(CaptureFramer&&) noexcept = default;
CaptureFramer& CaptureFramer::operator=(CaptureFramer&&) noexcept = default;

void CaptureFramer::push(std::span<const float> samples) {
  // Drop what was handed out once it is most of the buffer, so the buffer stays small.
  if (pending_begin_ > 4096 && pending_begin_ * 2 > pending_.size()) {
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(pending_begin_));
    pending_begin_ = 0;
  }
  if (!converter_) {
    pending_.insert(pending_.end(), samples.begin(), samples.end());
    return;
  }
  const double ratio = static_cast<double>(output_rate_hz_) / input_rate_hz_;
  std::size_t used = 0;
  while (used < samples.size()) {
    const std::size_t in = samples.size() - used;
    converted_.resize(static_cast<std::size_t>(std::ceil(static_cast<double>(in) * ratio)) + 64);
    SRC_DATA data{};
    data.data_in = samples.data() + used;
    data.input_frames = static_cast<long>(in);
    data.data_out = converted_.data();
    data.output_frames = static_cast<long>(converted_.size());
    data.src_ratio = ratio;
    data.end_of_input = 0;
    // The only failures are bad arguments, which this class never passes; a frame loop must not
    // throw, so a failure would drop this chunk rather than stop the show.
    if (src_process(converter_.get(), &data) != 0) return;
    pending_.insert(pending_.end(), converted_.begin(), converted_.begin() + data.output_frames_gen);
    used += static_cast<std::size_t>(data.input_frames_used);
    if (data.input_frames_used == 0 && data.output_frames_gen == 0) return;  // cannot progress
  }
}

bool CaptureFramer::pop(std::span<float> frame) {
  if (frame.size() != static_cast<std::size_t>(frame_samples()) || !has_frame()) return false;
  const auto begin = pending_.begin() + static_cast<std::ptrdiff_t>(pending_begin_);
  std::copy(begin, begin + frame_samples(), frame.begin());
  pending_begin_ += frame.size();
  return true;
}

}  // namespace mesen::speech
