#include <stdexcept>
#include <string>

#include "mesen/speech/mic_frame.hpp"

namespace mesen::speech {

MicAnalyser::MicAnalyser(int sample_rate_hz) : power_(sample_rate_hz), vowel_(sample_rate_hz) {}

MicFrame MicAnalyser::push(std::span<const float> hop) {
  if (hop.size() != size_t(hop_samples()))
    throw std::invalid_argument("MicAnalyser::push: a hop of " + std::to_string(hop.size()) + " samples, not the " +
                                std::to_string(hop_samples()) + " of one 10 ms frame");
  MicFrame frame;
  frame.power = power_.push(hop);
  frame.high_power = power_.high_band();
  vowel_.push(hop);
  frame.vowel = vowel_.vowel();
  return frame;
}

}  // namespace mesen::speech
