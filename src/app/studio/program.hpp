// The studio's broadcast program: the director picks a camera every tick from the speech states,
// the camera rigs frame the seats (the followed heads at the upper third line), and the picture
// is drawn on the studio's own Vulkan device from every seat's state as the participants draw it
// (RemoteSeat). It goes to an MP4 recording (H.264 and the mixed mics as AAC, every frame on the
// virtual clock, dropped and counted on the real one when the encoder is behind), to PNG frames
// now and then, or both; the director's cuts to a CSV and a CMX 3600 EDL.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mesen/avatar/pose.hpp"
#include "mesen/broadcast/camera_rigs.hpp"
#include "mesen/broadcast/director.hpp"
#include "mesen/broadcast/mp4_recorder.hpp"
#include "mesen/net/messages.hpp"
#include "mesen/render/quality.hpp"
#include "mesen/render/dissolve.hpp"
#include "mesen/render/renderer.hpp"
#include "showlive/remote_seat.hpp"
#include "showrender/render_args.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::render {
class Device;
class OffscreenTarget;
class FrameReadback;
}  // namespace mesen::render
namespace mesen::broadcast {
class Mp4Recorder;
}
namespace mesen::ui {
class Console;
class PresentWindow;
struct ConsoleSeat;
struct ConsolePreview;
}  // namespace mesen::ui

namespace mesen::app {

struct RecordSpec {
  std::filesystem::path path;
  int fps = 30;
  int crf = 23;
  std::string preset = "veryfast";
};

struct ProgramOptions {
  std::filesystem::path frames_dir;  // PNG frames program_<n>.png there (made if missing); empty: none
  double frames_every_s = 1.0;
  std::string camera = "auto";  // auto: the director; a shot's name: that camera, fixed
  std::optional<PictureSize> size;  // none: 1920x1080 on a GPU, 640x360 on a software device
  std::optional<render::Quality> quality;  // none: fast on a software device
  std::optional<RecordSpec> record;
  std::filesystem::path cut_list;  // the director's cuts as CSV; the EDL beside it (.edl); empty: none
  broadcast::DirectorRules rules;
  bool real_clock = false;  // the encoder is never waited for: a frame it cannot take is dropped
  bool software_device = false;  // lavapipe even where a GPU is found (benchmarks)
  bool console = false;          // the operator console's window (a display is needed)
  std::optional<PictureSize> program_window;  // a clean window of the program alone, this size (OBS)
  // A console frame at most this often of show time; none: 1/30 s on a GPU, 1/5 s on a
  // software device (lavapipe takes about 0.2 s for the program and seven previews).
  std::optional<double> console_every_s;
  // The recorded frame at this show time is white: a clapperboard for checking A/V sync against
  // a click on a mic at the same time (tests, and an operator before a show).
  std::optional<double> sync_flash_at_s;
};

class Program {
 public:
  // Setup: throws cli::UsageError for a camera the rigs lack, a folder or file that cannot be
  // made, a size H.264 cannot take. audio_rate_hz: the mixed mics' (the recording's sound).
  Program(const ShowModels& models, ProgramOptions options, int audio_rate_hz);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // Per studio tick: the director takes who speaks (speaking[k]: seat k holds a turn), and when
  // a recorded frame or a PNG is due the program is drawn from the seats' states. Never throws:
  // a failure is counted and said once (last_error()), and the show goes on.
  void tick(double time_s, const std::vector<net::SeatState>& states, std::span<const bool> speaking);
  // With the console: what its seat panels show, for the next console frame.
  // The console draws a frame at this tick: what its panels show is wanted now, not every tick.
  bool console_frame_due(double time_s) const;
  void set_console_seats(std::vector<ui::ConsoleSeat> seats);
  // The operator's edits of a seat's α, β, σ since the last call.
  struct PersonalityEdit {
    int seat;
    double alpha, beta, sigma;
  };
  std::vector<PersonalityEdit> take_personality_edits();
  // How seat k's head is posed in the program (the show's ShowConfig, as the participants pose it).
  void set_head_mode(int seat, show::HeadMode mode, double blend_weight);
  // The operator's changes of a seat's head mode since the last call.
  struct HeadModeEdit {
    int seat;
    show::HeadMode mode;
    double blend_weight;
  };
  std::vector<HeadModeEdit> take_head_mode_edits();
  // The operator's changes of a seat's gaze preset since the last call (seat, preset name).
  std::vector<std::pair<int, std::string>> take_preset_edits();
  // The studio's mixed mics, following what came before (the recording's sound), the hop ending
  // at end_s of show time.
  void add_audio(std::span<const float> mono, double end_s);
  // Takes the frames still on the GPU, closes the recording (playable) and writes the cut list.
  // Returns what went wrong (empty: nothing). Idempotent.
  std::string finish(double end_s);

  std::string describe() const;  // one line: camera, size, device, what it writes
  std::vector<std::string> summary() const;  // the end's lines: what was written
  const std::string& last_error() const { return error_; }
  uint64_t failures() const { return failures_; }
  uint64_t pngs_written() const { return pngs_; }
  const broadcast::Director* director() const { return director_ ? &*director_ : nullptr; }
  const std::vector<broadcast::Cut>& cuts() const;
  size_t dissolves() const;  // of cuts(), those that dissolve

 private:
  struct Pending {  // a drawn frame on its way back from the GPU
    uint64_t render_frame = 0;
    std::optional<uint64_t> video_index, png_index;
    int take = 0;  // the recording it belongs to
  };
  std::filesystem::path take_path(int take) const;
  std::string take_summary() const;
  void toggle_recording(double time_s);
  void draw(double time_s, const std::vector<net::SeatState>& states, std::optional<uint64_t> video_index,
            std::optional<uint64_t> png_index, bool with_previews);
  void take_finished();
  void show_console(double time_s);
  render::View view_of(const broadcast::CameraRig& rig, const glm::vec3& aim) const;
  void failed(const std::string& what);
  glm::vec3 head_of(size_t seat);
  render::View view_now(double time_s);
  // Where a rig aims: at its seat's head through `follow` (reset on it at a cut or when new),
  // nowhere for a fixed rig.
  glm::vec3 aim_of(const broadcast::CameraRig& rig, broadcast::HeadFollow& follow, bool cut, double dt_s);
  const broadcast::CameraRig& rig_of(const broadcast::Shot& shot) const;
  // The program goes from `before` to shot_ at time_s: a cut (dissolve_s 0), or a dissolve.
  void change_from(const broadcast::Shot& before, double time_s, double dissolve_s);
  double operator_dissolve_s() const;  // the console's Enter

  const ShowModels& models_;
  ProgramOptions options_;
  uint32_t width_px_ = 0, height_px_ = 0;
  std::unique_ptr<render::Device> device_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::OffscreenTarget> target_;
  std::unique_ptr<render::FrameReadback> readback_;
  std::unique_ptr<broadcast::Mp4Recorder> recorder_;  // none: not recording (stopped, or never asked)
  broadcast::RecordingOptions recording_;
  int takes_ = 0;                    // recordings started (the console's R stops and starts them)
  uint64_t take_start_frame_ = 0;    // the show's frame the current take's frame 0 is
  std::vector<std::string> taken_;   // the summaries of takes stopped
  std::vector<render::AvatarInstance> instances_;
  std::vector<RemoteSeat> seats_;
  std::vector<broadcast::CameraRig> rigs_;
  std::optional<broadcast::Director> director_;  // none: a fixed camera
  broadcast::Shot shot_;                         // on program now
  broadcast::HeadFollow follow_;
  std::optional<broadcast::Shot> framed_;  // the shot follow_ frames
  // A dissolve under way: the outgoing shot (still followed as it was) drawn beside the program
  // and laid over it, its weight falling from 1 to 0 over length_s.
  struct Dissolving {
    broadcast::Shot from;
    double start_s = 0.0, length_s = 0.0;
    broadcast::HeadFollow follow;
  };
  std::optional<Dissolving> dissolving_;
  std::unique_ptr<render::OffscreenTarget> outgoing_;  // made at the first dissolve
  std::vector<render::Dissolve> dissolves_;            // this frame's (none, or one)
  std::vector<uint8_t> flash_;                         // the sync flash's white frame (made once)
  double last_time_s_ = 0.0, last_draw_s_ = 0.0;
  std::vector<broadcast::Cut> fixed_cuts_;  // a fixed camera's one shot
  std::unique_ptr<ui::Console> console_;
  std::unique_ptr<ui::PresentWindow> program_window_;
  std::vector<std::unique_ptr<render::OffscreenTarget>> previews_;  // one per rig, the console's
  std::vector<ui::ConsolePreview> console_previews_;  // each preview's target and camera name
  std::vector<ui::ConsoleSeat> console_seats_;
  std::vector<PersonalityEdit> edits_;
  std::vector<HeadModeEdit> head_edits_;
  std::vector<std::pair<int, std::string>> preset_edits_;
  int selected_preview_ = -1;
  double next_console_s_ = 0.0, console_every_s_ = 0.2, last_console_s_ = 0.0;
  bool console_ready_said_ = false;
  avatar::EvaluatedPose evaluated_;
  avatar::PoseScratch scratch_;
  std::vector<Pending> pending_;
  std::vector<render::ViewTarget> views_;
  double next_png_s_ = 0.0;
  uint64_t next_video_ = 0, pngs_ = 0, failures_ = 0;
  uint64_t gpu_behind_ = 0;
  uint64_t recorded_until_ = 0;  // the frame after the last one handed to the recorder  // the real clock's frames not drawn: the GPU still had two on the way
  std::string error_;
  bool finished_ = false;
};

}  // namespace mesen::app
