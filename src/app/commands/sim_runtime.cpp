// `mesen sim-runtime`: where the simulated OpenXR runtime's manifest is, so that
// `XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) any_openxr_app` runs on it, and what
// its scenario file and variables say (the help).
#include <filesystem>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "showrender/data_dir.hpp"

#include "cli/examples.hpp"
#include "cli/usage_error.hpp"
#include "commands/commands.hpp"
#include "sim_runtime_example.hpp"

namespace mesen::app {

void add_sim_runtime_command(CLI::App& app) {
  auto print_manifest = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("sim-runtime", "The simulated OpenXR runtime (src/simxr) for any OpenXR app");
  cmd->footer(std::string(
      "Run an OpenXR app on the simulated headset:\n"
      "  XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) hello_xr -g Vulkan2\n"
      "\n"
      "Environment (read at xrCreateInstance; each overrides the scenario file):\n"
      "  MESEN_SIMXR_SCENARIO=file.toml     what the simulated person and devices do (below);\n"
      "                                     unset: a still seated person, 90 Hz, 1512x1680 per eye\n"
      "  MESEN_SIMXR_EXIT_AFTER_FRAMES=N    STOPPING after N frames (over session.stop_after_frames)\n"
      "  MESEN_SIMXR_CAPTURE_DIR=dir        captured frames go there (over capture.dir); without\n"
      "                                     capture.every_frames, one frame a second (every 90th at 90 Hz)\n"
      "  MESEN_SIMXR_CAPTURE_DEPTH=1        with the colour, each view's depth (XR_KHR_composition_layer_depth)\n"
      "                                     as depth_<frame>.png, 16-bit grey, depth 0..1 as 0..65535\n"
      "\n"
      "Two people: two processes, each with its own scenario (each runtime is one person's headset):\n"
      "  XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) MESEN_SIMXR_SCENARIO=assets/simxr/seat_a.toml app &\n"
      "  XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) MESEN_SIMXR_SCENARIO=assets/simxr/seat_b.toml app\n"
      "Each stage is its own: both people sit at their stage origin facing -Z; the show places seat b's\n"
      "stage 1.4 m in front of seat a's, turned 180 degrees (docs/simxr.md).\n"
      "\n"
      "Scenario file (TOML; unknown keys, wrong types and out-of-range values are errors with file:line):\n"
      "  seat, clock (\"virtual\" | \"real\"), seed, eye_gaze, description\n"
      "  [display]   rate_hz (10-500), eye_width_px, eye_height_px (16-4096)\n"
      "  [session]   stop_after_frames, lose_at_s (LOSS_PENDING, then XR_ERROR_SESSION_LOST),\n"
      "              visibility_mask_change_at_s (XR_KHR_visibility_mask: an event per eye, a new mask),\n"
      "              recenter_at_s (LOCAL moves to the head; XrEventDataReferenceSpaceChangePending)\n"
      "  [capture]   every_frames, dir (every Nth projection layer, both eyes, to PNG)\n"
      "  [devices.hmd|left_controller|right_controller|eyes] and each [[trackers]] (role, serial):\n"
      "    (eyes: the gaze of XR_EXT_eye_gaze_interaction in the head's frame; default straight ahead)\n"
      "    motion = \"still\" | \"idle\": position = [x, y, z] (m), yaw_deg, pitch_deg, roll_deg;\n"
      "             idle adds sway_mm, breath_hz, turn_deg (breathing sway, slow small turns)\n"
      "    motion = \"keyframes\": keyframes = [{ t_s, position, yaw_deg, pitch_deg, roll_deg }, ...]\n"
      "    motion = \"trace\": trace = \"file.csv\" (next to the scenario file) with the header\n"
      "             t_s,device,px,py,pz,qx,qy,qz,qw and rows of any devices, times increasing per device\n"
      "  [[events]]  t_s, kind = \"press\" (device, component, duration_s) | \"value\" (+ value)\n"
      "              | \"disconnect\" | \"reconnect\" (device: a controller or a tracker role)\n"
      "    components: system/click squeeze/click menu/click trigger/click trackpad/click\n"
      "                trackpad/touch (press); trigger/value trackpad/x trackpad/y (value)\n"
      "Stage coordinates: metres, +Y up, the person faces -Z; yaw turns left, pitch looks up.\n"
      "\n"
      "Example (") + sim_runtime_example_path + "):\n\n" + sim_runtime_example);
  cmd->add_flag("--print-manifest", *print_manifest, "print the absolute path of the runtime manifest (JSON)");
  cli::examples(cmd, {"mesen sim-runtime --print-manifest", "XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) hello_xr -g Vulkan2"});
  cmd->callback([print_manifest] {
    if (!*print_manifest) throw cli::UsageError("sim-runtime: give --print-manifest (see --help)");
    const std::filesystem::path manifest = simxr_manifest_path();
    if (!std::filesystem::is_regular_file(manifest))
      throw std::runtime_error(fmt::format("runtime manifest '{}' is missing (build the mesen_simxr target)",
                                           manifest.string()));
    fmt::print("{}\n", manifest.string());
  });
}

}  // namespace mesen::app
