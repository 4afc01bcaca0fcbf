// libespeak-ng behind synthesize(): one child process per utterance (see the header for why),
// which initialises espeak-ng, speaks into a callback and writes the result to a pipe.
#include "mesen/speech/synth.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>
#include <fmt/format.h>

namespace mesen::speech {
namespace {

// What the child sends back: a status byte, then either a message or the rate, the samples and
// the word onsets (ms). Native byte order: both ends are the same program.
enum : std::uint8_t { kOk = 0, kFailed = 1 };

struct Collected {
  std::vector<short> samples;
  std::vector<int> word_ms;
};
Collected* g_collected = nullptr;  // the child's only caller of the callback is espeak, in-thread

int collect_samples(short* wav, int count, espeak_EVENT* events) {
  if (wav != nullptr && count > 0) g_collected->samples.insert(g_collected->samples.end(), wav, wav + count);
  for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e)
    if (e->type == espeakEVENT_WORD) g_collected->word_ms.push_back(e->audio_position);
  return 0;  // continue
}

std::string status_text(espeak_ng_STATUS status) {
  char buffer[512] = {};
  espeak_ng_GetStatusCodeMessage(status, buffer, sizeof buffer);
  return buffer;
}

class Writer {
 public:
  explicit Writer(int fd) : fd_(fd) {}
  template <typename T>
  void put(const T& value) { bytes(&value, sizeof value); }
  void bytes(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
      const ssize_t n = ::write(fd_, p, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(3);  // the parent went away; nobody to tell
      p += n;
      size -= static_cast<std::size_t>(n);
    }
  }
  void message(std::uint8_t status, const std::string& text) {
    put(status);
    put(static_cast<std::uint32_t>(text.size()));
    bytes(text.data(), text.size());
  }

 private:
  int fd_;
};

// Runs in the child; never returns.
[[noreturn]] void speak_in_child(int fd, const VoiceSpec& voice, const std::string& text,
                                 const std::string& data_path) {
  Writer out(fd);
  espeak_ng_InitializePath(data_path.empty() ? nullptr : data_path.c_str());
  espeak_ng_ERROR_CONTEXT context = nullptr;
  espeak_ng_STATUS status = espeak_ng_Initialize(&context);
  if (status == ENS_OK) status = espeak_ng_InitializeOutput(ENOUTPUT_MODE_SYNCHRONOUS, 0, nullptr);
  if (status != ENS_OK) {
    const std::string where = data_path.empty() ? "" : fmt::format(" in '{}'", data_path);
    out.message(kFailed, fmt::format("espeak-ng data{}: cannot load it ({}); install the espeak-ng-data package "
                                     "or point ESPEAK_DATA_PATH at the folder holding espeak-ng-data",
                                     where, status_text(status)));
    _exit(0);
  }
  status = espeak_ng_SetVoiceByName(voice.name.c_str());
  if (status != ENS_OK) {
    out.message(kFailed, fmt::format("espeak-ng voice '{}': {} (`espeak-ng --voices=en` lists the voices; "
                                     "a variant is written as in 'en-us+f3')",
                                     voice.name, status_text(status)));
    _exit(0);
  }
  espeak_ng_SetParameter(espeakPITCH, voice.pitch, 0);
  espeak_ng_SetParameter(espeakRATE, voice.rate_wpm, 0);
  Collected collected;
  g_collected = &collected;
  espeak_SetSynthCallback(collect_samples);
  std::srand(1);  // espeak-ng 1.51 draws its breath noise from rand()
  status = espeak_ng_Synthesize(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr,
                                nullptr);
  if (status == ENS_OK) status = espeak_ng_Synchronize();
  if (status != ENS_OK) {
    out.message(kFailed, fmt::format("espeak-ng voice '{}': synthesis failed ({})", voice.name, status_text(status)));
    _exit(0);
  }
  out.put(kOk);
  out.put(static_cast<std::int32_t>(espeak_ng_GetSampleRate()));
  out.put(static_cast<std::uint32_t>(collected.samples.size()));
  out.bytes(collected.samples.data(), collected.samples.size() * sizeof(short));
  out.put(static_cast<std::uint32_t>(collected.word_ms.size()));
  out.bytes(collected.word_ms.data(), collected.word_ms.size() * sizeof(int));
  _exit(0);  // no destructors, atexit handlers or leak checks of espeak's globals
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& voice) : bytes_(bytes), voice_(voice) {}
  template <typename T>
  T get() {
    T value{};
    copy(&value, sizeof value);
    return value;
  }
  void copy(void* to, std::size_t size) {
    if (size > bytes_.size() - at_)
      throw SynthError(fmt::format("espeak-ng voice '{}': the synthesis process sent a truncated answer", voice_));
    std::memcpy(to, bytes_.data() + at_, size);
    at_ += size;
  }

 private:
  const std::string& bytes_;
  const std::string& voice_;
  std::size_t at_ = 0;
};

std::string read_all(int fd) {
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  return bytes;
}

}  // namespace

Utterance synthesize(const VoiceSpec& voice, const std::string& text, const std::string& data_path) {
  if (voice.pitch < 0 || voice.pitch > 100)
    throw SynthError(fmt::format("espeak-ng voice '{}': pitch {} is outside 0–100", voice.name, voice.pitch));
  if (voice.rate_wpm < espeakRATE_MINIMUM || voice.rate_wpm > espeakRATE_MAXIMUM)
    throw SynthError(fmt::format("espeak-ng voice '{}': rate {} words/min is outside {}–{}", voice.name,
                                 voice.rate_wpm, espeakRATE_MINIMUM, espeakRATE_MAXIMUM));
  if (text.find_first_not_of(" \t\n") == std::string::npos)
    throw SynthError(fmt::format("espeak-ng voice '{}': nothing to say (empty text)", voice.name));

  // espeak-ng falls back to its installed data when the folder it is given lacks it; a caller
  // who names a folder means that one.
  namespace fs = std::filesystem;
  if (!data_path.empty() && !fs::exists(fs::path(data_path) / "phontab") &&
      !fs::exists(fs::path(data_path) / "espeak-ng-data" / "phontab"))
    throw SynthError(fmt::format("espeak-ng data in '{}': no phontab there or in its espeak-ng-data folder; "
                                 "name the espeak-ng-data folder or the folder holding it",
                                 data_path));

  int fds[2];
  if (::pipe(fds) != 0)
    throw SynthError(fmt::format("espeak-ng: cannot make a pipe to the synthesis process ({})", std::strerror(errno)));
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw SynthError(fmt::format("espeak-ng: cannot start the synthesis process ({})", std::strerror(error)));
  }
  if (child == 0) {
    ::close(fds[0]);
    speak_in_child(fds[1], voice, text, data_path);
  }
  ::close(fds[1]);
  const std::string bytes = read_all(fds[0]);
  ::close(fds[0]);
  int wait_status = 0;
  while (::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(wait_status))
    throw SynthError(fmt::format("espeak-ng voice '{}': the synthesis process died (signal {})", voice.name,
                                 WTERMSIG(wait_status)));
  if (bytes.empty())
    throw SynthError(fmt::format("espeak-ng voice '{}': the synthesis process exited (status {}) without an answer",
                                 voice.name, WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1));

  Reader in(bytes, voice.name);
  if (in.get<std::uint8_t>() != kOk) {
    std::string message(in.get<std::uint32_t>(), '\0');
    in.copy(message.data(), message.size());
    throw SynthError(message);
  }
  Utterance utterance;
  utterance.audio.sample_rate_hz = in.get<std::int32_t>();
  utterance.audio.channels = 1;
  std::vector<short> samples(in.get<std::uint32_t>());
  in.copy(samples.data(), samples.size() * sizeof(short));
  std::vector<int> word_ms(in.get<std::uint32_t>());
  in.copy(word_ms.data(), word_ms.size() * sizeof(int));
  if (utterance.audio.sample_rate_hz <= 0)
    throw SynthError(fmt::format("espeak-ng voice '{}': it reported a sample rate of {} Hz", voice.name,
                                 utterance.audio.sample_rate_hz));
  utterance.audio.samples.reserve(samples.size());
  for (const short s : samples) utterance.audio.samples.push_back(static_cast<float>(s) / 32768.0f);
  for (const int ms : word_ms) utterance.word_starts_s.push_back(ms / 1000.0);
  return utterance;
}

}  // namespace mesen::speech
