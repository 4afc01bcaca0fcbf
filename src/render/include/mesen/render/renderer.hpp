// Draws a Scene, shadowed by its directional light (one shadow map per frame, drawn first), from
// any number of views, each into its own offscreen target (a stereo target
// takes two, one per layer, drawn in one multiview pass), in one submission per frame, with up
// to frames_in_flight frames on the GPU at once. Avatars are uploaded once
// (add_avatar) and posed every frame (set_avatars, or the scene's avatars).
#pragma once

#include "mesen/render/deletion_queue.hpp"
#include "mesen/render/device.hpp"
#include "mesen/render/dissolve.hpp"
#include "mesen/render/frame_readback.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/pass_times.hpp"
#include "mesen/render/quality.hpp"
#include "mesen/render/scene.hpp"
#include "mesen/render/view.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>

namespace mesen::render {

// A view and where it goes: a one-layer target, or layer view.target_layer of a stereo one.
struct ViewTarget {
  View view;
  const OffscreenTarget* target = nullptr;
};

struct RenderPassViews;
struct DetailChoice;

// How a stereo target is drawn: one multiview pass (viewMask 0b11, gl_ViewIndex picks the eye),
// or one pass per layer. automatic is multiview except on Mesa's lavapipe, whose multiview
// (bookworm's Mesa 22.3) clips triangles that cross the sides of the view frustum wrongly: a
// floor larger than the picture vanishes from one eye (tests/render/stereo_test.cpp shows it).
enum class StereoMode { automatic, multiview, layer_by_layer };

class Renderer {
 public:
  static constexpr uint32_t frames_in_flight = 2;

  // quality: the shadow map's size and taps (quality.hpp); the targets' sample count is the
  // caller's (quality_settings(q).samples).
  explicit Renderer(Device& device, Quality quality = Quality::full);
  ~Renderer();  // waits for the frames still on the GPU
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Checks and uploads the scene (setup: throws std::invalid_argument naming what is wrong: an
  // avatar it does not hold, more than max_punctual_lights, a bad light, two shadow casters).
  // The previous scene's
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
  // A stereo target needs exactly one view per layer; views that break that fail the frame
  // (VK_ERROR_UNKNOWN, last_error() naming the view) before anything is recorded.
  // `readbacks`: targets of this frame whose pictures go to the host (the recorder), each copied
  // into a free slot of its ring after the frame's passes, or dropped and counted when it has
  // none; FrameReadback::take hands them over once completed_frame() says the frame is done.
  // `dissolves`: pictures of this frame laid over others (dissolve.hpp), after the views and
  // before the readbacks; targets it cannot blend fail the frame before anything is recorded.
  VkResult render(std::span<const ViewTarget> views, std::span<FrameReadback* const> readbacks = {},
                  std::span<const Dissolve> dissolves = {});
  // The number of the last frame submitted (the first is 1), and of the last known finished on
  // the GPU: asks the frames' fences without waiting.
  uint64_t submitted_frame() const { return frames_submitted_; }
  uint64_t completed_frame();
  // One frame of one stereo target (two layers): left into layer 0, right into layer 1.
  VkResult render_stereo(const View& left, const View& right, const OffscreenTarget& target);
  // Waits for every submitted frame (before reading a target back).
  VkResult finish();

  // How long render() and finish() wait for a frame on the GPU before giving up with VK_TIMEOUT
  // (last_error() says so; the frame is waited for again next time). A frame at a show's rate
  // takes milliseconds, and a live loop sets a timeout of its own; the default 60 s covers
  // lavapipe's slowest pictures (a Vive-sized stereo pair at full takes about 2 s on 2 idle
  // cores, several on a loaded machine) and a still picture asks for more.
  void set_frame_timeout_ms(uint32_t ms) { frame_timeout_ns_ = uint64_t(ms) * 1000000u; }
  // VK_ERROR_DEVICE_LOST from any call: every later render() and finish() returns it at once.
  bool device_lost() const { return lost_; }
  // What waits for a frame's fence: vkWaitForFences, or a stand-in a test makes fail.
  using FenceWait = VkResult (*)(VkDevice, uint32_t, const VkFence*, VkBool32, uint64_t);
  void set_fence_wait(FenceWait wait) { fence_wait_ = wait; }

  // The fixed instances' shadow (AvatarInstance::fixed: the set) kept in a map of its own and
  // drawn again only when they, the shadowing light or the map's fit change; each frame then
  // starts from a copy of it and draws the moving casters over it. On by default; off draws
  // every caster every frame (the same map).
  void set_static_shadow_cache(bool on) {
    static_shadow_cache_ = on;
    static_map_key_.reset();
  }
  // How many times the static map has been drawn.
  uint64_t static_shadow_draws() const { return static_shadow_draws_; }
  // How many draws of an avatar's primitive were of its coarser level (quality fast, where it is
  // small on screen: detail_level.hpp), in every pass and view since the renderer was made.
  uint64_t coarse_draws() const { return coarse_draws_; }
  const std::string& last_error() const { return last_error_; }
  // From the next render on; stereo_mode() says what automatic chose on this device.
  void set_stereo_mode(StereoMode mode);
  StereoMode stereo_mode() const { return stereo_mode_; }
  Quality quality() const { return quality_; }
  // Timestamp queries round each pass from the next frame on (they cost lavapipe a flush each,
  // so they are off unless asked for); pass_times() is the last frame whose results came back.
  void set_pass_timing(bool on) { pass_timing_ = on; }
  const PassTimes& pass_times() const { return pass_times_; }

 private:
  struct Frame;
  struct GpuScene;
  void record_shadow(VkCommandBuffer commands, bool draw_casters, uint32_t views_offset, const Frame& frame,
                     uint64_t static_key, const DetailChoice& detail);
  void record_mesh(VkCommandBuffer commands, const MeshInstance& instance);
  void record(VkCommandBuffer commands, std::span<const RenderPassViews> passes,
              std::span<const uint32_t> views_offsets, const Frame& frame);
  void mark(const Frame& frame, RenderPass pass, uint32_t queries = 1);
  VkResult wait_for(VkFence fence, const char* call);  // a frame's fence, with the timeout
  void collect_pass_times(Frame& frame);

  Device& device_;
  Quality quality_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DeletionQueue deletion_{frames_in_flight};
  uint32_t frame_slot_ = 0;
  StereoMode stereo_mode_ = StereoMode::multiview;
  std::string last_error_;
  bool pass_timing_ = false;
  PassTimes pass_times_;
  uint64_t frame_timeout_ns_ = 60'000'000'000u;
  FenceWait fence_wait_ = &vkWaitForFences;
  bool lost_ = false;
  bool static_shadow_cache_ = true;
  std::optional<uint64_t> static_map_key_;  // what the kept map was drawn from; none: not drawn
  uint64_t static_shadow_draws_ = 0;
  uint64_t coarse_draws_ = 0;
  uint64_t frames_submitted_ = 0;
  uint64_t frames_completed_ = 0;
};

}  // namespace mesen::render
