// CLOCK_MONOTONIC for the real clock: XrTime is its nanoseconds (see convert_timespec_time).
#include "frame_clock.hpp"

#include <cerrno>
#include <ctime>

namespace mesen::simxr {

XrTime monotonic_now() {
  timespec now{};
  if (clock_gettime(CLOCK_MONOTONIC, &now) != 0) return 1;
  return static_cast<XrTime>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

void sleep_until_monotonic(XrTime time) {
  timespec until{};
  until.tv_sec = static_cast<time_t>(time / 1'000'000'000);
  until.tv_nsec = static_cast<long>(time % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

}  // namespace mesen::simxr
