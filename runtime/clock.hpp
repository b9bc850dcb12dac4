#pragma once
#include <cstdint>
#include <ctime>

namespace gondola {

inline int64_t clock_ns(clockid_t clock) {
  timespec ts;
  clock_gettime(clock, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// CLOCK_MONOTONIC in ns. The real-time executor's time base is this minus a process epoch;
// the DDS bridge stamps arrivals on the same base so input ages compare like with like.
inline int64_t monotonic_ns() { return clock_ns(CLOCK_MONOTONIC); }

// CLOCK_REALTIME in ns: the clock of DDS source timestamps, which is what a sample's age across
// processes (and, with synchronised clocks, across hosts) is measured on.
inline int64_t wall_ns() { return clock_ns(CLOCK_REALTIME); }

}  // namespace gondola
