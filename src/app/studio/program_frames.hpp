// The studio's broadcast program as PNG frames (mesen demo's program_<n>.png): the set and every
// seat as the participants see it (each seat's state through a RemoteSeat), through one of the
// set's cameras, on the studio's own Vulkan device. Until the director (issue 14) there is one
// camera, fixed for the run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesen/net/messages.hpp"
#include "mesen/render/quality.hpp"
#include "showlive/remote_seat.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::render {
class Device;
class Renderer;
class OffscreenTarget;
}  // namespace mesen::render

namespace mesen::app {

struct ProgramOptions {
  std::filesystem::path dir;  // the folder the frames go to (made if missing)
  std::string camera = "twoshot";
  uint32_t width_px = 640, height_px = 360;
  std::optional<render::Quality> quality;  // none: fast on a software device
};

class ProgramFrames {
 public:
  // Throws cli::UsageError for a camera the set lacks or a folder that cannot be made.
  ProgramFrames(const ShowModels& models, ProgramOptions options);
  ~ProgramFrames();
  ProgramFrames(const ProgramFrames&) = delete;
  ProgramFrames& operator=(const ProgramFrames&) = delete;

  // Draws the seats' states at time_s and writes program_<index>.png; false (and last_error) when
  // the frame could not be drawn or written: the show goes on without it.
  bool write(double time_s, const std::vector<net::SeatState>& states, uint64_t index);
  const std::string& last_error() const { return error_; }
  uint64_t written() const { return written_; }
  std::string device_name() const;

 private:
  const ShowModels& models_;
  ProgramOptions options_;
  std::unique_ptr<render::Device> device_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::OffscreenTarget> target_;
  std::vector<render::AvatarInstance> instances_;
  std::vector<RemoteSeat> seats_;
  render::View view_;
  std::string error_;
  uint64_t written_ = 0;
};

}  // namespace mesen::app
