#include "runtime/sim_executor.hpp"

#include <algorithm>
#include <limits>

#include "runtime/hash_mix.hpp"

namespace gondola {

void SimulatedExecutor::add(Task& task) {
  task.stats().realtime = false;
  Slot slot;
  slot.task = &task;
  slots_.push_back(std::move(slot));
}

void SimulatedExecutor::stall(const Task& task, const StallPlan& plan) {
  for (auto& s : slots_)
    if (s.task == &task) s.stalls.push_back(plan);
}


int64_t SimulatedExecutor::stall_end(const Slot& slot, int64_t t) {
  for (const auto& p : slot.stalls) {
    if (p.every_ns <= 0 || p.for_ns <= 0 || t < p.from_ns || t >= p.until_ns) continue;
    const int64_t interval = (t - p.from_ns) / p.every_ns;
    const int64_t room = std::max<int64_t>(0, p.every_ns - p.for_ns);
    const int64_t offset =
        p.random && room > 0 ? static_cast<int64_t>(hash_mix(p.seed ^ static_cast<uint64_t>(interval)) % (room + 1)) : 0;
    const int64_t begin = p.from_ns + interval * p.every_ns + offset;
    if (t >= begin && t < begin + p.for_ns) return begin + p.for_ns;
  }
  return 0;
}

int64_t SimulatedExecutor::next_release_ns() const {
  int64_t best = std::numeric_limits<int64_t>::max();
  for (const auto& s : slots_) best = std::min(best, s.task->rate().release_ns(s.next_k));
  return best;
}

void SimulatedExecutor::run_until(int64_t end_ns) {
  for (;;) {
    Slot* next = nullptr;
    int64_t next_ns = end_ns;
    for (auto& s : slots_) {
      const int64_t t = s.task->rate().release_ns(s.next_k);
      if (t < next_ns) {  // strict: on a tie the earlier-added task wins
        next_ns = t;
        next = &s;
      }
    }
    if (!next) return;
    if (next->next_k != next->late_k) {
      if (const int64_t end = stall_end(*next, next_ns)) {
        const uint64_t newest = next->task->rate().last_release_at_or_before(end);
        auto& stats = next->task->stats();
        if (newest > next->next_k) {
          const uint64_t skipped = newest - next->next_k;
          stats.slips.store(stats.slips.load(std::memory_order_relaxed) + skipped, std::memory_order_relaxed);
          if (skipped > stats.longest_slip.load(std::memory_order_relaxed))
            stats.longest_slip.store(skipped, std::memory_order_relaxed);
          next->next_k = newest;
        }
        next->late_k = newest;  // runs, late: its time is inside the stall
        continue;
      }
    }
    Tick tick;
    tick.time_ns = next_ns;
    tick.period_ns = next->task->rate().period_ns();
    tick.index = next->next_k;
    tick.dt_s = next->next_k == 0 ? static_cast<double>(tick.period_ns) * 1e-9
                                  : static_cast<double>(next_ns - next->previous_ns) * 1e-9;
    next->task->step(tick);
    auto& stats = next->task->stats();
    stats.ticks.store(stats.ticks.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    next->previous_ns = next_ns;
    ++next->next_k;
    ++steps_;
  }
}

}  // namespace gondola
