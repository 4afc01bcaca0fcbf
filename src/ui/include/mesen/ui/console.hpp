// The operator console: a window (GLFW) on the studio's own Vulkan device showing the program
// large and a preview of every camera, drawn from the same prepared world, with Dear ImGui's
// panels over them: per seat the mic's level against its noise floor, the speaking flag, the
// speech state, the gaze target and the connection; the director's state and its next choice;
// the recording's length and size; α, β and σ per seat, editable live. Keys: 1-9 or a click on a
// preview select it, Space cuts it to program and Enter dissolves to it (the director pauses),
// A turns the director on or off, R stops the recording or starts a new one.
//
// The pictures are blitted into the window's image (sRGB to sRGB, scaled) and ImGui draws over
// them, so the packaged 1.86 Vulkan backend needs no texture of ours.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mesen::render {
class Device;
class OffscreenTarget;
}  // namespace mesen::render

namespace mesen::ui {

struct ConsoleSeat {
  std::string name;  // "a (Host)"
  float level_dbfs = -120.0f, noise_floor_dbfs = -120.0f;
  bool speaking = false;
  std::string state, target, connection;
  float alpha = 1.0f, beta = 1.0f, sigma = 0.0f;  // the gaze's personality now (GAZE_MODEL.md §1)
  std::string preset = "natural";  // its gaze preset: paper or natural
  int head_mode = 1;     // how its head is posed: 0 model, 1 hmd, 2 blend (show::HeadMode's order)
  float blend = 0.5f;    // blend: the share of the model's head turn
};

struct ConsoleStatus {
  double time_s = 0.0;
  std::vector<ConsoleSeat> seats;
  std::string program;        // the camera on program
  bool director_on = true;
  std::string director_next;  // what it would take now ("" for nothing)
  std::string recording;      // "show.mp4: 00:01:23, 12.3 MB"; empty: not recording
};

struct ConsolePreview {
  const render::OffscreenTarget* target = nullptr;
  std::string name;  // "closeup-a"
};

struct ConsoleAction {
  // take: a cut (Space); dissolve: a timed dissolve (Enter), both of the preview to program.
  enum class Kind { select, take, dissolve, director_on, personality, record, head_mode, preset } kind = Kind::select;
  int preview = -1;  // select, take and dissolve
  int seat = -1;     // personality: the seat's new α, β, σ; head_mode: its new head mode and blend
  float alpha = 1.0f, beta = 1.0f, sigma = 0.0f;
  int head_mode = 1;
  float blend = 0.5f;
  std::string preset;  // preset: "paper" or "natural"
};

// The operator flying the free camera this frame, each -1 … 1: arrow keys Up/Down forward and
// back, Left/Right turn, Page Up/Down rise and sink, the mouse dragged with its right button
// looks about, and a gamepad's sticks (left: move, right: look).
struct ConsoleFly {
  float forward = 0.0f, right = 0.0f, up = 0.0f, yaw = 0.0f, pitch = 0.0f;
};

struct ConsoleOptions {
  uint32_t width_px = 1280, height_px = 800;
  std::string title = "mesen console";
};

class Console {
 public:
  // Setup: the window, its surface and swapchain on the device's queue, ImGui. Throws
  // std::runtime_error naming what failed. The device was made with window_instance_extensions()
  // and VK_KHR_swapchain.
  Console(render::Device& device, ConsoleOptions options);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // The size the previews are best drawn at for this window.
  uint32_t preview_width_px() const;
  uint32_t preview_height_px() const;

  // One frame: input polled, the program and previews (rendered and submitted before, on the same
  // queue) shown, the panels over them, presented. Never throws, never waits past ~100 ms for the
  // window: a frame the window cannot take is skipped. The operator's actions since the last frame.
  std::vector<ConsoleAction> frame(const render::OffscreenTarget& program, std::span<const ConsolePreview> previews,
                                   int selected_preview, const ConsoleStatus& status);
  // The free camera's flying as the last frame found it (held keys, mouse, gamepad).
  const ConsoleFly& fly() const;
  bool closed() const;          // the operator closed the window
  uint64_t frames_shown() const;
  const std::string& last_error() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mesen::ui
