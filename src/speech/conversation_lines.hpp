// What the generated talkers say: English sentences and backchannels written for this project,
// varied in length (a few words to a long clause) so turns of 1–20 s can be filled.
#pragma once

#include <span>
#include <string_view>

#include "mesen/speech/conversation_audio.hpp"

namespace mesen::speech::lines {

std::span<const std::string_view> sentences(LineSet set = LineSet::small_talk);
std::span<const std::string_view> backchannels();

}  // namespace mesen::speech::lines
