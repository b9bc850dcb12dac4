#pragma once
#include <cstdint>
#include <ctime>

namespace gondola {

// CLOCK_MONOTONIC in ns. The real-time executor's time base is this minus a process epoch;
// the DDS bridge stamps arrivals on the same base so input ages compare like with like.
inline int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace gondola

namespace gondola {

// CLOCK_REALTIME in ns: the clock of DDS source timestamps, which is what a sample's age across
// processes (and, with synchronised clocks, across hosts) is measured on.
inline int64_t wall_ns() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace gondola
