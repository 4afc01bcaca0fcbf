// Files half written when the user interrupts (Ctrl-C, SIGTERM): they are removed before the
// process ends, so an interrupt never leaves a ".partial" file behind (the finished files, put in
// place by rename, are whole).
#pragma once

#include <string>

namespace mesen::app::cli {

// Removes path at SIGINT or SIGTERM until forgotten (at most 16 at once; more are not watched).
// Installs the handlers on first use; the signal then ends the process as it would have.
void remove_on_interrupt(const std::string& path);
void forget_on_interrupt(const std::string& path);

// RAII: watched while it lives.
class RemovedOnInterrupt {
 public:
  explicit RemovedOnInterrupt(std::string path) : path_(std::move(path)) { remove_on_interrupt(path_); }
  ~RemovedOnInterrupt() { forget_on_interrupt(path_); }
  RemovedOnInterrupt(const RemovedOnInterrupt&) = delete;
  RemovedOnInterrupt& operator=(const RemovedOnInterrupt&) = delete;

 private:
  std::string path_;
};

}  // namespace mesen::app::cli
