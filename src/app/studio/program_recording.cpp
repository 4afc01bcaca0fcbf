// The program's recording: its takes (the console's R stops one and starts the next beside it)
// and the sound that goes into them.
#include <cmath>

#include <fmt/format.h>

#include "mesen/broadcast/mp4_recorder.hpp"
#include "mesen/render/frame_readback.hpp"
#include "mesen/render/renderer.hpp"
#include "studio/program.hpp"

namespace mesen::app {

std::filesystem::path Program::take_path(int take) const {
  // The first take is the file asked for; later ones beside it: show-2.mp4, show-3.mp4, …
  if (take <= 1) return options_.record->path;
  std::filesystem::path path = options_.record->path;
  const std::string extension = path.extension().string();
  return path.replace_filename(path.stem().string() + "-" + std::to_string(take) + extension);
}

std::string Program::take_summary() const {
  const broadcast::Mp4Recorder::Stats s = recorder_->stats();
  return fmt::format("recorded {}: {} frames at {} fps ({:.1f} s), {:.1f} MB, {} dropped", take_path(takes_).string(), s.frames_encoded,
                     options_.record->fps, double(recorded_until_) / options_.record->fps, double(s.bytes) / 1e6,
                     s.frames_dropped + readback_->dropped() + gpu_behind_);
}

void Program::toggle_recording(double time_s) {
  if (!options_.record) {
    fmt::print("console: R: nothing to record to (give --record FILE.mp4)\n");
    return;
  }
  if (recorder_) {
    // What is on its way back from the GPU for this take goes in first.
    if (renderer_->finish() == VK_SUCCESS) take_finished();
    const std::string said = recorder_->finish();
    if (!said.empty()) failed(said);
    taken_.push_back(take_summary());
    fmt::print("console: t={:.2f} s: {}\n", time_s, taken_.back());
    recorder_.reset();
    return;
  }
  recording_.path = take_path(takes_ + 1);
  try {
    recorder_ = std::make_unique<broadcast::Mp4Recorder>(recording_);
  } catch (const broadcast::RecordingError& e) {
    failed(e.what());
    fmt::print("console: t={:.2f} s: no recording: {}\n", time_s, e.what());
    return;
  }
  ++takes_;
  take_start_frame_ = next_video_ = uint64_t(std::ceil(time_s * options_.record->fps - 1e-6));
  recorded_until_ = 0;
  gpu_behind_ = 0;
  fmt::print("console: t={:.2f} s: recording to {}\n", time_s, recording_.path.string());
}

void Program::add_audio(std::span<const float> mono, double end_s) {
  if (!recorder_ || finished_) return;
  // A take started mid-show hears from its first frame's time on, not the hop's start.
  const double take_start_s = double(take_start_frame_) / options_.record->fps;
  const double start_s = end_s - double(mono.size()) / recording_.audio_rate_hz;
  if (end_s <= take_start_s) return;
  const size_t skip = start_s < take_start_s ? size_t(std::llround((take_start_s - start_s) * recording_.audio_rate_hz)) : 0;
  if (skip < mono.size()) recorder_->add_audio(mono.subspan(skip));
}

}  // namespace mesen::app
