#pragma once
// A periodic task: an ordered list of components stepped at one rate. Between steps it applies
// parameter commands from its inbox (one reader: this task's thread) and answers in its outbox.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gondola/msg/system.h>

#include "runtime/component.hpp"
#include "runtime/histogram.hpp"
#include "runtime/machine_time.hpp"
#include "runtime/rate.hpp"
#include "runtime/spsc_queue.hpp"

namespace gondola {

struct TaskOptions {
  int priority = 0;  // SCHED_FIFO priority 1..99; 0 = normal scheduling
  int cpu = -1;      // CPU to pin to; -1 = any
};

// Written by the task's thread only; read by anyone (telemetry, reports).
struct TaskStats {
  Histogram lateness_ns;   // wake-up time minus release time
  Histogram exec_ns;       // time spent stepping the components
  std::atomic<uint64_t> ticks{0};
  std::atomic<uint64_t> slips{0};  // releases skipped because the task was still busy or woke too late
  std::atomic<uint64_t> longest_slip{0};  // most releases skipped at one wake-up
  std::atomic<bool> realtime{false};

  // Real time: the task's thread and its page faults and context switches since its loop began.
  void mark_thread_start();  // on the task's thread, before its first release
  void mark_thread_end();    // on the task's thread, after its last step
  std::optional<ThreadCounters> thread_counters() const;  // any thread; none on simulated time

 private:
  std::atomic<int> tid_{0};
  std::atomic<bool> ended_{false};
  ThreadCounters at_start_, at_end_;
};

class Task {
 public:
  Task(std::string name, Rate rate, TaskOptions options = {});

  void add(Component& component);
  // Applies pending parameter commands, then steps every component in order.
  void step(const Tick& tick);
  // Real time: each component's step, timed (the same order as components()); before start.
  void time_components() { timed_ = true; }
  const Histogram& component_exec_ns(std::size_t i) const { return *component_exec_ns_[i]; }

  const std::string& name() const { return name_; }
  const Rate& rate() const { return rate_; }
  const TaskOptions& options() const { return options_; }
  const std::vector<Component*>& components() const { return components_; }
  TaskStats& stats() { return stats_; }
  const TaskStats& stats() const { return stats_; }

  SpscQueue<msg::ParameterSet>& parameter_inbox() { return parameter_inbox_; }
  SpscQueue<msg::ParameterAck>& parameter_outbox() { return parameter_outbox_; }
  bool owns(std::string_view component_name) const;

 private:
  void apply_parameter_commands();

  std::string name_;
  Rate rate_;
  TaskOptions options_;
  std::vector<Component*> components_;
  std::vector<std::unique_ptr<Histogram>> component_exec_ns_;
  bool timed_ = false;
  TaskStats stats_;
  SpscQueue<msg::ParameterSet> parameter_inbox_{64};
  SpscQueue<msg::ParameterAck> parameter_outbox_{64};
  msg::ParameterSet pending_;
  msg::ParameterAck ack_;
};

}  // namespace gondola
