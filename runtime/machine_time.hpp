#pragma once
// What the machine and a thread did while a run went on, for a report that explains a degraded
// run: per-CPU time from /proc/stat (steal is time the VM's host took the CPU away; irq and
// softirq are interrupts served there) and one thread's page faults and context switches.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace gondola {

struct CpuTimes {
  uint64_t total = 0, steal = 0, irq = 0, softirq = 0;  // clock ticks since boot
};
// "cpu" (the whole machine) and "cpu0", "cpu1", ...; empty when /proc/stat cannot be read.
std::map<std::string, CpuTimes> read_cpu_times();

// Percentages of each CPU's time between two readings. (User and idle time are left out: the
// kernel samples them at its timer tick, which a thread waking 13 000 times a second defeats.)
struct CpuShare {
  double steal_pct = 0, irq_pct = 0, softirq_pct = 0;
};
std::map<std::string, CpuShare> cpu_shares(const std::map<std::string, CpuTimes>& from,
                                           const std::map<std::string, CpuTimes>& to);

struct ThreadCounters {
  uint64_t minor_faults = 0, major_faults = 0, voluntary_switches = 0, involuntary_switches = 0;
};
// The calling thread's own counters (getrusage), e.g. at the start of a real-time loop.
ThreadCounters own_thread_counters();
// Any thread of this process, from /proc/self/task/TID (no system call on that thread).
std::optional<ThreadCounters> thread_counters(int tid);
ThreadCounters operator-(const ThreadCounters& a, const ThreadCounters& b);

}  // namespace gondola
