// Finding a seat's device: PortAudio's list, matching the configuration's name or index against
// it (with messages that say what to do), and noticing when the machine's devices may have changed.
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

#include "capture_portaudio.hpp"
#include "mesen/speech/capture.hpp"

namespace mesen::speech {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string quoted_names(const std::vector<const InputDeviceInfo*>& devices) {
  std::string out;
  for (const InputDeviceInfo* d : devices) out += fmt::format("{}#{} '{}'", out.empty() ? "" : ", ", d->index, d->name);
  return out;
}

}  // namespace

CaptureDevice CaptureDevice::from_text(const std::string& text) {
  const bool index = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  return index ? at_index(std::stoi(text)) : named(text);
}

std::string CaptureDevice::describe() const {
  return index >= 0 ? fmt::format("#{}", index) : fmt::format("'{}'", name);
}

std::vector<InputDeviceInfo> list_input_devices() {
  const detail::PortAudioSession session;
  if (!session.ok())
    throw CaptureError(fmt::format("PortAudio could not start ({}); is the sound system (ALSA) usable here?",
                                   session.error()));
  return session.input_devices();
}

DeviceMatch find_input_device(const std::vector<InputDeviceInfo>& devices, const CaptureDevice& wanted,
                              int channels_needed) {
  const std::string listed = fmt::format("`mesen audio-devices` lists the {} input device{} here", devices.size(),
                                         devices.size() == 1 ? "" : "s");
  const InputDeviceInfo* found = nullptr;
  if (wanted.index >= 0) {
    const auto it = std::find_if(devices.begin(), devices.end(), [&](const auto& d) { return d.index == wanted.index; });
    if (it == devices.end())
      return {std::nullopt, fmt::format("input device {}: there is no input device with that index; plug it in, or "
                                        "name another ({})", wanted.describe(), listed)};
    found = &*it;
  } else {
    const std::string name = lower(wanted.name);
    std::vector<const InputDeviceInfo*> exact, partial;
    for (const InputDeviceInfo& d : devices) {
      const std::string candidate = lower(d.name);
      if (candidate == name) exact.push_back(&d);
      else if (!name.empty() && candidate.find(name) != std::string::npos) partial.push_back(&d);
    }
    const std::vector<const InputDeviceInfo*>& matches = exact.empty() ? partial : exact;
    if (matches.empty())
      return {std::nullopt, fmt::format("input device {}: not found; plug it in, or correct the name ({})",
                                        wanted.describe(), listed)};
    if (matches.size() > 1)
      return {std::nullopt,
              fmt::format("input device {}: the name fits {} devices ({}); give more of the name, or the index",
                          wanted.describe(), matches.size(), quoted_names(matches)),
              true};
    found = matches.front();
  }
  if (found->max_input_channels < channels_needed)
    return {std::nullopt,
            fmt::format("input device '{}': it has {} input channel{}, and channel {} (counting from 0) is asked for; "
                        "use a channel it has, or another device",
                        found->name, found->max_input_channels, found->max_input_channels == 1 ? "" : "s",
                        channels_needed - 1),
            true};
  return {*found, {}, true};
}

namespace detail {

std::string device_fingerprint() {
  std::string print;
  std::error_code error;
  // A sound card coming or going adds or removes its nodes here (pcmC1D0c: card 1, device 0, capture).
  std::vector<std::string> nodes;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/snd", error))
    nodes.push_back(entry.path().filename().string());
  std::sort(nodes.begin(), nodes.end());
  for (const std::string& n : nodes) print += n + ';';
  // ALSA's configuration (where plugin devices are defined): the files alsa-lib itself reads.
  std::vector<std::string> files;
  const char* config_path = std::getenv("ALSA_CONFIG_PATH");
  std::string_view paths = config_path && *config_path ? config_path : "/usr/share/alsa/alsa.conf";
  while (!paths.empty()) {
    const std::size_t colon = paths.find(':');
    files.emplace_back(paths.substr(0, colon));
    paths = colon == std::string_view::npos ? std::string_view() : paths.substr(colon + 1);
  }
  files.push_back("/etc/asound.conf");
  if (const char* home = std::getenv("HOME")) {
    files.push_back(std::string(home) + "/.asoundrc");
    files.push_back(std::string(home) + "/.config/alsa/asoundrc");
  }
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME")) files.push_back(std::string(xdg) + "/alsa/asoundrc");
  for (const auto& entry : std::filesystem::directory_iterator("/etc/alsa/conf.d", error))
    files.push_back(entry.path().string());
  for (const std::string& f : files) {
    struct stat s {};
    if (::stat(f.c_str(), &s) == 0)
      print += fmt::format("{}:{}:{}.{}:{};", f, s.st_ino, s.st_mtim.tv_sec, s.st_mtim.tv_nsec, s.st_size);
  }
  return print;
}

}  // namespace detail
}  // namespace mesen::speech
