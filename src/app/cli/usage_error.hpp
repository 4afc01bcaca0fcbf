// A command's refusal of what it was given (an argument, an option's combination, an input file)
// before any work: exit code 2, where a failure of the work itself is 1 (cli/top_level.hpp).
#pragma once

#include <exception>
#include <stdexcept>

namespace mesen::app::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs read, which loads a file the user named: its failure (missing, unreadable, malformed) is
// the input's, so it becomes a UsageError with the same message.
template <typename Read>
auto reading_input(Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace mesen::app::cli
