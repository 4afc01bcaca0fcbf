// Per-frame deferred destruction (deletion_queue.hpp).
#include "mesen/render/deletion_queue.hpp"

#include <stdexcept>
#include <string>

namespace mesen::render {

DeletionQueue::DeletionQueue(uint32_t frames_in_flight) : slots_(frames_in_flight) {
  if (frames_in_flight == 0) throw std::invalid_argument("DeletionQueue: frames_in_flight must be at least 1");
}

DeletionQueue::~DeletionQueue() { flush_all(); }

void DeletionQueue::defer(std::function<void()> destroy) { slots_[current_].push_back(std::move(destroy)); }

void DeletionQueue::begin_frame(uint32_t slot) {
  if (slot >= slots_.size())
    throw std::out_of_range("DeletionQueue::begin_frame: slot " + std::to_string(slot) + " of " +
                            std::to_string(slots_.size()));
  run(slot);
  current_ = slot;
}

void DeletionQueue::flush_all() {
  for (uint32_t s = 0; s < slots_.size(); ++s) run(s);
}

size_t DeletionQueue::pending() const {
  size_t n = 0;
  for (const auto& s : slots_) n += s.size();
  return n;
}

void DeletionQueue::run(uint32_t slot) {
  auto& list = slots_[slot];
  for (auto it = list.rbegin(); it != list.rend(); ++it) (*it)();
  list.clear();
}

}  // namespace mesen::render
