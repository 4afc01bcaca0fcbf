// The per-frame trace of gaze-sim as CSV: one row per seat and frame.
#pragma once

#include <cstdio>
#include <string>

#include "gazesim/simulation.hpp"

namespace mesen::app {

// About how many bytes a row takes (what an estimate of the file's size up front multiplies).
inline constexpr double trace_row_bytes = 115.0;

// Written to path + ".partial" and renamed to path by close(), so that path never holds a trace
// cut short (an interrupt, a full disk); a trace destroyed unclosed removes its partial file.
class TraceCsv {
 public:
  // Throws std::runtime_error naming the file when it cannot be created.
  TraceCsv(const std::string& path, std::string preset);
  ~TraceCsv();
  TraceCsv(const TraceCsv&) = delete;
  TraceCsv& operator=(const TraceCsv&) = delete;

  void add(const FrameRecord& frame);
  // Flushes and closes; throws when the disk refused part of it.
  void close();

 private:
  std::string path_;
  std::string partial_path_;
  std::string preset_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

}  // namespace mesen::app
