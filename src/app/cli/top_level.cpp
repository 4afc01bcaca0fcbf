#include "cli/top_level.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/usage_error.hpp"

namespace mesen::app::cli {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> command_names(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

int unknown_command(CLI::App& app, const std::string& typed) {
  const std::vector<std::string> names = command_names(app);
  const std::string near = nearest_command(typed, names);
  fmt::print(stderr, "mesen: unknown command '{}'{}\n", typed, near.empty() ? "" : fmt::format("; did you mean {}?", near));
  fmt::print(stderr, "commands: {}\n(mesen help COMMAND, or mesen COMMAND --help, for one)\n", fmt::join(names, ", "));
  return exit_bad_input;
}

// The subcommand the parse reached, for naming it in a message.
std::string parsed_command(CLI::App& app) {
  const auto parsed = app.get_subcommands();
  return parsed.empty() ? std::string("mesen") : "mesen " + parsed.front()->get_name();
}

}  // namespace

std::string nearest_command(const std::string& typed, const std::vector<std::string>& commands) {
  std::string best;
  size_t best_distance = std::max<size_t>(2, typed.size() / 3) + 1;
  for (const auto& name : commands) {
    const size_t d = edit_distance(lower(typed), name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

int run_command_line(CLI::App& app, int argc, char** argv) {
  const std::vector<std::string> names = command_names(app);
  if (argc < 2) {
    fmt::print("{}", app.help());
    return exit_ok;
  }
  const std::string first = argv[1];
  if (first == "help") {
    if (argc == 2) {
      fmt::print("{}", app.help());
      return exit_ok;
    }
    const std::string name = argv[2];
    if (std::find(names.begin(), names.end(), name) == names.end()) return unknown_command(app, name);
    fmt::print("{}", app.get_subcommand(name)->help());
    return exit_ok;
  }
  if (!first.starts_with('-') && std::find(names.begin(), names.end(), first) == names.end())
    return unknown_command(app, first);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string command = parsed_command(app);
    fmt::print(stderr, "{}: {}\n(see {} --help)\n", command, e.what(), command);
    return exit_bad_input;
  } catch (const UsageError& e) {
    fmt::print(stderr, "mesen: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    fmt::print(stderr, "mesen: {}\n", e.what());
    return exit_work_failed;
  }
  return exit_ok;
}

}  // namespace mesen::app::cli
