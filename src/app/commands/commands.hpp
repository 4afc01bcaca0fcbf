// The subcommands of `mesen`, each registered on the CLI11 app by its own file.
#pragma once

#include <CLI/CLI.hpp>

namespace mesen::app {

void add_gaze_split_command(CLI::App& app);
void add_gaze_sim_command(CLI::App& app);
void add_vad_commands(CLI::App& app);  // vad, vad-eval
void add_audio_devices_command(CLI::App& app);
void add_make_conversation_command(CLI::App& app);
void add_sim_runtime_command(CLI::App& app);
void add_avatar_info_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_render_bench_command(CLI::App& app);
void add_record_bench_command(CLI::App& app);
void add_participant_command(CLI::App& app);
void add_studio_command(CLI::App& app);
void add_demo_command(CLI::App& app);

}  // namespace mesen::app
