// One frame slot's timestamp queries (pass_times.hpp): a mark after each pass, read back once the
// slot's fence says the frame is done. Without timestamps on the queue (timestampValidBits 0) it
// records nothing and measures nothing.
#pragma once

#include "mesen/render/device.hpp"
#include "mesen/render/pass_times.hpp"

#include <array>

namespace mesen::render {

class PassTimer {
 public:
  static constexpr uint32_t max_marks = 64;  // a frame of 15 views at 4 marks each, and the shadow's

  explicit PassTimer(Device& device);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  bool available() const { return pool_ != VK_NULL_HANDLE; }
  // Outside any rendering: resets the queries and marks the frame's start.
  void begin_frame(VkCommandBuffer commands);
  // Marks the end of `pass`: the time since the previous mark is its. `queries`: how many one
  // timestamp takes (one per view inside a multiview pass). Past max_marks, ignored.
  void mark(VkCommandBuffer commands, RenderPass pass, uint32_t queries = 1);
  // After the frame's fence: its times (measured false when nothing was marked or the results
  // are not there).
  PassTimes read();

 private:
  VkDevice device_;
  double ns_per_tick_ = 1.0;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t used_ = 0;  // queries written this frame, the start's included
  std::array<RenderPass, max_marks> pass_of_{};
  std::array<bool, max_marks> first_of_mark_{};  // false for a multiview mark's later queries
  std::array<uint64_t, max_marks> ticks_{};
};

}  // namespace mesen::render
