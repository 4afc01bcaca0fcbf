// The frame loop's clock: which display time the next xrWaitFrame predicts, on the virtual clock
// (one period per frame, never sleeping) or the real one (the next period boundary of
// CLOCK_MONOTONIC, waited for), and the CLOCK_MONOTONIC reads and sleeps the real one needs.
#pragma once

#include <openxr/openxr.h>

#include <cstdint>
#include <optional>

namespace mesen::simxr {

// The index k of the next predicted display time origin + k·period, after last. Virtual clock
// (now unset): last + 1. Real clock: the frame starts at the first period boundary at or after
// now, origin + (k − 1)·period, and is displayed one period later; k never falls behind last + 1,
// so predicted times strictly increase, and frames the app was too slow for are skipped.
inline int64_t next_display_index(XrTime origin, XrDuration period, int64_t last, std::optional<XrTime> now) {
  int64_t k = last + 1;
  if (now && *now > origin) {
    const int64_t elapsed = *now - origin;
    const int64_t boundary = (elapsed + period - 1) / period;  // ceil(elapsed / period)
    if (boundary + 1 > k) k = boundary + 1;
  }
  return k;
}

XrTime monotonic_now();
// Sleeps until CLOCK_MONOTONIC reaches time (at once if it has).
void sleep_until_monotonic(XrTime time);

}  // namespace mesen::simxr
