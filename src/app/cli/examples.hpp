// Every command's --help ends with a few example command lines (issue: help a newcomer can copy).
#pragma once

#include <initializer_list>
#include <string>

#include <CLI/CLI.hpp>

namespace mesen::app::cli {

// Appends "Examples:" and the lines to the command's footer (after what it says already).
inline void examples(CLI::App* cmd, std::initializer_list<const char*> lines) {
  std::string text = cmd->get_footer();
  if (!text.empty()) text += "\n\n";
  text += "Examples:";
  for (const char* line : lines) text += std::string("\n  ") + line;
  cmd->footer(text);
}

}  // namespace mesen::app::cli
