// Buffered CSV writing of gaze frames; a write error is reported with the file's name.
#include "gazesim/trace_csv.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace mesen::app {

TraceCsv::TraceCsv(const std::string& path, std::string preset)
    : path_(path), partial_path_(path + ".partial"), preset_(std::move(preset)) {
  file_ = std::fopen(partial_path_.c_str(), "w");
  if (!file_)
    throw std::runtime_error(fmt::format("trace file '{}': cannot create it ({})", path, std::strerror(errno)));
  buffer_ =
      "preset,t_s,seat,state,target,target_seat,target_yaw_deg,target_pitch_deg,head_yaw_deg,"
      "head_pitch_deg,left_eye_yaw_deg,left_eye_pitch_deg,right_eye_yaw_deg,right_eye_pitch_deg,"
      "eyelid_closure,shift_deg,blink\n";
}

TraceCsv::~TraceCsv() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(partial_path_.c_str());  // not closed: the work stopped, and half a trace is no trace
}

void TraceCsv::add(const FrameRecord& f) {
  const gaze::GazeOutput& g = f.gaze;
  fmt::format_to(std::back_inserter(buffer_), "{},{:.4f},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.2f},{}\n",
                 preset_, f.t_s, f.seat, gaze::speech_state_name(f.state), gaze::target_kind_name(g.target.kind),
                 g.target.seat, g.target_yaw_deg, g.target_pitch_deg, g.head_yaw_deg, g.head_pitch_deg,
                 g.left_eye.yaw_deg, g.left_eye.pitch_deg, g.right_eye.yaw_deg, g.right_eye.pitch_deg,
                 g.eyelid_closure, g.shift_started ? g.shift_amplitude_deg : 0.0, g.blink_started ? 1 : 0);
  if (buffer_.size() > (1 << 20)) {
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
      throw std::runtime_error(fmt::format("trace file '{}': write failed ({}; disk full?)", path_, std::strerror(errno)));
    buffer_.clear();
  }
}

void TraceCsv::close() {
  if (!file_) return;
  const bool wrote = std::fwrite(buffer_.data(), 1, buffer_.size(), file_) == buffer_.size();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  buffer_.clear();
  if (!wrote || !closed) {
    const std::string reason = std::strerror(errno);
    std::remove(partial_path_.c_str());
    throw std::runtime_error(fmt::format("trace file '{}': write failed ({}; disk full?)", path_, reason));
  }
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(partial_path_.c_str());
    throw std::runtime_error(fmt::format("trace file '{}': cannot put it in place ({})", path_, reason));
  }
}

}  // namespace mesen::app
