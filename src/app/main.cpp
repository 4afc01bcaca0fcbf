// mesen: one executable, one subcommand per role or tool. Errors become one line on stderr
// and a non-zero exit (STYLE.md "Errors").
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mesen: gaze for avatars in a VR talk show (see README.md)", "mesen"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mesen 0.1.0");
  mesen::app::add_gaze_split_command(app);
  mesen::app::add_gaze_sim_command(app);
  mesen::app::add_vad_commands(app);
  mesen::app::add_audio_devices_command(app);
  mesen::app::add_make_conversation_command(app);
  mesen::app::add_sim_runtime_command(app);
  mesen::app::add_avatar_info_command(app);
  mesen::app::add_render_command(app);
  mesen::app::add_render_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "mesen: {}\n", e.what());
    return 1;
  }
  return 0;
}
