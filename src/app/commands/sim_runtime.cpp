// `mesen sim-runtime`: where the simulated OpenXR runtime's manifest is, so that
// `XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) any_openxr_app` runs on it.
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "commands/commands.hpp"

namespace mesen::app {

void add_sim_runtime_command(CLI::App& app) {
  auto print_manifest = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("sim-runtime", "The simulated OpenXR runtime (src/simxr) for any OpenXR app");
  cmd->footer(
      "Run an OpenXR app on the simulated headset:\n"
      "  XR_RUNTIME_JSON=$(mesen sim-runtime --print-manifest) hello_xr -g Vulkan2\n"
      "Environment: MESEN_SIMXR_EXIT_AFTER_FRAMES=N sends STOPPING after N frames.");
  cmd->add_flag("--print-manifest", *print_manifest, "print the absolute path of the runtime manifest (JSON)");
  cmd->callback([print_manifest] {
    if (!*print_manifest) throw std::runtime_error("sim-runtime: give --print-manifest (see --help)");
    const std::filesystem::path manifest = MESEN_SIMXR_MANIFEST;
    if (!std::filesystem::is_regular_file(manifest))
      throw std::runtime_error(fmt::format("runtime manifest '{}' is missing (build the mesen_simxr target)",
                                           manifest.string()));
    fmt::print("{}\n", manifest.string());
  });
}

}  // namespace mesen::app
