// Draws a Scene from any number of views, each into its own offscreen target, in one submission
// per frame, with up to frames_in_flight frames on the GPU at once. Avatars are uploaded once
// (add_avatar) and posed every frame (set_avatars, or the scene's avatars).
#pragma once

#include "mesen/render/deletion_queue.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/render/view.hpp"

#include <memory>
#include <span>
#include <string>

namespace mesen::render {

struct ViewTarget {
  View view;
  const OffscreenTarget* target = nullptr;
};

class Renderer {
 public:
  static constexpr uint32_t frames_in_flight = 2;

  explicit Renderer(Device& device);
  ~Renderer();  // waits for the frames still on the GPU
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Checks and uploads the scene (setup: throws naming what is wrong). The previous scene's
  // buffers go once the frames that draw them have finished.
  void set_scene(const Scene& scene);
  // Uploads an avatar (setup: throws naming the avatar and the problem) and returns the handle
  // AvatarInstance::avatar names. Avatars stay until the renderer goes.
  uint32_t add_avatar(const avatar::AvatarModel& model);
  // Per frame: replaces the scene's avatar instances (their poses for the next render). False,
  // with last_error() saying which, when an instance names an avatar this renderer does not hold.
  bool set_avatars(std::span<const AvatarInstance> avatars);
  // Records and submits one frame. Per frame, so no exceptions: VK_SUCCESS, or the failing
  // call's result with last_error() saying which call.
  VkResult render(std::span<const ViewTarget> views);
  // Waits for every submitted frame (before reading a target back).
  VkResult finish();
  const std::string& last_error() const { return last_error_; }

 private:
  struct Frame;
  struct GpuScene;
  void record(VkCommandBuffer commands, std::span<const ViewTarget> views, const Frame& frame);

  Device& device_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DeletionQueue deletion_{frames_in_flight};
  uint32_t frame_slot_ = 0;
  std::string last_error_;
};

}  // namespace mesen::render
