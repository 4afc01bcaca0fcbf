#include "studio/program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/broadcast/cut_list.hpp"
#include "mesen/broadcast/mp4_recorder.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/frame_readback.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/png_file.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/ui/console.hpp"
#include "mesen/ui/present_window.hpp"

namespace mesen::app {
namespace {

// What a software device draws by default: lavapipe keeps 640x360 near the show's rate.
constexpr PictureSize kGpuSize{1920, 1080}, kSoftwareSize{640, 360};
constexpr uint32_t kReadbackSlots = 3;
constexpr float kEyesAboveHeadM = 0.08f;  // an avatar without eye bones: its eyes above the head bone

std::string known_shots(const std::vector<broadcast::CameraRig>& rigs) {
  std::string names = "auto";
  for (const broadcast::CameraRig& rig : rigs) names += ", " + broadcast::shot_name(rig.shot);
  return names;
}

std::filesystem::path edl_beside(const std::filesystem::path& csv) {
  std::filesystem::path edl = csv;
  return edl.replace_extension(".edl");
}

}  // namespace

Program::Program(const ShowModels& models, ProgramOptions options, int audio_rate_hz)
    : models_(models), options_(std::move(options)) {
  const int seat_count = int(models_.avatars.size());
  // The rigs from the seats' heads as the avatars sit at rest.
  const std::vector<avatar::AvatarPose> seated = seated_poses(models_, {});
  for (size_t k = 0; k < models_.avatars.size(); ++k) {
    render::AvatarInstance instance;
    instance.pose = seated[k];
    instances_.push_back(instance);
  }
  std::vector<glm::vec3> heads;
  for (size_t k = 0; k < models_.avatars.size(); ++k) heads.push_back(head_of(k));
  instances_.clear();
  try {
    rigs_ = broadcast::camera_rigs(models_.cameras, heads);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(e.what());
  }
  if (options_.camera == "auto") {
    try {
      director_.emplace(seat_count, options_.rules);
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
    shot_ = director_->program();
  } else {
    const std::optional<broadcast::Shot> shot = broadcast::parse_shot(options_.camera, seat_count);
    bool known = false;
    for (const broadcast::CameraRig& rig : rigs_) known = known || (shot && rig.shot == *shot);
    if (!known)
      throw cli::UsageError(fmt::format("--program-camera '{}': no such camera (the show has: {})", options_.camera, known_shots(rigs_)));
    shot_ = *shot;
    fixed_cuts_.push_back(broadcast::Cut{0.0, shot_, "fixed camera"});
  }
  if (!options_.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_dir, ec);
    if (ec) throw cli::UsageError(fmt::format("{}: cannot make the program's folder: {}", options_.frames_dir.string(), ec.message()));
  }
  if (!options_.cut_list.empty()) {
    for (const std::filesystem::path& path : {options_.cut_list, edl_beside(options_.cut_list)})
      if (!std::ofstream(path)) throw cli::UsageError(fmt::format("{}: cannot write the cut list", path.string()));
  }

  render::DeviceOptions device_options;
  if (options_.software_device) device_options.preference = render::DevicePreference::software_only;
  if (options_.console || options_.program_window) {
    try {
      device_options.instance_extensions = ui::window_instance_extensions();
    } catch (const std::runtime_error& e) {
      throw cli::UsageError(fmt::format("{}: {}", options_.console ? "--console" : "--program-window", e.what()));
    }
    device_options.device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  }
  device_ = std::make_unique<render::Device>(device_options);
  const PictureSize size = options_.size.value_or(device_->is_software() ? kSoftwareSize : kGpuSize);
  width_px_ = size.width_px;
  height_px_ = size.height_px;
  if (options_.record) {
    recording_.path = options_.record->path;
    recording_.width_px = width_px_;
    recording_.height_px = height_px_;
    recording_.fps = options_.record->fps;
    recording_.crf = options_.record->crf;
    recording_.preset = options_.record->preset;
    recording_.audio_rate_hz = audio_rate_hz;
    recording_.drop_when_busy = options_.real_clock;
    try {
      recorder_ = std::make_unique<broadcast::Mp4Recorder>(recording_);
    } catch (const broadcast::RecordingError& e) {
      throw cli::UsageError(fmt::format("--record: {}", e.what()));
    }
    takes_ = 1;
  }
  const render::Quality quality = render::choose_quality(options_.quality, device_->is_software());
  renderer_ = std::make_unique<render::Renderer>(*device_, quality);
  renderer_->set_frame_timeout_ms(60'000);
  const render::Scene scene = upload_show(*renderer_, models_, seated);
  renderer_->set_scene(scene);
  instances_ = scene.avatars;
  for (size_t k = 0; k < models_.avatars.size(); ++k) seats_.emplace_back(models_.avatars[k], models_.set.world_from_seat_hips[k]);
  target_ = std::make_unique<render::OffscreenTarget>(
      *device_, render::TargetDesc{width_px_, height_px_, render::quality_settings(quality).samples});
  readback_ = std::make_unique<render::FrameReadback>(*device_, *target_, kReadbackSlots);
  console_every_s_ = options_.console_every_s.value_or(device_->is_software() ? 0.2 : 1.0 / 30.0);
  if (options_.program_window) {
    try {
      program_window_ = std::make_unique<ui::PresentWindow>(*device_, options_.program_window->width_px,
                                                            options_.program_window->height_px, "mesen program");
    } catch (const std::runtime_error& e) {
      throw cli::UsageError(fmt::format("--program-window: {}", e.what()));
    }
  }
  if (options_.console) {
    try {
      console_ = std::make_unique<ui::Console>(*device_, ui::ConsoleOptions{});
    } catch (const std::runtime_error& e) {
      throw cli::UsageError(fmt::format("--console: {}", e.what()));
    }
    for (size_t k = 0; k < rigs_.size(); ++k) {
      previews_.push_back(std::make_unique<render::OffscreenTarget>(
          *device_, render::TargetDesc{console_->preview_width_px(), console_->preview_height_px(), render::quality_settings(quality).samples}));
      console_previews_.push_back({previews_.back().get(), broadcast::shot_name(rigs_[k].shot)});
    }
  }
  pending_.reserve(kReadbackSlots + render::Renderer::frames_in_flight + 1);
}

Program::~Program() { finish(last_time_s_); }

size_t Program::dissolves() const {
  return size_t(std::count_if(cuts().begin(), cuts().end(), [](const broadcast::Cut& c) { return c.dissolve_s > 0.0; }));
}

const std::vector<broadcast::Cut>& Program::cuts() const { return director_ ? director_->cuts() : fixed_cuts_; }

std::string Program::describe() const {
  std::string writes;
  if (options_.record)
    writes += fmt::format("recording {} at {} fps (x264 {}, CRF {})", options_.record->path.string(), options_.record->fps,
                          options_.record->preset, options_.record->crf);
  if (options_.program_window)
    writes += fmt::format("{}program window {}x{}", writes.empty() ? "" : "; ", options_.program_window->width_px,
                          options_.program_window->height_px);
  if (console_) writes += fmt::format("{}the console", writes.empty() ? "" : "; ");
  if (!options_.frames_dir.empty())
    writes += fmt::format("{}a frame every {:g} s into {}", writes.empty() ? "" : "; ", options_.frames_every_s,
                          options_.frames_dir.string());
  return fmt::format("program: {} at {}x{} ({}) on {}{}{}", director_ ? "the director's cameras" : "camera " + options_.camera,
                     width_px_, height_px_, render::quality_name(renderer_->quality()), device_->name(),
                     options_.size ? "" : device_->is_software() ? " (its size for a software device; --program-size for more)" : "",
                     writes.empty() ? "" : "; " + writes);
}

glm::vec3 Program::head_of(size_t seat) {
  const avatar::AvatarModel& model = models_.avatars[seat];
  const render::AvatarInstance& instance = instances_[instances_.size() - models_.avatars.size() + seat];
  avatar::evaluate_pose(model, instance.pose, evaluated_, scratch_);
  // The eyes are what a close-up puts on the third line; the head bone sits at the neck's top.
  const auto at = [&](avatar::HumanoidBone bone) {
    const int node = model.humanoid.node(bone);
    return glm::vec3(instance.pose.world_from_model * evaluated_.model_from_node[size_t(node)][3]);
  };
  if (model.humanoid.has_eyes()) return 0.5f * (at(avatar::HumanoidBone::leftEye) + at(avatar::HumanoidBone::rightEye));
  if (model.humanoid.has(avatar::HumanoidBone::head)) return at(avatar::HumanoidBone::head) + glm::vec3(0.0f, kEyesAboveHeadM, 0.0f);
  return glm::vec3(instance.pose.world_from_model[3]);
}

render::View Program::view_of(const broadcast::CameraRig& rig, const glm::vec3& aim) const {
  render::View view;
  view.world_from_view.position_m = rig.position_m;
  view.world_from_view.orientation =
      rig.fixed_orientation ? *rig.fixed_orientation : broadcast::aim_at_upper_third(rig.position_m, aim, rig.yfov_rad);
  view.fov = render::symmetric_fov(rig.yfov_rad, float(width_px_) / float(height_px_));
  return view;
}

const broadcast::CameraRig& Program::rig_of(const broadcast::Shot& shot) const {
  // A shot the set has no camera for (a set without a two-shot) shows the wide.
  const broadcast::CameraRig* found = &rigs_.front();
  for (const broadcast::CameraRig& r : rigs_)
    if (r.shot == shot) found = &r;
  return *found;
}

double Program::operator_dissolve_s() const { return options_.rules.dissolve_s > 0.0 ? options_.rules.dissolve_s : 1.0; }

void Program::change_from(const broadcast::Shot& before, double time_s, double dissolve_s) {
  if (dissolve_s <= 0.0 || before == shot_) {
    dissolving_.reset();  // a cut ends a dissolve under way too
    return;
  }
  // The outgoing shot keeps its framing as it was; a dissolve from a dissolve starts from its incoming.
  broadcast::HeadFollow follow = follow_;
  if (framed_ != before) follow = broadcast::HeadFollow();
  dissolving_ = Dissolving{before, time_s, dissolve_s, follow};
  if (!outgoing_)
    outgoing_ = std::make_unique<render::OffscreenTarget>(
        *device_, render::TargetDesc{width_px_, height_px_, render::quality_settings(renderer_->quality()).samples});
}

glm::vec3 Program::aim_of(const broadcast::CameraRig& rig, broadcast::HeadFollow& follow, bool cut, double dt_s) {
  if (rig.fixed_orientation) return glm::vec3(0.0f);
  const glm::vec3 head = head_of(size_t(rig.follows_seat));
  if (cut || !follow.started()) follow.reset(head);  // a cut: the new shot starts framed
  return follow.follow(head, dt_s);
}

render::View Program::view_now(double time_s) {
  const broadcast::CameraRig& rig = rig_of(shot_);
  const bool cut = !rig.fixed_orientation && framed_ != shot_;
  if (cut) framed_ = shot_;
  const glm::vec3 aim = aim_of(rig, follow_, cut, std::max(0.0, time_s - last_draw_s_));
  last_draw_s_ = time_s;
  return view_of(rig, aim);
}

bool Program::console_frame_due(double time_s) const {
  return console_ && !console_->closed() && time_s + 1e-9 >= next_console_s_;
}

void Program::failed(const std::string& what) {
  if (failures_++ == 0) error_ = what;
}

void Program::tick(double time_s, const std::vector<net::SeatState>& states, std::span<const bool> speaking) {
  if (finished_) return;
  if (director_) {
    const broadcast::Shot before = shot_;
    shot_ = director_->update(time_s, speaking);
    if (shot_ != before) change_from(before, time_s, director_->cuts().back().dissolve_s);
  }
  if (dissolving_ && time_s >= dissolving_->start_s + dissolving_->length_s - 1e-9) dissolving_.reset();
  std::optional<uint64_t> video, png;
  if (recorder_ && time_s * options_.record->fps + 1e-6 >= double(next_video_)) {
    video = next_video_ - take_start_frame_;
    // On the real clock a late tick skips the frames it missed rather than bunching them.
    next_video_ = uint64_t(std::floor(time_s * options_.record->fps + 1e-6)) + 1;
  }
  if (!options_.frames_dir.empty() && time_s + 1e-9 >= next_png_s_) {
    png = uint64_t(std::llround(next_png_s_ / options_.frames_every_s));
    next_png_s_ += options_.frames_every_s;
  }
  // On the real clock a frame the GPU is not ready for is not drawn (the show's tick never waits
  // for it): counted with the recording's dropped frames.
  if ((video || png) && options_.real_clock &&
      renderer_->submitted_frame() >= renderer_->completed_frame() + render::Renderer::frames_in_flight) {
    ++gpu_behind_;
    video.reset();
    png.reset();
  }
  // The windows: a frame when one is due (the console's previews only with the console).
  const bool windows_due = (console_ || program_window_) && time_s + 1e-9 >= next_console_s_;
  if (windows_due) next_console_s_ = time_s + console_every_s_;
  if (video || png || windows_due) draw(time_s, states, video, png, windows_due && console_);
  if (windows_due && console_ && !console_->closed()) show_console(time_s);
  if (windows_due && program_window_) {
    if (!console_) ui::poll_window_events();
    const std::vector<ui::PresentWindow::Picture> whole = {
        {target_.get(), 0.0f, 0.0f, float(program_window_->width_px()), float(program_window_->height_px())}};
    if (!program_window_->show(whole, {}) && !program_window_->last_error().empty()) failed(program_window_->last_error());
  }
  take_finished();
  last_time_s_ = time_s;
}

void Program::draw(double time_s, const std::vector<net::SeatState>& states, std::optional<uint64_t> video,
                   std::optional<uint64_t> png, bool with_previews) {
  const size_t first_seat = instances_.size() - seats_.size();
  for (size_t k = 0; k < states.size() && k < seats_.size(); ++k) seats_[k].pose(states[k], time_s, instances_[first_seat + k].pose);
  if (!renderer_->set_avatars(instances_)) return failed(renderer_->last_error());
  // The program, and with the console every camera's preview, from the one prepared world.
  views_.clear();
  dissolves_.clear();
  const double dt_s = std::max(0.0, time_s - last_draw_s_);
  views_.push_back(render::ViewTarget{view_now(time_s), target_.get()});
  if (dissolving_) {
    // The outgoing shot beside the program, laid over it by what is left of the dissolve.
    const broadcast::CameraRig& rig = rig_of(dissolving_->from);
    views_.push_back(render::ViewTarget{view_of(rig, aim_of(rig, dissolving_->follow, false, dt_s)), outgoing_.get()});
    const double done = (time_s - dissolving_->start_s) / dissolving_->length_s;
    dissolves_.push_back(render::Dissolve{outgoing_.get(), target_.get(), float(std::clamp(1.0 - done, 0.0, 1.0))});
  }
  if (with_previews)
    for (size_t k = 0; k < rigs_.size(); ++k)
      views_.push_back(render::ViewTarget{
          view_of(rigs_[k], rigs_[k].fixed_orientation ? glm::vec3(0.0f) : head_of(size_t(rigs_[k].follows_seat))), previews_[k].get()});
  render::FrameReadback* const readbacks[] = {readback_.get()};
  const bool read_back = video || png;
  if (renderer_->render(views_, read_back ? std::span<render::FrameReadback* const>(readbacks) : std::span<render::FrameReadback* const>(),
                        dissolves_) != VK_SUCCESS)
    return failed(renderer_->last_error());
  if (read_back && pending_.size() < pending_.capacity()) pending_.push_back(Pending{renderer_->submitted_frame(), video, png, takes_});
  // On the virtual clock every frame goes in: wait for this one now (the show waits anyway).
  if (!options_.real_clock && renderer_->finish() != VK_SUCCESS) failed(renderer_->last_error());
}

void Program::take_finished() {
  const uint64_t completed = renderer_->completed_frame();
  while (const std::optional<render::FrameReadback::Picture> picture = readback_->take(completed)) {
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->render_frame != picture->frame) continue;
      if (it->video_index && recorder_ && it->take == takes_) {
        std::span<const uint8_t> rgba = picture->rgba;
        if (options_.sync_flash_at_s) {
          // The frame whose time span holds the flash's time (in the show's frame count).
          const uint64_t show_frame = take_start_frame_ + *it->video_index;
          const uint64_t flash_frame = uint64_t(std::floor(*options_.sync_flash_at_s * options_.record->fps + 1e-6));
          if (show_frame == flash_frame) {
            if (flash_.size() != rgba.size()) flash_.assign(rgba.size(), 255);
            rgba = flash_;
          }
        }
        if (recorder_->add_video(rgba, *it->video_index)) recorded_until_ = *it->video_index + 1;
        else if (!recorder_->error().empty()) failed(recorder_->error());
      }
      if (it->png_index) {
        char name[40];
        std::snprintf(name, sizeof name, "program_%06llu.png", static_cast<unsigned long long>(*it->png_index));
        try {
          render::RgbaImage image{width_px_, height_px_, std::vector<uint8_t>(picture->rgba.begin(), picture->rgba.end())};
          render::write_png((options_.frames_dir / name).string(), image);
          ++pngs_;
        } catch (const std::exception& e) {
          failed(e.what());
        }
      }
      pending_.erase(it);
      break;
    }
    readback_->release();
  }
  // Frames the ring had no room for never come back: they are counted by the ring (dropped()).
  std::erase_if(pending_, [&](const Pending& p) { return p.render_frame <= completed; });
}

std::string Program::finish(double end_s) {
  if (finished_) return error_;
  if (renderer_ && renderer_->finish() == VK_SUCCESS) take_finished();
  finished_ = true;
  if (recorder_) {
    const std::string said = recorder_->finish();
    if (!said.empty()) failed(said);
  }
  if (!options_.cut_list.empty()) {
    const int fps = options_.record ? options_.record->fps : 30;
    std::ofstream csv(options_.cut_list), edl(edl_beside(options_.cut_list));
    csv << broadcast::cuts_csv(cuts());
    edl << broadcast::cuts_edl(cuts(), end_s, fps, "mesen show");
    if (!csv || !edl) failed(fmt::format("{}: the cut list could not be written", options_.cut_list.string()));
  }
  return error_;
}

std::vector<std::string> Program::summary() const {
  std::vector<std::string> lines;
  if (!options_.frames_dir.empty()) lines.push_back(fmt::format("{} program frames in {}", pngs_, options_.frames_dir.string()));
  lines.insert(lines.end(), taken_.begin(), taken_.end());
  if (recorder_) lines.push_back(take_summary());
  if (director_)
    lines.push_back(fmt::format("the director cut {} times{}{}", cuts().size() - 1,
                                dissolves() > 0 ? fmt::format(" ({} of them dissolves)", dissolves()) : std::string(),
                                options_.cut_list.empty() ? std::string()
                                                          : fmt::format(": {} and {}", options_.cut_list.string(),
                                                                        edl_beside(options_.cut_list).string())));
  return lines;
}

}  // namespace mesen::app
