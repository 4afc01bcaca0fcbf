// The program's console: what its panels show, the operator's actions, the free camera flown.
#include <cmath>

#include <fmt/format.h>

#include "mesen/broadcast/mp4_recorder.hpp"
#include "mesen/ui/console.hpp"
#include "studio/program.hpp"

namespace mesen::app {
namespace {

constexpr float kFlySpeedMS = 1.0f, kTurnDegS = 45.0f;  // the free camera at full stick or key

}  // namespace

std::vector<Program::PersonalityEdit> Program::take_personality_edits() {
  std::vector<PersonalityEdit> edits;
  edits.swap(edits_);
  return edits;
}

std::vector<Program::HeadModeEdit> Program::take_head_mode_edits() {
  std::vector<HeadModeEdit> edits;
  edits.swap(head_edits_);
  return edits;
}

std::vector<std::pair<int, std::string>> Program::take_preset_edits() {
  std::vector<std::pair<int, std::string>> edits;
  edits.swap(preset_edits_);
  return edits;
}

void Program::set_head_mode(int seat, show::HeadMode mode, double blend_weight) {
  if (seat >= 0 && size_t(seat) < seats_.size()) seats_[size_t(seat)].set_head_mode(mode, blend_weight);
}

void Program::set_console_seats(std::vector<ui::ConsoleSeat> seats) { console_seats_ = std::move(seats); }

void Program::show_console(double time_s) {
  ui::ConsoleStatus status;
  status.time_s = time_s;
  status.seats = console_seats_;
  status.program = broadcast::shot_name(shot_);
  status.director_on = director_ && director_->automatic();
  if (director_)
    if (const std::optional<broadcast::Cut> next = director_->next(time_s)) status.director_next = broadcast::shot_name(next->shot) + " (" + next->reason + ")";
  if (recorder_) {
    const broadcast::Mp4Recorder::Stats s = recorder_->stats();
    const double length_s = double(recorded_until_) / options_.record->fps;
    status.recording = fmt::format("{}: {:02d}:{:04.1f}, {:.1f} MB (R stops)", take_path(takes_).filename().string(),
                                   int(length_s) / 60, std::fmod(length_s, 60.0), double(s.bytes) / 1e6);
  } else if (options_.record) {
    status.recording = fmt::format("stopped (R records {})", take_path(takes_ + 1).filename().string());
  }
  // The free camera flown by what the console found held at its last frame, for the time since.
  const ui::ConsoleFly& held = console_->fly();
  for (broadcast::CameraRig& rig : rigs_)
    if (rig.shot.kind == broadcast::ShotKind::free)
      broadcast::fly(rig,
                     broadcast::Fly{kFlySpeedMS * held.forward, kFlySpeedMS * held.right, kFlySpeedMS * held.up,
                                    kTurnDegS * held.yaw, kTurnDegS * held.pitch},
                     std::max(0.0, time_s - last_console_s_));
  last_console_s_ = time_s;
  const uint64_t shown = console_->frames_shown();
  for (const ui::ConsoleAction& action : console_->frame(*target_, console_previews_, selected_preview_, status)) {
    if (action.preview >= int(rigs_.size())) continue;
    switch (action.kind) {
      case ui::ConsoleAction::Kind::select:
        selected_preview_ = action.preview;
        fmt::print("console: preview {}\n", broadcast::shot_name(rigs_[size_t(action.preview)].shot));
        break;
      case ui::ConsoleAction::Kind::take:
      case ui::ConsoleAction::Kind::dissolve: {
        const broadcast::Shot before = shot_;
        const double dissolve_s = action.kind == ui::ConsoleAction::Kind::dissolve ? operator_dissolve_s() : 0.0;
        shot_ = rigs_[size_t(action.preview)].shot;
        if (director_) director_->take(time_s, shot_, dissolve_s);
        else fixed_cuts_.push_back(broadcast::Cut{time_s, shot_, "operator", dissolve_s});
        change_from(before, time_s, dissolve_s);
        if (dissolve_s > 0.0)
          fmt::print("console: t={:.2f} s: dissolve to {} over {:g} s (the operator's; the director pauses)\n", time_s,
                     broadcast::shot_name(shot_), dissolve_s);
        else
          fmt::print("console: t={:.2f} s: cut to {} (the operator's; the director pauses)\n", time_s, broadcast::shot_name(shot_));
        break;
      }
      case ui::ConsoleAction::Kind::record:
        toggle_recording(time_s);
        break;
      case ui::ConsoleAction::Kind::personality:
        edits_.push_back(PersonalityEdit{action.seat, action.alpha, action.beta, action.sigma});
        break;
      case ui::ConsoleAction::Kind::preset:
        preset_edits_.emplace_back(action.seat, action.preset);
        break;
      case ui::ConsoleAction::Kind::head_mode:
        if (action.head_mode >= 0 && action.head_mode < net::kHeadModeCount)
          head_edits_.push_back(HeadModeEdit{action.seat, show::HeadMode(action.head_mode), action.blend});
        break;
      case ui::ConsoleAction::Kind::director_on:
        // A: the director on, or off (the program then stays where it is until the operator cuts).
        if (!director_) break;
        if (director_->automatic()) {
          director_->pause();
          fmt::print("console: t={:.2f} s: the director is off: the program is the operator's\n", time_s);
        } else {
          director_->resume();
          fmt::print("console: t={:.2f} s: the director has the program again\n", time_s);
        }
        break;
    }
    std::fflush(stdout);
  }
  if (!console_ready_said_ && console_->frames_shown() > shown) {
    console_ready_said_ = true;
    fmt::print("console: showing the program and {} previews\n", rigs_.size());
    std::fflush(stdout);
  }
  if (!console_->last_error().empty()) failed(console_->last_error());
}


}  // namespace mesen::app
