#include "demo/demo_conversation.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "mesen/speech/audio_file.hpp"
#include "mesen/speech/conversation_audio.hpp"
#include "mesen/speech/rttm.hpp"

namespace mesen::app {

std::filesystem::path make_demo_conversation(int seats, double seconds, std::uint64_t seed, const std::filesystem::path& out) {
  speech::ConversationAudioParams params;
  params.shape.seats = seats;
  // A little longer than the show, so the studio never runs out of audio at its last tick.
  params.shape.length_s = std::max(seconds, 1.0) + 1.0;
  params.shape.seed = seed;
  const speech::ConversationAudio audio = speech::make_conversation_audio(params);
  const std::filesystem::path audio_path = out / "conversation.flac";
  speech::write_audio_file(audio_path.string(), audio.mix, speech::AudioFormat::Flac16);
  const std::filesystem::path labels_path = out / "conversation.rttm";
  std::ofstream labels(labels_path);
  speech::write_rttm(labels, audio.labels, "conversation");
  if (!labels.flush()) throw std::runtime_error(fmt::format("{}: cannot write the labels", labels_path.string()));
  return audio_path;
}

}  // namespace mesen::app
