// RTTM (NIST Rich Transcription Time Marked) speech labels:
//   SPEAKER <file> <channel> <start s> <duration s> <NA> <NA> <name> <NA> <NA>
// Speakers named seat<k> map to seat k; other names map to seats in sorted order.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesen/speech/voice_activity.hpp"

namespace mesen::speech {

struct RttmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws RttmError naming the file, the line and what is wrong.
VoiceActivity read_rttm(const std::string& path);
VoiceActivity parse_rttm(std::istream& in, const std::string& name_for_errors);
// The file ids (second field) its SPEAKER lines name, in order of first use; none if unreadable.
std::vector<std::string> rttm_file_ids(const std::string& path);
void write_rttm(std::ostream& out, const VoiceActivity& activity, const std::string& file_id);

}  // namespace mesen::speech
