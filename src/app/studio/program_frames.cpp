#include "studio/program_frames.hpp"

#include <cstdio>
#include <system_error>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/png_file.hpp"
#include "mesen/render/renderer.hpp"

namespace mesen::app {

ProgramFrames::ProgramFrames(const ShowModels& models, ProgramOptions options)
    : models_(models), options_(std::move(options)) {
  bool known = false;
  for (const broadcast::CameraPreset& c : models_.cameras) known = known || c.name == options_.camera;
  if (!known) throw cli::UsageError(fmt::format("--program-camera '{}': the set has no such camera", options_.camera));
  std::error_code ec;
  std::filesystem::create_directories(options_.dir, ec);
  if (ec) throw cli::UsageError(fmt::format("{}: cannot make the program's folder: {}", options_.dir.string(), ec.message()));
  device_ = std::make_unique<render::Device>(render::DeviceOptions{});
  const render::Quality quality = render::choose_quality(options_.quality, device_->is_software());
  renderer_ = std::make_unique<render::Renderer>(*device_, quality);
  renderer_->set_frame_timeout_ms(60'000);
  const std::vector<avatar::AvatarPose> seated = seated_poses(models_, {});
  const render::Scene scene = upload_show(*renderer_, models_, seated);
  renderer_->set_scene(scene);
  instances_ = scene.avatars;
  for (size_t k = 0; k < models_.avatars.size(); ++k) seats_.emplace_back(models_.avatars[k], models_.set.world_from_seat_hips[k]);
  target_ = std::make_unique<render::OffscreenTarget>(
      *device_, render::TargetDesc{options_.width_px, options_.height_px, render::quality_settings(quality).samples});
  view_ = broadcast::preset_view(broadcast::find_preset(models_.cameras, options_.camera),
                                 float(options_.width_px) / float(options_.height_px));
}

ProgramFrames::~ProgramFrames() {
  if (renderer_) renderer_->finish();
}

std::string ProgramFrames::device_name() const { return device_->name(); }

bool ProgramFrames::write(double time_s, const std::vector<net::SeatState>& states, uint64_t index) {
  for (size_t k = 0; k < states.size() && k < seats_.size(); ++k) seats_[k].pose(states[k], time_s, instances_[1 + k].pose);
  if (!renderer_->set_avatars(instances_)) {
    error_ = renderer_->last_error();
    return false;
  }
  const render::ViewTarget view{view_, target_.get()};
  if (renderer_->render({&view, 1}) != VK_SUCCESS || renderer_->finish() != VK_SUCCESS) {
    error_ = renderer_->last_error();
    return false;
  }
  char name[40];
  std::snprintf(name, sizeof name, "program_%06llu.png", static_cast<unsigned long long>(index));
  try {
    render::write_png((options_.dir / name).string(), render::read_rgba8(*device_, *target_));
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
  ++written_;
  return true;
}

}  // namespace mesen::app
