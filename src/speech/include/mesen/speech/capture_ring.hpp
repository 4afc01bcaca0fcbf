// The hand-over between a capture callback and the show: one thread writes samples, another reads
// them, and neither ever waits for the other (no lock, no allocation after construction).
#pragma once

#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

namespace mesen::speech {

// Single producer, single consumer. When the consumer falls behind and the ring is full, write()
// keeps what fits and drops the newest samples: the audio thread is never held up by the show.
class SampleRing {
 public:
  explicit SampleRing(std::size_t capacity_samples);
  SampleRing(const SampleRing&) = delete;
  SampleRing& operator=(const SampleRing&) = delete;

  // Producer: copies as many of `samples` as fit; returns how many.
  std::size_t write(std::span<const float> samples);
  // Consumer: copies up to out.size() of the oldest samples; returns how many.
  std::size_t read(std::span<float> out);
  // Consumer: samples waiting.
  std::size_t available() const;
  std::size_t capacity() const { return buffer_.size(); }
  // Consumer, while no producer runs: forgets what is waiting.
  void clear();

 private:
  std::vector<float> buffer_;
  // Totals since construction; a sample's slot is its total modulo the capacity. Each counter has
  // one writer, and they sit on separate cache lines so the two threads do not fight over one.
  alignas(64) std::atomic<std::size_t> written_{0};
  alignas(64) std::atomic<std::size_t> read_{0};
};

}  // namespace mesen::speech
