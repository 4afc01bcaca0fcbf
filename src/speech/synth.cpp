// libespeak-ng behind synthesize(): one helper process per utterance (see the header for why),
// mesen-espeak, which initialises espeak-ng, speaks into a callback and writes the result to a pipe.
#include "mesen/speech/synth.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <espeak-ng/speak_lib.h>  // the rate limits only: the helper does the speaking
#include <fmt/format.h>

extern char** environ;

namespace mesen::speech {
namespace {

// The helper's answer (espeak_helper_main.cpp): a status byte, then a message or the audio.
enum : std::uint8_t { kOk = 0, kFailed = 1 };

// mesen-espeak: MESEN_ESPEAK_HELPER, else lib/mesen/mesen-espeak in the nearest folder above the
// running program that has one (PREFIX/bin/mesen → PREFIX/lib/mesen; build/… → build/lib/mesen).
std::filesystem::path helper_path() {
  if (const char* named = std::getenv("MESEN_ESPEAK_HELPER"); named != nullptr && named[0] != '\0') return named;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (std::filesystem::path at = exe.parent_path(); !ec && !at.empty(); at = at.parent_path()) {
    if (std::filesystem::exists(at / "lib" / "mesen" / "mesen-espeak", ec)) return at / "lib" / "mesen" / "mesen-espeak";
    if (at == at.root_path()) break;
  }
  return exe.parent_path() / "lib" / "mesen" / "mesen-espeak";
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

  // The helper is spawned (posix_spawn, safe in a program with threads, unlike fork then
  // espeak, malloc and fmt in the child), its answer read from a pipe.
  const std::string helper = helper_path().string();
  const std::string pitch = std::to_string(voice.pitch), rate = std::to_string(voice.rate_wpm);
  const std::string data = data_path.empty() ? "-" : data_path;
  std::vector<char*> argv = {const_cast<char*>(helper.c_str()), const_cast<char*>(voice.name.c_str()),
                             const_cast<char*>(pitch.c_str()), const_cast<char*>(rate.c_str()),
                             const_cast<char*>(data.c_str()), const_cast<char*>(text.c_str()), nullptr};
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw SynthError(fmt::format("espeak-ng: cannot make a pipe to the synthesis process ({})", std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  pid_t child = -1;
  const int spawned = posix_spawn(&child, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    throw SynthError(fmt::format("espeak-ng: cannot start the synthesis helper '{}' ({}); build the mesen_espeak target, "
                                 "or name it with MESEN_ESPEAK_HELPER",
                                 helper, std::strerror(spawned)));
  }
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
