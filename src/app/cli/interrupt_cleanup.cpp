#include "cli/interrupt_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <mutex>

namespace mesen::app::cli {
namespace {

// Fixed storage the handler can read without allocating (unlink is async-signal-safe).
constexpr size_t max_watched = 16;
constexpr size_t max_path = 4096;
struct Slot {
  std::atomic<bool> used{false};
  char path[max_path] = {};
};
std::array<Slot, max_watched> slots;
std::mutex slots_mutex;  // between threads registering; the handler only reads
std::once_flag handlers_installed;

void on_signal(int signal_number) {
  for (Slot& slot : slots)
    if (slot.used.load()) unlink(slot.path);
  // End as the signal would have: the default action, raised again.
  struct sigaction default_action{};
  default_action.sa_handler = SIG_DFL;
  sigaction(signal_number, &default_action, nullptr);
  raise(signal_number);
}

void install_handlers() {
  struct sigaction action{};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

void remove_on_interrupt(const std::string& path) {
  if (path.size() >= max_path) return;
  std::call_once(handlers_installed, install_handlers);
  std::lock_guard lock(slots_mutex);
  for (Slot& slot : slots) {
    if (slot.used.load()) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.used.store(true);
    return;
  }
}

void forget_on_interrupt(const std::string& path) {
  std::lock_guard lock(slots_mutex);
  for (Slot& slot : slots)
    if (slot.used.load() && path == slot.path) {
      slot.used.store(false);
      return;
    }
}

}  // namespace mesen::app::cli
