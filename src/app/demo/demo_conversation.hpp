// The demo's audio for a show of more than two seats: the bundled conversation has two mics, so
// a conversation with a mic per seat is made for the show's length (the same espeak-ng voices and
// mix as `mesen make-conversation --seats N`) and written beside the demo's other output.
#pragma once

#include <cstdint>
#include <filesystem>

namespace mesen::app {

// Writes OUT/conversation.flac (a channel per seat, 48 kHz) and OUT/conversation.rttm (its labels)
// and returns the audio's path. Throws std::runtime_error naming the file it could not write.
std::filesystem::path make_demo_conversation(int seats, double seconds, std::uint64_t seed, const std::filesystem::path& out);

}  // namespace mesen::app
