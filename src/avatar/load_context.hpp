// What every step of loading shares: the file's name for messages, the warnings so far, and the
// memory budget that refuses absurd counts before anything is allocated.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesen/avatar/load.hpp"

namespace mesen::avatar::detail {

struct LoadContext {
  std::string source;
  LoadOptions options;
  std::vector<std::string> warnings;
  std::size_t decoded_bytes = 0;

  [[noreturn]] void fail(const std::string& problem) const {
    throw AvatarError("avatar file '" + source + "': " + problem);
  }
  void warn(const std::string& problem) { warnings.push_back(problem); }
  // Counts `bytes` more against the budget; fails with `what` when that passes the limit.
  void reserve(std::size_t bytes, const std::string& what) {
    if (bytes > options.max_decoded_bytes || decoded_bytes > options.max_decoded_bytes - bytes)
      fail(what + " would need more than " + std::to_string(options.max_decoded_bytes >> 20) +
           " MiB of memory (absurd counts?)");
    decoded_bytes += bytes;
  }
};

}  // namespace mesen::avatar::detail
