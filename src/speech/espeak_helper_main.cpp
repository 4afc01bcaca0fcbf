// mesen-espeak: one utterance of libespeak-ng in a process of its own, for synthesize()
// (synth.hpp says why a process). Arguments: voice pitch rate data_path text ("-" for the
// installed data). Answers on stdout: a status byte, then a message, or the rate, the samples
// and the word onsets (ms), in native byte order (synth.cpp reads them).
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>
#include <fmt/format.h>

namespace {

enum : std::uint8_t { kOk = 0, kFailed = 1 };

struct Collected {
  std::vector<short> samples;
  std::vector<int> word_ms;
};
Collected collected;  // espeak's callback has no user pointer; this process speaks once

int collect_samples(short* wav, int count, espeak_EVENT* events) {
  if (wav != nullptr && count > 0) collected.samples.insert(collected.samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e)
    if (e->type == espeakEVENT_WORD) collected.word_ms.push_back(e->audio_position);
  return 0;  // continue
}

std::string status_text(espeak_ng_STATUS status) {
  char buffer[512] = {};
  espeak_ng_GetStatusCodeMessage(status, buffer, sizeof buffer);
  return buffer;
}

void bytes(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(STDOUT_FILENO, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);  // the caller went away; nobody to tell
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}
template <typename T>
void put(const T& value) { bytes(&value, sizeof value); }

[[noreturn]] void fail(const std::string& text) {
  put(kFailed);
  put(static_cast<std::uint32_t>(text.size()));
  bytes(text.data(), text.size());
  _exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) fail("mesen-espeak: expected voice pitch rate data_path text");
  const std::string voice = argv[1], data_path = std::string(argv[4]) == "-" ? std::string() : argv[4], text = argv[5];
  const int pitch = std::atoi(argv[2]), rate_wpm = std::atoi(argv[3]);
  espeak_ng_InitializePath(data_path.empty() ? nullptr : data_path.c_str());
  espeak_ng_ERROR_CONTEXT context = nullptr;
  espeak_ng_STATUS status = espeak_ng_Initialize(&context);
  if (status == ENS_OK) status = espeak_ng_InitializeOutput(ENOUTPUT_MODE_SYNCHRONOUS, 0, nullptr);
  if (status != ENS_OK) {
    const std::string where = data_path.empty() ? "" : fmt::format(" in '{}'", data_path);
    fail(fmt::format("espeak-ng data{}: cannot load it ({}); install the espeak-ng-data package or point "
                     "ESPEAK_DATA_PATH at the folder holding espeak-ng-data",
                     where, status_text(status)));
  }
  status = espeak_ng_SetVoiceByName(voice.c_str());
  if (status != ENS_OK)
    fail(fmt::format("espeak-ng voice '{}': {} (`espeak-ng --voices=en` lists the voices; a variant is written as in "
                     "'en-us+f3')",
                     voice, status_text(status)));
  espeak_ng_SetParameter(espeakPITCH, pitch, 0);
  espeak_ng_SetParameter(espeakRATE, rate_wpm, 0);
  espeak_SetSynthCallback(collect_samples);
  std::srand(1);  // espeak-ng 1.51 draws its breath noise from rand()
  status = espeak_ng_Synthesize(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  if (status == ENS_OK) status = espeak_ng_Synchronize();
  if (status != ENS_OK) fail(fmt::format("espeak-ng voice '{}': synthesis failed ({})", voice, status_text(status)));
  put(kOk);
  put(static_cast<std::int32_t>(espeak_ng_GetSampleRate()));
  put(static_cast<std::uint32_t>(collected.samples.size()));
  bytes(collected.samples.data(), collected.samples.size() * sizeof(short));
  put(static_cast<std::uint32_t>(collected.word_ms.size()));
  bytes(collected.word_ms.data(), collected.word_ms.size() * sizeof(int));
  _exit(0);  // no destructors, atexit handlers or leak checks of espeak's globals
}
