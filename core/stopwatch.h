// Wall-clock timing for reports (--stats, compare's per-scheme seconds, bake timings): seconds on the
// steady clock. Owns: that one conversion. Never feeds a rendered or baked value.
#pragma once

#include <chrono>

namespace xs::core {

using SteadyClock = std::chrono::steady_clock;

// Seconds from `start` to `end` (negative if end is earlier).
inline double SecondsBetween(SteadyClock::time_point start, SteadyClock::time_point end) {
  return std::chrono::duration<double>(end - start).count();
}

// Seconds from `start` to now.
inline double SecondsSince(SteadyClock::time_point start) {
  return SecondsBetween(start, SteadyClock::now());
}

}  // namespace xs::core
