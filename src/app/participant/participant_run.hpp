// `mesen participant`: one performer in the headset. The OpenXR client (src/xr) runs the session;
// each frame the devices become the performer's avatar (show::BodySolver), the other seats come
// from a source (solo: the bundled conversation; with the studio: the network), and the
// performer's stereo view of the set is drawn into the headset's swapchain.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mesen/render/quality.hpp"
#include "mesen/show/body_solver.hpp"
#include "mesen/speech/capture.hpp"
#include "participant/studio_seats.hpp"
#include "mesen/xr/session.hpp"

namespace mesen::app {

struct ParticipantOptions {
  int seat = 0;                  // 0: seat a
  std::string conversation;      // the other seats' mics (and the own one's), channel k = seat k
  std::uint64_t seed = 1;
  std::string set;
  std::vector<std::string> avatars;  // avatars[k] in seat k
  std::optional<render::Quality> quality;
  show::HeadMode head_mode = show::HeadMode::hmd;
  double blend_weight = 0.5;
  std::string performer;                    // the calibration's name; empty: none kept
  std::optional<double> calibrate_countdown_s;  // --calibrate
  std::filesystem::path config_home;        // where performers' calibrations live
  bool validation = false;                  // Vulkan validation, its messages counted
  std::vector<std::string> api_layers;      // OpenXR API layers by name
  std::optional<xr::VulkanExtension> xr_vulkan;  // none: enable2 where offered
  xr::BaseSpace base = xr::BaseSpace::local;
  double resolution_scale = 1.0;            // of the runtime's recommended eye size
  std::optional<uint64_t> frames;           // ask the runtime to end the session after this many
  // The performer's own mic: live (PortAudio) or a channel of a file (played on the show's clock).
  // Solo, instead of their channel of the conversation; joined, measured here for the studio.
  std::optional<speech::CaptureDevice> mic;
  std::string mic_file;
  int mic_channel = 0;  // the device's or the file's
  // Joined to a studio's show instead of solo (the studio then plays the other seats, owns the
  // audio and the gaze).
  std::optional<StudioLink> studio;
};

// Runs until the runtime ends the session (or --frames, or Ctrl-C) and prints what it did.
// Throws cli::UsageError when there is no runtime to run on (exit 2), std::runtime_error for a
// failure that ends the run (exit 1); faults during the show (lost devices, a lost session) are
// survived and reported.
void run_participant(const ParticipantOptions& options);

}  // namespace mesen::app
