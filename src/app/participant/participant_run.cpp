// The participant's run: setup (show, conversation, calibration, runtime, Vulkan, renderer), then
// sessions, each from creation to EXITING or loss, frame by frame.
#include "participant/participant_run.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/render/offscreen_target.hpp"
#include "mesen/render/renderer.hpp"
#include "mesen/show/face_from_show.hpp"
#include "mesen/xr/controls.hpp"
#include "mesen/xr/swapchain.hpp"
#include "mesen/xr/xr_result.hpp"
#include "participant/calibration_step.hpp"
#include "showlive/conversation_feed.hpp"
#include "participant/frame_stats.hpp"
#include "participant/conversation_seats.hpp"
#include "participant/studio_seats.hpp"
#include "showlive/model_identity.hpp"
#include "participant/xr_poses.hpp"
#include "showrender/show_moment.hpp"
#include "showrender/show_scene.hpp"

namespace mesen::app {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> stop_requested{false};
extern "C" void on_stop_signal(int) { stop_requested = true; }

// How long the loop waits for the runtime to make a session READY (or to end it) before giving up.
constexpr double kIdleLimitS = 30.0;
// A lost session is made again after this pause, at most this many times.
constexpr auto kRecreatePause = std::chrono::milliseconds(200);
constexpr int kMaxRecreations = 10;
// On the virtual clock, how long the participant waits to join before its first frame.
constexpr double kJoinLimitS = 30.0;
// The swapchain image is waited on for at most this long a frame (the runtime still holds it).
constexpr XrDuration kImageWaitNs = 100'000'000;

char seat_letter(int seat) { return static_cast<char>('a' + seat); }

enum class SessionEnd { exit, recreate };

// Everything that outlives a session: the show and its renderer, the conversation, the body.
struct Show {
  const ParticipantOptions& options;
  const xr::Runtime& runtime;
  xr::VulkanBinding& binding;
  ShowModels& models;
  std::vector<avatar::AvatarPose> seated;  // every seat at rest
  render::Renderer& renderer;
  std::vector<render::AvatarInstance> instances;  // 0: the set; 1 + k: seat k
  SeatSource& source;  // the other seats, and the performer's own gaze and mouth
  std::vector<avatar::AvatarPose*> seat_poses;  // instances' poses by seat
  std::optional<show::Calibration> stored;  // the performer's, from their file
  std::filesystem::path calibration_file;
  std::optional<show::BodySolver> body;
  CalibrationStep step{options.calibrate_countdown_s};
  FrameStats stats;
  std::optional<XrTime> first_display_time;
  std::string last_status, last_prompt;
  double last_gpu_ms = -1.0;
  int session_number = 0;
  speech::AudioCapture* mic = nullptr;  // the performer's live mic, if any
  std::function<double()> wall_s;       // the mic's clock: seconds of real time since the start
  std::optional<speech::SeatState> mic_state;
  void watch_mic(double t_s);

  show::BodySetup body_setup(const show::Calibration& c) const {
    show::BodySetup setup;
    setup.world_from_seat_hips = models.set.world_from_seat_hips[size_t(options.seat)];
    setup.calibration = c;
    setup.head_mode = options.head_mode;
    setup.blend_weight = options.blend_weight;
    return setup;
  }
  show::Calibration current;  // what the body is placed by now
  void start_body(const show::Calibration& c) {
    current = c;
    if (body) body->set_calibration(c);  // the devices' losses and eases go on
    else body.emplace(models.avatars[size_t(options.seat)], body_setup(c));
  }

  SessionEnd run_session();
  void calibrate_if_due(double t_s, const show::TrackingSample& sample, const xr::ControlsState& controls,
                        xr::Controls& inputs);
  void pose_seats(const show::TrackingSample& sample);
};

void Show::calibrate_if_due(double t_s, const show::TrackingSample& sample, const xr::ControlsState& controls,
                            xr::Controls& inputs) {
  if (!body && sample.head) {
    // Until the performer calibrates: their stored calibration, else the first tracked frame's
    // head as the upright one (no arm span, so the avatar keeps its size).
    show::Calibration c = stored.value_or(show::calibrate(sample));
    if (!stored) c.arm_span_m = 0.0;
    start_body(c);
    fmt::print("t={:.2f} s: body from {}\n", t_s, stored ? "the calibration in " + calibration_file.string()
                                                        : std::string("the first tracked frame (hold menu 2 s to calibrate)"));
  }
  const bool menu = controls.hands[0].menu || controls.hands[1].menu;
  const bool countdown_before = step.countdown_done();
  if (step.update(t_s, menu) && sample.head) {
    show::Calibration c = show::calibrate(sample);
    // Held menu: the hands are not out to the sides; keep the span measured before.
    if (countdown_before == step.countdown_done()) c.arm_span_m = stored ? stored->arm_span_m : 0.0;
    stored = c;
    start_body(c);
    std::string saved;
    if (!calibration_file.empty()) {
      try {
        show::write_calibration(calibration_file, options.performer, c);
        saved = ", saved to " + calibration_file.string();
      } catch (const std::exception& e) {
        saved = fmt::format(" (not saved: {})", e.what());
      }
    }
    fmt::print("t={:.2f} s: calibrated: eyes {:.2f} m up, arm span {:.2f} m, avatar scale {:.2f}{}\n", t_s, c.eyes_stage_m.y,
               c.arm_span_m, body->avatar_scale(), saved);
    for (int hand = 0; hand < 2; ++hand) inputs.vibrate(hand, 0.5f, 100'000'000);
  }
  if (step.prompt() != last_prompt) {
    if (!step.prompt().empty()) fmt::print("t={:.2f} s: {}\n", t_s, step.prompt());
    last_prompt = step.prompt();
  }
}

void Show::watch_mic(double t_s) {
  if (mic == nullptr) return;
  mic->update(wall_s());
  const speech::SeatStatus& status = mic->status(0);
  if (mic_state == status.state) return;
  mic_state = status.state;
  if (status.state == speech::SeatState::Running)
    fmt::print("t={:.2f} s: mic: seat {} from '{}' at {} Hz\n", t_s, seat_letter(options.seat), status.device, status.device_rate_hz);
  else
    fmt::print("t={:.2f} s: mic: seat {} silent ({}): {}\n", t_s, seat_letter(options.seat), speech::to_string(status.state),
               status.message);
}

void Show::pose_seats(const show::TrackingSample& sample) {
  const size_t own = size_t(options.seat);
  if (body) {
    avatar::AvatarPose& pose = instances[1 + own].pose;
    pose.bone_rotations = {};
    pose.expression_weights.clear();
    pose.look.reset();
    // The show's head mode for this seat, where the studio says one (it wins over --head).
    if (const auto mode = source.head_mode(options.seat);
        mode && (mode->first != body->head_mode() || std::abs(mode->second - body->blend_weight()) > 1e-9)) {
      body->set_head_mode(mode->first, mode->second);
      fmt::print("t={:.2f} s: seat {}'s head: {}{} (the show's)\n", sample.time_s, seat_letter(options.seat),
                 show::head_mode_name(mode->first),
                 mode->first == show::HeadMode::blend ? fmt::format(", {:.2f} of the model's turn", mode->second) : "");
    }
    body->solve(sample, source.gaze(options.seat), pose);
    if (const auto* v = source.visemes(options.seat)) show::apply_visemes(*v, models.avatars[own], pose);
    source.send_own(body->to_world(sample), body->avatar_scale());
  }
  source.pose(sample.time_s, options.seat, seat_poses);
}

SessionEnd Show::run_session() {
  ++session_number;
  stats.new_session();
  xr::Session session(runtime, binding, options.base);
  xr::Controls controls(runtime, session.handle());
  for (const std::string& w : controls.warnings()) fmt::print("warning: {}\n", w);
  std::optional<xr::StereoSwapchain> swapchain, depth_swapchain;  // depth: XR_KHR_composition_layer_depth
  // [colour image][depth image]: the colour and depth images are acquired independently.
  std::vector<std::vector<std::unique_ptr<render::OffscreenTarget>>> targets;
  const auto drop_swapchain = [&] {
    renderer.finish();  // nothing of ours still draws into the runtime's images
    targets.clear();
    depth_swapchain.reset();
    swapchain.reset();
  };
  render::TargetDesc target_desc;
  const auto make_swapchains = [&](uint32_t width_px, uint32_t height_px, VkSampleCountFlagBits samples) {
    swapchain.emplace(session.handle(), width_px, height_px);
    if (runtime.has_depth_layers()) depth_swapchain.emplace(session.handle(), width_px, height_px, xr::SwapchainKind::depth);
    target_desc = {width_px, height_px, samples, 2};
    targets.clear();
    targets.resize(swapchain->images().size());
    for (auto& row : targets) row.resize(depth_swapchain ? depth_swapchain->images().size() : 1);
  };
  // The target for a pair of images, made the first time the pair comes up (runtimes hand the
  // two swapchains' images out in step, so there are as many as images, not their product).
  const auto target_for = [&](uint32_t index, uint32_t depth_index) -> const render::OffscreenTarget& {
    std::unique_ptr<render::OffscreenTarget>& t = targets[index][depth_index];
    if (!t) {
      const render::ExternalImage colour{swapchain->images()[index]};
      t = depth_swapchain ? std::make_unique<render::OffscreenTarget>(binding.device(), target_desc, colour,
                                                                      render::ExternalDepth{depth_swapchain->images()[depth_index]})
                          : std::make_unique<render::OffscreenTarget>(binding.device(), target_desc, colour);
    }
    return *t;
  };
  const render::QualitySettings quality = render::quality_settings(renderer.quality());
  const xr::EyeView& eye = runtime.eye_views()[0];
  const uint32_t width_px = std::max(16u, uint32_t(double(eye.width_px) * options.resolution_scale));
  const uint32_t height_px = std::max(16u, uint32_t(double(eye.height_px) * options.resolution_scale));
  bool exit_requested = false;
  std::optional<XrPosef> recentre;  // the base space's new origin in the old, from recentre_time on
  XrTime recentre_time = 0;
  Clock::time_point idle_since = Clock::now();
  int failed_frames = 0;
  std::mutex& queue = binding.device().queue_mutex();
  std::array<xr::EyeViews, 1> views_storage{};
  xr::EyeViews& views = views_storage[0];
  xr::ControlsState controls_state;

  for (;;) {
    const xr::Events events = session.drain_events();
    if (events.instance_loss_pending) {
      fmt::print("the OpenXR runtime is going away (instance loss pending): ending the show\n");
      drop_swapchain();
      return SessionEnd::exit;
    }
    for (const XrSessionState state : events.states) {
      fmt::print("session {}: {}\n", session_number, xr::state_name(state));
      switch (xr::action_for(state)) {
        case xr::SessionAction::begin:
          xr::check(session.begin(), "xrBeginSession");
          if (!swapchain) make_swapchains(width_px, height_px, quality.samples);
          break;
        case xr::SessionAction::end:
          drop_swapchain();
          xr::check(session.end(), "xrEndSession");
          break;
        case xr::SessionAction::recreate:
          fmt::print("session {} lost: making a new one\n", session_number);
          drop_swapchain();
          return SessionEnd::recreate;
        case xr::SessionAction::exit:
          drop_swapchain();
          return SessionEnd::exit;
        case xr::SessionAction::none: break;
      }
    }
    if (events.interaction_profile_changed)
      fmt::print("controllers: left {}, right {}\n", controls.profile(0).empty() ? "none" : controls.profile(0),
                 controls.profile(1).empty() ? "none" : controls.profile(1));
    if (events.base_space_moved) {
      recentre = events.base_space_moved;
      recentre_time = events.base_space_change_time;
    }
    if (stop_requested && session.running() && !exit_requested) {
      fmt::print("stopping (interrupted): asking the runtime to end the session\n");
      session.request_exit();
      exit_requested = true;
    }
    if (!session.running()) {
      if (std::chrono::duration<double>(Clock::now() - idle_since).count() > kIdleLimitS)
        throw std::runtime_error(fmt::format("the OpenXR runtime left session {} in {} for {:.0f} s", session_number,
                                             xr::state_name(session.state()), kIdleLimitS));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the runtime's next state, polled
      continue;
    }
    idle_since = Clock::now();

    XrFrameState frame{XR_TYPE_FRAME_STATE};
    XrResult r = session.wait_frame(frame);
    if (r == XR_ERROR_SESSION_LOST || r == XR_ERROR_SESSION_NOT_RUNNING) continue;  // the events say what next
    if (XR_FAILED(r) || XR_FAILED(r = session.begin_frame())) {
      if (++failed_frames == 1 || failed_frames % 100 == 0)
        fmt::print("frame not run ({}): {}\n", failed_frames, xr::describe("xrWaitFrame/xrBeginFrame", r));
      if (failed_frames > 1000) throw std::runtime_error(xr::describe("xrWaitFrame/xrBeginFrame", r) + " for 1000 frames");
      continue;
    }
    failed_frames = 0;
    const Clock::time_point cpu_start = Clock::now();
    const XrTime time = frame.predictedDisplayTime;
    if (!first_display_time) first_display_time = time;
    const double t_s = double(time - *first_display_time) * 1e-9;

    if (recentre && time >= recentre_time) {
      // The performer recentred: where their head is now is where the avatar's eyes are.
      show::Calibration c = current;
      c.eyes_stage_m = {0.0, 0.0, 0.0};
      c.facing_yaw_deg = 0.0;
      if (body) start_body(c);
      fmt::print("t={:.2f} s: recentred\n", t_s);
      recentre.reset();
    }

    XrSpaceLocation head{XR_TYPE_SPACE_LOCATION};
    std::optional<XrPosef> head_pose;
    const XrSpaceLocationFlags valid = XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
    if (XR_SUCCEEDED(xrLocateSpace(session.view_space(), session.base_space(), time, &head)) &&
        (head.locationFlags & valid) == valid)
      head_pose = head.pose;
    controls.read(session.base_space(), time, controls_state);
    const show::TrackingSample sample = tracking_sample(t_s, head_pose, controls_state);
    calibrate_if_due(t_s, sample, controls_state, controls);
    watch_mic(t_s);
    source.advance(t_s);
    pose_seats(sample);
    if (const std::string news = source.take_news(); !news.empty()) fmt::print("{}", news);
    if (body && body->status() != last_status) {
      last_status = body->status();
      fmt::print("t={:.2f} s: seat {} {}\n", t_s, seat_letter(options.seat), last_status);
    }

    bool drawn = false;
    xr::DepthRange depth_range;
    const bool located = XR_SUCCEEDED(session.locate_views(time, views)) && views.orientation_valid;
    if (frame.shouldRender && located && swapchain && body) {
      uint32_t index = 0, depth_index = 0;
      {
        const std::lock_guard lock(queue);
        r = swapchain->acquire(index, kImageWaitNs);
        if (r == XR_SUCCESS && depth_swapchain) {
          r = depth_swapchain->acquire(depth_index, kImageWaitNs);
          if (r != XR_SUCCESS) swapchain->release();  // this frame goes without layers
        }
      }
      if (r == XR_SUCCESS) {
        if (!renderer.set_avatars(instances)) fmt::print("frame: {}\n", renderer.last_error());
        renderer.set_pass_timing(!binding.device().is_software() || stats.frames() % 30 == 0);
        const render::View left = eye_view(views.views[0], body->world_from_stage(), 0);
        const VkResult drew = renderer.render_stereo(left, eye_view(views.views[1], body->world_from_stage(), 1),
                                                     target_for(index, depth_index));
        depth_range = {depth_swapchain ? depth_swapchain->handle() : XR_NULL_HANDLE, left.near_m, left.far_m};
        {
          const std::lock_guard lock(queue);
          swapchain->release();
          if (depth_swapchain) depth_swapchain->release();
        }
        drawn = drew == VK_SUCCESS;
        if (!drawn) fmt::print("t={:.2f} s: frame not drawn: {}\n", t_s, renderer.last_error());
      } else if (XR_FAILED(r) || r == XR_TIMEOUT_EXPIRED) {
        fmt::print("t={:.2f} s: frame not drawn: {}\n", t_s, xr::describe("xrAcquireSwapchainImage/xrWaitSwapchainImage", r));
      }
    }
    {
      const std::lock_guard lock(queue);
      r = session.end_frame(time, runtime.blend_mode(), drawn ? &views : nullptr, drawn ? swapchain->handle() : XR_NULL_HANDLE,
                            {int32_t(width_px), int32_t(height_px)}, depth_range);
    }
    if (XR_FAILED(r) && r != XR_ERROR_SESSION_LOST) fmt::print("t={:.2f} s: {}\n", t_s, xr::describe("xrEndFrame", r));
    // Timestamps cost a CPU rasteriser a flush per pass: there, every 30th frame is timed.
    const render::PassTimes& gpu = renderer.pass_times();
    if (gpu.measured && gpu.total_ms() != last_gpu_ms) {
      last_gpu_ms = gpu.total_ms();
      stats.add_gpu_ms(last_gpu_ms);
    }
    stats.add(time, frame.predictedDisplayPeriod, drawn,
              std::chrono::duration<double, std::milli>(Clock::now() - cpu_start).count());
    if (options.frames && stats.frames() >= *options.frames && !exit_requested) {
      session.request_exit();
      exit_requested = true;
    }
  }
}

}  // namespace

void run_participant(const ParticipantOptions& options) {
  ShowModels models = load_show_models(options.set, options.avatars);
  if (options.seat >= int(models.avatars.size()))
    throw cli::UsageError(fmt::format("--seat {}: the show seats {} avatar{}", seat_letter(options.seat), models.avatars.size(),
                                      models.avatars.size() == 1 ? "" : "s"));
  const std::vector<avatar::AvatarPose> seated = seated_poses(models, {});
  // The show around the performer: solo, the conversation file (every seat's mic); joined, the
  // studio (which has the audio and the gaze).
  std::unique_ptr<ConversationFeed> feed;
  std::unique_ptr<SeatSource> source;
  const Clock::time_point started = Clock::now();
  const auto wall_s = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  // The performer's own mic, if any: live (--mic) or a file's channel (--mic-file). Solo, it is
  // their seat's in the conversation; joined, it is measured here and sent to the studio (which
  // uses it where the show file says the seat's mic is its participant's).
  std::unique_ptr<speech::AudioCapture> mic;
  std::optional<speech::AudioClip> mic_file;
  std::optional<speech::AudioClip> conversation;  // solo: every seat's mic
  if (!options.studio) conversation = read_conversation(options.conversation, models.avatars.size());
  const int mic_rate_hz = conversation ? conversation->sample_rate_hz : 48000;
  if (options.mic) {
    speech::CaptureConfig config;
    config.seats = {speech::SeatSource{*options.mic, options.mic_channel}};
    config.rate_hz = mic_rate_hz;
    try {
      mic = std::make_unique<speech::AudioCapture>(config, wall_s());
    } catch (const speech::CaptureError& e) {
      throw cli::UsageError(fmt::format("--mic {}: {}", options.mic->describe(), e.what()));
    }
  } else if (!options.mic_file.empty()) {
    const speech::AudioClip file = read_conversation(options.mic_file, 1);
    if (options.mic_channel >= file.channels)
      throw cli::UsageError(fmt::format("--mic-file '{}': {} channel{}; --mic-channel {} is past them (from 0)", options.mic_file,
                                        file.channels, file.channels == 1 ? "" : "s", options.mic_channel));
    mic_file = speech::channel_of(file, options.mic_channel);
  }
  // A file's hop for a frame of the show's time (silence past its end): it plays on the show's clock.
  const auto file_hop = [&mic_file](int64_t frame, std::span<float> hop) {
    const std::vector<float>& samples = mic_file->samples;
    const size_t start = size_t(std::max<int64_t>(frame, 0)) * hop.size();
    for (size_t i = 0; i < hop.size(); ++i) hop[i] = start + i < samples.size() ? samples[start + i] : 0.0f;
    return true;
  };
  if (options.studio) {
    try {
      auto studio = std::make_unique<StudioSeats>(*options.studio, models.avatars, models.set.world_from_seat_hips, [started] {
        return int64_t(std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - started).count());
      });
      studio->set_own_models(show_model_infos(options.set, options.avatars));
      if (mic)
        studio->set_own_mic(std::make_unique<OwnMic>([&mic](int64_t, std::span<float> hop) { return mic->read(0, hop); }, mic_rate_hz));
      else if (mic_file)
        studio->set_own_mic(std::make_unique<OwnMic>(file_hop, mic_file->sample_rate_hz));
      // On the virtual clock the show starts with everyone in it: joined before the first frame.
      if (options.studio->virtual_clock && !studio->join_before_start(kJoinLimitS))
        throw std::runtime_error(fmt::format("--virtual-clock: {}", studio->take_news()));
      source = std::move(studio);
    } catch (const std::runtime_error& e) {  // an address that does not resolve
      throw cli::UsageError(fmt::format("--studio {}:{}: {}", options.studio->host, options.studio->port, e.what()));
    }
  } else {
    const int rate_hz = conversation->sample_rate_hz;
    if (mic_file && mic_file->sample_rate_hz != rate_hz) mic_file = speech::resample(*mic_file, rate_hz);
    feed = std::make_unique<ConversationFeed>(std::move(*conversation),
                                              conversation_setup(models.set, models.avatars, seated, rate_hz, options.seed));
    // The performer's own mic live: its hops read as the show's time goes; a mic that is missing
    // or goes away leaves the seat silent and is tried again (the status line says so).
    if (mic) {
      feed->set_live_seat(options.seat, [&mic](std::span<float> hop) { return mic->read(0, hop); });
    } else if (mic_file) {
      feed->set_live_seat(options.seat, [file_hop, frame = int64_t(0)](std::span<float> hop) mutable { return file_hop(frame++, hop); });
    }
    source = std::make_unique<ConversationSeats>(*feed, models.avatars, seated);
  }

  std::optional<show::Calibration> stored;
  std::filesystem::path calibration_file;
  if (!options.performer.empty()) {
    calibration_file = cli::reading_input([&] { return show::calibration_path(options.config_home, options.performer); });
    if (std::filesystem::exists(calibration_file))
      stored = cli::reading_input([&] { return show::read_calibration(calibration_file); });
  }

  std::unique_ptr<xr::Runtime> runtime;
  try {
    runtime = std::make_unique<xr::Runtime>(xr::RuntimeOptions{"mesen participant", options.api_layers, options.xr_vulkan});
  } catch (const xr::MissingRuntime& e) {
    throw cli::UsageError(e.what());
  }
  xr::VulkanBinding binding(*runtime, options.validation);
  const render::Quality quality = render::choose_quality(options.quality, binding.device().is_software());
  render::Renderer renderer(binding.device(), quality);
  renderer.set_frame_timeout_ms(10'000);  // a frame on the GPU longer than this is a fault, not a wait
  const render::Scene scene = upload_show(renderer, models, seated);
  renderer.set_scene(scene);
  const xr::EyeView& eye = runtime->eye_views()[0];
  fmt::print("participant: seat {} on '{}' ({}), Vulkan on {} through {}, quality {}, head mode {}, eyes {}x{} px{}{}{}\n",
             seat_letter(options.seat), runtime->system_name(), runtime->runtime_name(), binding.device().name(),
             runtime->vulkan() == xr::VulkanExtension::enable2 ? "XR_KHR_vulkan_enable2" : "XR_KHR_vulkan_enable",
             render::quality_name(quality), show::head_mode_name(options.head_mode),
             uint32_t(eye.width_px * options.resolution_scale), uint32_t(eye.height_px * options.resolution_scale),
             runtime->has_vive_trackers() ? ", Vive trackers" : ", no tracker extension",
             runtime->has_depth_layers() ? ", depth layers" : "", runtime->has_eye_gaze() ? ", eye gaze" : "");

  Show show{options, *runtime, binding, models, seated, renderer, scene.avatars, *source, {}, stored, calibration_file};
  for (size_t k = 0; k < models.avatars.size(); ++k) show.seat_poses.push_back(&show.instances[1 + k].pose);
  if (mic) {
    show.mic = mic.get();
    show.wall_s = wall_s;
  }
  show.instances[1 + size_t(options.seat)].first_person = true;  // the performer's own, seen from inside
  stop_requested = false;
  const auto previous_int = std::signal(SIGINT, on_stop_signal);
  const auto previous_term = std::signal(SIGTERM, on_stop_signal);
  int recreations = 0;
  try {
    while (show.run_session() == SessionEnd::recreate) {
      if (++recreations > kMaxRecreations)
        throw std::runtime_error(fmt::format("the session was lost {} times: giving up", recreations));
      std::this_thread::sleep_for(kRecreatePause);
    }
  } catch (...) {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    throw;
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  renderer.finish();
  fmt::print("{}\n", show.stats.report());
  if (const std::string network = source->report(); !network.empty()) fmt::print("{}\n", network);
  if (options.validation) {
    const std::vector<std::string> messages = binding.device().validation_messages();
    fmt::print("Vulkan validation: {} message{}\n", messages.size(), messages.size() == 1 ? "" : "s");
    for (const std::string& m : messages) fmt::print("  {}\n", m);
    if (!messages.empty()) throw std::runtime_error(fmt::format("{} Vulkan validation messages", messages.size()));
  }
}

}  // namespace mesen::app
