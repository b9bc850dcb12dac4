#pragma once
// Simulated time: one thread, virtual time in integer ns. The k-th release of a task is at
// round(k * 1e9 / rate); releases run in time order, ties in the order tasks were added.
// Nothing here reads a clock, so two runs give identical results, as fast as the CPU allows.
#include <cstdint>
#include <limits>
#include <vector>

#include "runtime/task.hpp"

namespace gondola {

// A task held back as a busy host holds a real one (the VM paused, the CPU taken away): for
// `for_ns` once in every `every_ns`, at a pseudo-random point of each interval (or at its start
// when not `random`), between from_ns and until_ns. A release that falls inside is skipped and
// counted as a slip, and the last one before the stall ends runs, as the real-time executor does
// when it wakes late; the other tasks go on.
struct StallPlan {
  int64_t every_ns = 0;
  int64_t for_ns = 0;
  bool random = true;
  uint64_t seed = 1;
  int64_t from_ns = 0;
  int64_t until_ns = std::numeric_limits<int64_t>::max();
};

class SimulatedExecutor {
 public:
  void add(Task& task);
  // Before running: holds `task` (added already) back as `plan` says.
  void stall(const Task& task, const StallPlan& plan);
  // Runs every release with time < end_ns, continuing from where the previous call stopped.
  void run_until(int64_t end_ns);
  // Time of the next release that has not run yet (INT64_MAX without tasks).
  int64_t next_release_ns() const;
  uint64_t steps() const { return steps_; }

 private:
  struct Slot {
    Task* task;
    uint64_t next_k = 0;
    int64_t previous_ns = 0;
    std::vector<StallPlan> stalls;
    uint64_t late_k = std::numeric_limits<uint64_t>::max();  // the release run at the end of a stall
  };
  // The end of the stall holding back a release at t_ns, or 0 if none does.
  static int64_t stall_end(const Slot& slot, int64_t t_ns);
  std::vector<Slot> slots_;
  uint64_t steps_ = 0;
};

}  // namespace gondola
