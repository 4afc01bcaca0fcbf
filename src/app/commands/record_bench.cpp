// `mesen record-bench`: how fast the program is drawn, read back and recorded (issue 14's
// benchmark), and how fast the encoder alone takes frames. Figures only; the tests are elsewhere.
#include <chrono>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "cli/validators.hpp"
#include "commands/commands.hpp"
#include "mesen/broadcast/mp4_recorder.hpp"
#include "showrender/show_scene.hpp"
#include "studio/program.hpp"

namespace mesen::app {
namespace {

struct Args {
  std::vector<std::string> sizes;
  int frames = 60;
  std::string quality = "fast";
  bool software = false;
  bool console = false;
  std::string out_dir = std::filesystem::temp_directory_path().string();
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void run(const Args& a) {
  const std::optional<render::Quality> quality = render::parse_quality(a.quality);
  if (!quality) throw cli::UsageError("--quality '" + a.quality + "': expected full or fast");
  const std::vector<std::string> sizes = a.sizes.empty() ? std::vector<std::string>{"1280x720", "1920x1080"} : a.sizes;
  const ShowModels models = load_show_models(bundled_set_path(), bundled_avatar_paths());
  std::vector<net::SeatState> states(models.avatars.size());
  for (size_t k = 0; k < states.size(); ++k) states[k].seat = uint8_t(k);
  const std::unique_ptr<bool[]> speaking = std::make_unique<bool[]>(models.avatars.size());
  fmt::print("record-bench: the bundled set and both avatars, the director's first shot (two-shot), {} frames a case, "
             "x264 veryfast CRF 23 at 30 fps\n",
             a.frames);
  fmt::print("{:<12} {:>5} {:>14} {:>16}  {}\n", "size", "qual", "program fps", "encoder-only fps", "device");
  for (const std::string& text : sizes) {
    const PictureSize size = parse_picture_size(text, "--size");
    const std::filesystem::path file = std::filesystem::path(a.out_dir) / fmt::format("mesen_record_bench_{}.mp4", text);
    ProgramOptions options;
    options.size = size;
    options.quality = quality;
    options.record = RecordSpec{file};
    options.software_device = a.software;
    // Frames a second of the program drawn, read back and recorded (its first frame's setup out
    // of the timing); the describe() line for the device.
    std::string device;
    const auto time_program = [&](const ProgramOptions& o) {
      Program program(models, o, 48000);
      device = program.describe();
      std::vector<float> hop(1600, 0.0f);  // a 30th of a second of silence at 48 kHz
      program.tick(0.0, states, std::span<const bool>(speaking.get(), states.size()));
      const Clock::time_point start = Clock::now();
      for (int n = 1; n <= a.frames; ++n) {
        program.add_audio(hop, n / 30.0);
        program.tick(n / 30.0, states, std::span<const bool>(speaking.get(), states.size()));
      }
      program.finish((a.frames + 1) / 30.0);
      if (!program.last_error().empty()) throw std::runtime_error(program.last_error());
      return a.frames / seconds_since(start);
    };
    double console_fps = 0.0;
    if (a.console) {
      // The same, with the console drawn every frame: the program, eight previews, the panels.
      ProgramOptions with_console = options;
      with_console.console = true;
      with_console.console_every_s = 0.0;
      console_fps = time_program(with_console);
    }
    const double program_fps = time_program(options);
    // The encoder alone, on frames of the same size (a gradient, which x264 finds neither trivial nor noise).
    broadcast::RecordingOptions r;
    r.path = file;
    r.width_px = size.width_px;
    r.height_px = size.height_px;
    std::vector<uint8_t> rgba(size_t(size.width_px) * size.height_px * 4, 255);
    double encode_fps = 0.0;
    {
      broadcast::Mp4Recorder recorder(r);
      const Clock::time_point start = Clock::now();
      for (int n = 0; n < a.frames; ++n) {
        for (size_t i = 0; i < rgba.size(); i += 4) rgba[i] = uint8_t((i / 4 % size.width_px + size_t(n) * 4) & 0xff);
        recorder.add_video(rgba, uint64_t(n));
      }
      recorder.finish();
      encode_fps = a.frames / seconds_since(start);
    }
    std::filesystem::remove(file);
    const size_t on = device.find(" on ");
    fmt::print("{:<12} {:>5} {:>14.1f} {:>16.1f}  {}\n", text, a.quality, program_fps, encode_fps,
               on == std::string::npos ? device : device.substr(on + 4, device.find(';', on) - on - 4));
    if (a.console)
      fmt::print("{:<12} {:>5} {:>14.1f} {:>16}  with the console drawn every frame: {:.0f} ms a frame more\n", text, a.quality,
                 console_fps, "", 1000.0 / console_fps - 1000.0 / program_fps);
  }
  fmt::print("program fps: drawn, read back and encoded, every frame kept (the virtual clock's way); encoder-only: "
             "frames handed to the recorder, its thread converting and encoding them.\n");
}

}  // namespace

void add_record_bench_command(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("record-bench", "Frames per second of the program drawn, read back and recorded to MP4");
  cmd->add_option("--size", args->sizes, "a program size WIDTHxHEIGHT [px]; more than one allowed (default: 1280x720 1920x1080)");
  cmd->add_option("--frames", args->frames, "frames timed per case")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--quality", args->quality, "full or fast")->capture_default_str();
  cmd->add_flag("--software", args->software, "on the CPU (lavapipe) even where a GPU is found");
  cmd->add_flag("--console", args->console,
                "also with the operator console drawn every frame (a display is needed: xvfb-run), its cost per frame");
  cmd->add_option("--out-dir", args->out_dir, "where the scratch recordings go (removed after)")->capture_default_str();
  cli::examples(cmd, {"mesen record-bench --software --frames 30", "mesen record-bench --size 1920x1080 --quality full"});
  cmd->callback([args] { run(*args); });
}

}  // namespace mesen::app
