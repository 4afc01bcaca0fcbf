// Objects the GPU may still be using are destroyed only once the frame that last used them has
// finished: each frame slot keeps what was handed over while it was current, and gives it back
// when that slot comes round again (after its fence was waited on).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace mesen::render {

class DeletionQueue {
 public:
  explicit DeletionQueue(uint32_t frames_in_flight);
  ~DeletionQueue();  // runs everything left: the owner waits for the device first
  DeletionQueue(const DeletionQueue&) = delete;
  DeletionQueue& operator=(const DeletionQueue&) = delete;

  // Runs `destroy` once the current slot's frame has finished.
  void defer(std::function<void()> destroy);
  // Makes `slot` current; call after waiting for the fence of the frame last recorded in it.
  // Runs what was deferred there, last deferred first (later objects may depend on earlier ones).
  void begin_frame(uint32_t slot);
  // Runs everything in every slot (device idle).
  void flush_all();
  size_t pending() const;

 private:
  void run(uint32_t slot);

  std::vector<std::vector<std::function<void()>>> slots_;
  uint32_t current_ = 0;
};

}  // namespace mesen::render
