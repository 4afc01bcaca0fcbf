// The command line as a whole: `mesen` alone and `mesen help [command]` print help, a mistyped
// command is named with the nearest one, and every way out has one of the documented exit codes.
#pragma once

#include <CLI/CLI.hpp>

namespace mesen::app::cli {

// Exit codes (README "Exit codes", `mesen --help`).
inline constexpr int exit_ok = 0;            // done (help and --version too)
inline constexpr int exit_work_failed = 1;   // the work failed (a device, a write, the renderer)
inline constexpr int exit_bad_input = 2;     // bad arguments or input, refused before any work

// Parses argv into app's subcommands and runs the one named; errors become one line on stderr.
int run_command_line(CLI::App& app, int argc, char** argv);

// The command nearest to a mistyped one (case aside, or a few letters off), or "" if none is near.
std::string nearest_command(const std::string& typed, const std::vector<std::string>& commands);

}  // namespace mesen::app::cli
