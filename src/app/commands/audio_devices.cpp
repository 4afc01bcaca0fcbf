// `mesen audio-devices`: the input devices PortAudio sees, with the index and name a capture
// configuration uses to pick each seat's microphone.
#include <fmt/format.h>

#include "cli/examples.hpp"
#include "commands/commands.hpp"
#include "mesen/speech/capture.hpp"

namespace mesen::app {

void add_audio_devices_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "audio-devices", "List the audio input devices (index, name, host API, input channels, default rate)");
  cli::examples(cmd, {"mesen audio-devices"});
  cmd->callback([] {
    const std::vector<speech::InputDeviceInfo> devices = speech::list_input_devices();
    if (devices.empty()) {
      fmt::print("No audio input devices found: PortAudio lists none on this machine (no sound card, or none that "
                 "ALSA, JACK or OSS can open). Plug in a microphone or an audio interface and run this again.\n");
      return;
    }
    fmt::print("{:>5}  {:>8}  {:>12}  {:<28}  {}\n", "index", "channels", "default rate", "host API", "name");
    for (const speech::InputDeviceInfo& d : devices)
      fmt::print("{:>5}  {:>8}  {:>9.0f} Hz  {:<28}  {}\n", d.index, d.max_input_channels, d.default_rate_hz,
                 d.host_api, d.name);
    fmt::print("{} input device{}. A capture configuration names a device by index or by part of its name.\n",
               devices.size(), devices.size() == 1 ? "" : "s");
  });
}

}  // namespace mesen::app
