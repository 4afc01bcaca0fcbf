// mesen: one executable, one subcommand per role or tool. Errors become one line on stderr and
// one of the documented exit codes (STYLE.md "Errors"; cli/top_level.hpp).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/top_level.hpp"
#include "commands/commands.hpp"

int main(int argc, char** argv) {
  // Each line out as soon as it is said, in a log file too (mesen demo follows its processes' logs).
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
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
  mesen::app::add_record_bench_command(app);
  mesen::app::add_participant_command(app);
  mesen::app::add_studio_command(app);
  mesen::app::add_demo_command(app);
  // After the commands: CLI11 hands a parent's footer down to the subcommands made after it.
  app.footer(
      "mesen help COMMAND (or mesen COMMAND --help) for a command's options and examples.\n"
      "Exit codes: 0 done; 1 the work failed (a device, a write, the renderer); 2 bad arguments or\n"
      "input, refused before any work.");
  return mesen::app::cli::run_command_line(app, argc, argv);
}
