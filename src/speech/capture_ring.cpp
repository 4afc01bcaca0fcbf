// The lock-free hand-over from PortAudio's callback thread to the show (see capture_ring.hpp).
#include "mesen/speech/capture_ring.hpp"

#include <algorithm>
#include <stdexcept>

namespace mesen::speech {

SampleRing::SampleRing(std::size_t capacity_samples) : buffer_(capacity_samples) {
  if (capacity_samples == 0) throw std::invalid_argument("SampleRing: capacity must be at least one sample");
}

std::size_t SampleRing::write(std::span<const float> samples) {
  const std::size_t written = written_.load(std::memory_order_relaxed);  // ours
  const std::size_t read = read_.load(std::memory_order_acquire);        // the slots it freed are ours again
  const std::size_t n = std::min(samples.size(), buffer_.size() - (written - read));
  const std::size_t at = written % buffer_.size();
  const std::size_t first = std::min(n, buffer_.size() - at);
  std::copy_n(samples.begin(), first, buffer_.begin() + static_cast<std::ptrdiff_t>(at));
  std::copy_n(samples.begin() + static_cast<std::ptrdiff_t>(first), n - first, buffer_.begin());
  written_.store(written + n, std::memory_order_release);  // publishes the samples
  return n;
}

std::size_t SampleRing::read(std::span<float> out) {
  const std::size_t read = read_.load(std::memory_order_relaxed);        // ours
  const std::size_t written = written_.load(std::memory_order_acquire);  // the samples it published
  const std::size_t n = std::min(out.size(), written - read);
  const std::size_t at = read % buffer_.size();
  const std::size_t first = std::min(n, buffer_.size() - at);
  std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(at), first, out.begin());
  std::copy_n(buffer_.begin(), n - first, out.begin() + static_cast<std::ptrdiff_t>(first));
  read_.store(read + n, std::memory_order_release);  // hands the slots back
  return n;
}

std::size_t SampleRing::available() const {
  return written_.load(std::memory_order_acquire) - read_.load(std::memory_order_relaxed);
}

void SampleRing::clear() { read_.store(written_.load(std::memory_order_acquire), std::memory_order_release); }

}  // namespace mesen::speech
